#include "sinterbed/dem/shape/rounded_shapes.hpp"

#include "mesh_body_contact.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <mutex>

namespace sinterbed::dem {

namespace {
// A simplex cache in a pair's history: its size, then each corner's two vertex indices as one
// whole number below 2^40 (exact in a double).
constexpr double kIndexBase = 1048576.0; // 2^20, above any core's vertex count

SimplexCache readCache(const double* h)
{
    SimplexCache c;
    c.size = static_cast<int>(h[0]);
    if (c.size < 0 || c.size > 3) c.size = 0;
    for (int k = 0; k < c.size; ++k) {
        const double both = h[1 + k];
        c.a[k] = static_cast<std::uint32_t>(std::floor(both / kIndexBase));
        c.b[k] = static_cast<std::uint32_t>(both - c.a[k] * kIndexBase);
    }
    return c;
}

void writeCache(const SimplexCache& c, double* h)
{
    h[0] = c.size;
    for (int k = 0; k < 3; ++k) h[1 + k] = k < c.size ? c.a[k] * kIndexBase + c.b[k] : 0.0;
}

// The core's turn and scale as one matrix (body to world).
Eigen::Matrix3d bodyToWorld(const ParticleStore& p, std::size_t i)
{
    return p.orientation[i].toRotationMatrix() * p.scale[i];
}

// The corners of particle i's core in the world (R: bodyToWorld), their overlaps with wall w
// (the rounding radius ra minus their distance) and the wall's normals there.
void cornerOverlaps(const RoundedSolid& A, const ParticleStore& p, std::size_t i, const Eigen::Matrix3d& R,
                    double ra, const Wall& w, std::vector<Vec3>& corner, std::vector<double>& overlap,
                    std::vector<Vec3>& normal)
{
    const std::size_t nv = A.core.vertices.size();
    corner.resize(nv);
    overlap.resize(nv);
    normal.resize(nv);
    for (std::size_t k = 0; k < nv; ++k) {
        corner[k] = p.x[i] + R * A.core.vertices[k];
        overlap[k] = ra - w.distance(corner[k], normal[k]);
    }
}
} // namespace

RoundedShapes::RoundedShapes(std::vector<RoundedSolid> perMaterial) : solids_(std::move(perMaterial))
{
    if (solids_.empty()) throw DemError("RoundedShapes: no material shapes given");
}

const RoundedSolid* RoundedShapes::solid(std::uint16_t material) const
{
    if (material >= solids_.size())
        throw DemError(fmt::format("material {} has no shape ({} given)", material, solids_.size()));
    return &solids_[material];
}

double RoundedShapes::pairOverlap(const ParticleStore& p, std::size_t i, std::size_t j) const
{
    const double apart = p.radius[i] + p.radius[j] - (p.x[j] - p.x[i]).norm();
    if (apart <= 0.0) return apart; // the bounding balls do not meet
    const RoundedSolid &A = solids_[p.material[i]], &B = solids_[p.material[j]];
    const RoundedContact c = roundedContact(A.core, {p.x[i], p.orientation[i], p.scale[i]}, p.scale[i] * A.rounding,
                                            B.core, {p.x[j], p.orientation[j], p.scale[j]}, p.scale[j] * B.rounding);
    return c.coresIntersect ? p.scale[i] * A.rounding + p.scale[j] * B.rounding : c.overlap;
}

double RoundedShapes::wallOverlap(const ParticleStore& p, std::size_t i, const Wall& w) const
{
    std::vector<Vec3> corner, normal;
    std::vector<double> overlap;
    const RoundedSolid& A = solids_[p.material[i]];
    const double ra = p.scale[i] * A.rounding;
    if (const auto* mesh = dynamic_cast<const MeshWall*>(&w)) {
        // Facets within the bounding radius of the body's surface; none: a gap of at least that.
        std::vector<std::size_t> scratch;
        const OrientedCore core(A.core, {p.x[i], p.orientation[i], p.scale[i]});
        const MeshBodyContact c = meshBodyContact(core, ra, p.x[i], p.radius[i], p.radius[i], *mesh, scratch);
        return c.near && !c.coresIntersect ? c.overlap : -p.radius[i];
    }
    cornerOverlaps(A, p, i, bodyToWorld(p, i), ra, w, corner, overlap, normal);
    return *std::max_element(overlap.begin(), overlap.end());
}

void RoundedShapes::detectPairs(const ParticleStore& p, NeighborList& nl, const DetectionTables& t,
                                std::uint32_t begin, std::uint32_t end, ContactBatch& b) const
{
    const int stride = nl.stride;
    const int axisAt = stride - kAxisDoubles - kSimplexDoubles; // the shape's part, after the laws'
    ContactBatch::Appender out(b);
    for (std::uint32_t i = begin; i < end; ++i) {
        const RoundedSolid& A = solids_[p.material[i]];
        const OrientedCore ca(A.core, {p.x[i], p.orientation[i], p.scale[i]});
        const double ra = p.scale[i] * A.rounding;
        for (std::uint32_t s = nl.offset[i], e = nl.offset[i + 1]; s < e; ++s) {
            const std::uint32_t j = nl.partner[s];
            const double reach = t.reachOfInteraction[nl.inter[s]];
            double* hist = nl.history.data() + static_cast<std::size_t>(s) * stride;
            double* axis = hist + axisAt;
            const Vec3 last(axis[0], axis[1], axis[2]);
            // An ended contact's law history is zeroed; the axis stays, as the pair's best guess.
            auto retire = [&] {
                if (nl.active[s]) {
                    nl.active[s] = 0;
                    std::fill_n(hist, axisAt, 0.0);
                }
            };
            const Vec3 d = p.x[j] - p.x[i];
            const double lim = p.radius[i] + p.radius[j] + reach;
            if (d.squaredNorm() >= lim * lim) {
                retire(); // the bounding balls are apart
                continue;
            }
            const RoundedSolid& B = solids_[p.material[j]];
            const OrientedCore cb(B.core, {p.x[j], p.orientation[j], p.scale[j]});
            const double rb = p.scale[j] * B.rounding;
            // Apart by more than the reach along the last step's normal or along the line of
            // centres: apart, and GJK is spared (most neighbours whose bounding balls meet are
            // such pairs). Any axis gives a lower bound on the distance, so a stale one only
            // fails to spare the search.
            // A pair that touched one step before most likely still does: the axes would not
            // part it, and its search starts next to the answer.
            if (!nl.active[s]) {
                if (last.squaredNorm() > 0.0 && gapAlong(ca, ra, cb, rb, last) >= reach) {
                    retire();
                    continue;
                }
                const double dist = d.norm();
                if (dist > 0.0 && gapAlong(ca, ra, cb, rb, d / dist) >= reach) {
                    retire();
                    continue;
                }
            }
            SimplexCache cache = readCache(axis + kAxisDoubles);
            const RoundedContact c = roundedContact(ca, ra, cb, rb, last, &cache);
            writeCache(cache, axis + kAxisDoubles);
            if (c.coresIntersect) {
                noteError(fmt::format("particles {} and {} overlap deeper than their rounding radii ({:.4g} and "
                                      "{:.4g} m), where a contact has no defined normal: a stiffer contact law or a "
                                      "larger rounding keeps overlaps below them",
                                      p.id[i], p.id[j], ra, rb));
                continue;
            }
            std::copy_n(c.normal.data(), kAxisDoubles, axis);
            if (c.overlap <= -reach) {
                retire();
                continue;
            }
            out.push(i, j, s, nl.inter[s], hist, c.normal, c.point - p.x[i], c.point - p.x[j], c.overlap, ra, rb,
                     p.mass[i], p.mass[j]);
        }
    }
    out.done();
}

namespace {

// A corner-by-corner wall contact misses a mesh feature that reaches a face or an edge of the
// core before any corner (the edge of a fin under a face): the core's distance to the mesh
// (mesh_body_contact.hpp) then falls below every corner's, and that nearest point is one
// more contact, in the record after the corners'. A flat facet under a face gives the
// corners' distance, and no extra contact.
struct ExtraContact {
    bool present = false;
    double overlap = 0;
    Vec3 normal, point;
};

template <class Note>
ExtraContact meshFeatureContact(const RoundedSolid& A, const ParticleStore& p, std::uint32_t i, std::size_t w,
                                const MeshWall& mesh, double reach, const std::vector<double>& cornerOverlap,
                                std::vector<std::size_t>& scratch, Note note)
{
    ExtraContact e;
    const double ra = p.scale[i] * A.rounding;
    const OrientedCore core(A.core, {p.x[i], p.orientation[i], p.scale[i]});
    const MeshBodyContact c = meshBodyContact(core, ra, p.x[i], p.radius[i], reach, mesh, scratch);
    if (c.coresIntersect || c.behind) {
        note(fmt::format("particle {} {} STL wall {} ({:.4g} m rounding): it has passed through the mesh; a "
                         "stiffer contact law or a larger rounding keeps it outside",
                         p.id[i], c.coresIntersect ? "crosses a facet of" : "lies behind the facets of", w, ra));
        return e;
    }
    const double corners = *std::max_element(cornerOverlap.begin(), cornerOverlap.end());
    if (!c.near || c.overlap <= corners + 1e-9 * ra) return e;
    e.present = true;
    e.overlap = c.overlap;
    e.normal = c.normal;
    e.point = c.point;
    return e;
}

} // namespace

void RoundedShapes::detectWalls(const ParticleStore& p, const DetectionTables& t, std::uint32_t begin,
                                std::uint32_t end, ContactBatch& b) const
{
    const auto& walls = *t.walls;
    const std::size_t nw = walls.size();
    ContactBatch::Appender out(b);
    std::vector<double> overlap;
    std::vector<Vec3> corner, normal;
    std::vector<std::size_t> scratch;
    for (std::uint32_t i = begin; i < end; ++i) {
        const RoundedSolid& A = solids_[p.material[i]];
        const double ra = p.scale[i] * A.rounding;
        const Eigen::Matrix3d R = bodyToWorld(p, i);
        const std::size_t nv = A.core.vertices.size();
        for (std::size_t w = 0; w < nw; ++w) {
            const std::size_t ws = static_cast<std::size_t>(i) * nw + w;
            if (!t.wallNear[ws]) continue;
            const std::uint16_t it = (*t.wallInteraction)[w][p.material[i]];
            const double reach = t.reachOfInteraction[it];
            double* slot = t.wallHistory + ws * t.wallStride;
            // Each corner within reach is a contact of its own, with its own history; they
            // share the body's mass in proportion to their overlaps, so a face that lands
            // flat on n corners acts as one contact of the whole mass (the input restitution)
            // and a corner's share grows from zero as it comes into contact.
            cornerOverlaps(A, p, i, R, ra, *walls[w], corner, overlap, normal);
            ExtraContact extra;
            if (const auto* mesh = dynamic_cast<const MeshWall*>(walls[w].get()))
                extra = meshFeatureContact(A, p, i, w, *mesh, reach, overlap, scratch,
                                           [&](std::string message) { noteError(std::move(message)); });
            double total = extra.present && extra.overlap > 0.0 ? extra.overlap : 0.0;
            bool any = extra.present;
            for (std::size_t k = 0; k < nv; ++k) {
                if (overlap[k] > 0.0) total += overlap[k];
                any = any || overlap[k] > -reach;
            }
            const double contacts = static_cast<double>(nv + (extra.present ? 1 : 0));
            auto share = [&](double delta) { return delta > 0.0 ? delta / total : 1.0 / contacts; };
            for (std::size_t k = 0; k < nv; ++k) {
                double* h = slot + k * t.stride;
                if (overlap[k] <= -reach) {
                    std::fill_n(h, t.stride, 0.0); // this corner's contact has ended
                    continue;
                }
                const Vec3 branch = corner[k] - p.x[i] + (ra - 0.5 * overlap[k]) * normal[k];
                out.push(i, -1 - static_cast<std::int64_t>(w), ws, it, h, normal[k], branch, Vec3::Zero(), overlap[k],
                         ra, 0.0, share(overlap[k]) * p.mass[i], 0.0);
            }
            if (t.wallStride > static_cast<int>(nv) * t.stride) { // a bed with STL walls: the feature's record
                double* h = slot + nv * t.stride;
                if (!extra.present) std::fill_n(h, t.stride, 0.0);
                else
                    out.push(i, -1 - static_cast<std::int64_t>(w), ws, it, h, extra.normal, extra.point - p.x[i],
                             Vec3::Zero(), extra.overlap, ra, 0.0, share(extra.overlap) * p.mass[i], 0.0);
            }
            if (!any && t.wallActive[ws]) t.wallActive[ws] = 0;
        }
    }
    out.done();
}

} // namespace sinterbed::dem
