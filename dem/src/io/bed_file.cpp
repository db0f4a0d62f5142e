#include "sinterbed/dem/io/bed_file.hpp"

#include "sinterbed/dem/io/bed_xdmf.hpp"
#include "sinterbed/dem/io/hdf5_file.hpp"
#include "bed_layout.hpp"
#include "sinterbed/dem/recipe.hpp"
#include "sinterbed/dem/shape/rounded_solid.hpp"
#include "sinterbed/config/message_text.hpp"

#include <fmt/core.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#ifndef SINTERBED_DEM_VERSION
#define SINTERBED_DEM_VERSION "unknown"
#endif
#ifndef SINTERBED_GIT_COMMIT
#define SINTERBED_GIT_COMMIT "unknown"
#endif

namespace sinterbed::dem {
using namespace bed_layout;
namespace {

constexpr const char* kBedSchema = "sinterbed-bed/1";

// A profile of K rows (position, porosity), its columns named with their units.
void writeProfile(H5File& f, const std::string& name, const std::vector<ProfilePoint>& q, const char* position)
{
    std::vector<double> d;
    for (const auto& pt : q) d.insert(d.end(), {pt.position, pt.porosity});
    put(f, name, d, 2, "m, 1");
    f.attr(name, "columns", std::vector<std::string>{std::string(position) + " (m)", "porosity (1)"});
}

// The attributes of /report that the bed analysis gives (the others are the pack's).
constexpr const char* kAnalysisAttributes[] = {"bed_height",      "mean_diameter", "sauter_diameter",
                                               "porosity_overall", "porosity_core",
                                               "radial_first_minimum_from_wall"};

void writeAnalysis(H5File& f, const BedReport& rep)
{
    f.attr("/report", "bed_height", rep.bedHeight);
    f.attr("/report", "mean_diameter", rep.meanDiameter);
    f.attr("/report", "sauter_diameter", rep.sauterDiameter);
    f.attr("/report", "porosity_overall", rep.porosityOverall);
    f.attr("/report", "porosity_core", rep.porosityCore);
    f.attr("/report", "radial_first_minimum_from_wall", rep.firstMinimumFromWall);
    writeProfile(f, "/report/radial_porosity", rep.radial, "distance_from_wall");
    writeProfile(f, "/report/axial_porosity", rep.axial, "height");
}

std::vector<std::string> materialNames(const DemSystem& sys)
{
    std::vector<std::string> names;
    for (const auto& m : sys.materials) names.push_back(m.name);
    return names;
}

// Each material's body at unit equal-volume diameter (its core's corners in the principal
// frame, the rounding radius), so that a reader rebuilds every granule from its position,
// orientation and size; and each granule's sphericity, which the drag takes.
void writeShapes(H5File& f, const DemSystem& sys)
{
    // a shaped bed's model has a solid for every material (a sphere's is a point core)
    f.group("/shapes");
    for (std::size_t k = 0; k < sys.materials.size(); ++k) {
        const RoundedSolid& s = *sys.shape->solid(static_cast<std::uint16_t>(k));
        const std::string g = fmt::format("/shapes/{}", k);
        f.group(g);
        f.attr(g, "material", sys.materials[k].name);
        f.attr(g, "kind", std::string(shapeKindName(s.kind)));
        f.attr(g, "rounding", s.rounding);
        f.attr(g, "sphericity", s.sphericity);
        f.attr(g, "bounding_radius", s.boundingRadius);
        put(f, g + "/core_vertices", flat(s.core.vertices), 3, "equal-volume diameters");
        const Vec3& moments = s.principalInertiaPerMass;
        put(f, g + "/principal_inertia_per_mass", std::vector<double>{moments[0], moments[1], moments[2]}, 1,
            "equal-volume diameters squared");
    }
    std::vector<double> sphericity(sys.p.size());
    for (std::size_t i = 0; i < sys.p.size(); ++i) sphericity[i] = sys.shape->solid(sys.p.material[i])->sphericity;
    put(f, "/particles/sphericity", sphericity, 1, "1");
}

} // namespace

void writeBedHdf5(const std::string& path, const DemSystem& sys, const BedReport& rep, const ContactStats& cs,
                  const RunMetadata& meta)
{
    H5File f = H5File::create(path);
    f.attr("/", "schema", std::string(kBedSchema));
    f.attr("/", "code_version", std::string(SINTERBED_DEM_VERSION));
    f.attr("/", "code_commit", std::string(SINTERBED_GIT_COMMIT));
    writeText(f, "recipe", meta.recipeText);
    f.writeStrings("/metadata/material_names", materialNames(sys));
    f.attr("/", "recipe_path", meta.recipePath);
    f.attr("/", "seed", meta.seed);
    f.attr("/", "simulated_time", sys.time);
    f.attr("/", "time_step", sys.dt);
    f.attr("/", "steps", static_cast<std::uint64_t>(sys.stepCount));
    f.attr("/", "particle_count", static_cast<std::uint64_t>(sys.p.size()));
    writeParticles(f, sys.p, true);
    std::vector<double> diameter = sys.p.equalVolumeRadii();
    for (double& d : diameter) d *= 2.0;
    put(f, "/particles/diameter", diameter, 1, "m");
    if (sys.p.oriented()) writeShapes(f, sys);
    // The Polyvertex connectivity of bed.xmf: row k is vertex k.
    std::vector<std::uint32_t> vertices(sys.p.size());
    for (std::size_t k = 0; k < vertices.size(); ++k) vertices[k] = static_cast<std::uint32_t>(k);
    f.group("/xdmf");
    put(f, "/xdmf/vertices", vertices, 1, "1");
    f.group("/report");
    writeAnalysis(f, rep);
    f.attr("/report", "coordination_number", cs.coordination);
    f.attr("/report", "mean_overlap", cs.meanOverlap);
    f.attr("/report", "max_overlap", cs.maxOverlap);
    f.attr("/report", "embedded_fines", static_cast<std::uint64_t>(sys.embeddedCount));
    f.attr("/report", "embedded_fines_mass", sys.embeddedMass);
    f.attr("/report", "wall_time", meta.wallSeconds);
    f.attr("/report", "settled", static_cast<std::uint64_t>(meta.settled ? 1 : 0));
    f.attr("/report", "threads", static_cast<std::uint64_t>(meta.threads));
    f.close();
    // Beside the bed, for ParaView; it names bed.h5 by its file name, so the two move together.
    const std::string xdmf = bedXdmf(std::filesystem::path(path).filename().string(), sys.p.size(), sys.time);
    writeFileReplacing(xdmfPathFor(path), xdmf.data(), xdmf.size());
}

namespace {
void requireBedSchema(const H5File& f)
{
    const std::string schema = f.hasAttr("/", "schema") ? f.attrString("/", "schema") : std::string("(none)");
    if (schema != kBedSchema)
        throw DemError(fmt::format("{}: schema {} is not a bed file's ({}, written by sinterbed pack as OUT/bed.h5)",
                                   f.path(), schema, kBedSchema));
}

std::string triple(const Vec3& v) { return fmt::format("({:.9g}, {:.9g}, {:.9g})", v.x(), v.y(), v.z()); }

// One size of the stored recipe's [pot] table: empty when the table does not give it, else a
// number in the range a pack recipe allows. A pot of infinite or 1e300 m would hold any bed,
// so every particle would "fit" it and the analysis would run over a pot of nothing.
std::optional<double> potSize(const toml::table& t, const char* key, double lo, double hi, const std::string& path)
{
    const toml::node* n = t["pot"][key].node();
    if (!n) return std::nullopt;
    std::optional<double> v;
    if (auto d = n->as_floating_point()) v = d->get();
    else if (auto i = n->as_integer()) v = static_cast<double>(i->get());
    if (v && std::isfinite(*v) && *v >= lo && *v <= hi) return v;
    std::string shown;
    if (v) {
        shown = fmt::format("{}", *v);
    } else if (auto str = n->as_string()) {
        shown = '"' + config::messageText(str->get()) + '"';
    } else {
        std::ostringstream o;
        n->visit([&](const auto& x) { o << x; });
        shown = config::messageText(o.str());
    }
    throw DemError(fmt::format("{}: its stored recipe (/metadata/recipe) has pot.{} = {}: must be a number in [{}, {}] "
                               "m, as in a pack recipe",
                               path, key, shown, lo, hi));
}

// The pot named by the stored recipe's [pot] table; empty when there is no recipe, it does
// not parse or it gives no size. A size it gives must be possible (potSize).
void potFromRecipe(StoredBed& b, const std::string& path)
{
    if (b.recipeText.empty()) return;
    toml::table t;
    try {
        t = toml::parse(b.recipeText);
    } catch (const toml::parse_error&) {
        return;
    }
    b.potDiameter = potSize(t, "diameter", kMinPotDiameter, kMaxPotDiameter, path);
    b.potHeight = potSize(t, "height", kMinPotHeight, kMaxPotHeight, path);
}

// The centres' box, widened by each sphere's radius, must hold the spheres' volume: a
// bed whose particles sit at one point (or nearly) cannot be a packing.
void requireExtent(const ParticleStore& p, const std::string& path)
{
    Vec3 lo = Vec3::Constant(INFINITY), hi = Vec3::Constant(-INFINITY);
    double solid = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        lo = lo.cwiseMin(p.x[i] - Vec3::Constant(p.radius[i]));
        hi = hi.cwiseMax(p.x[i] + Vec3::Constant(p.radius[i]));
        solid += 4.0 / 3.0 * M_PI * p.radius[i] * p.radius[i] * p.radius[i];
    }
    const Vec3 size = hi - lo;
    const double box = size.x() * size.y() * size.z();
    if (solid > box)
        throw DemError(fmt::format("{}: a degenerate bed: the {} particles' spheres ({:.4g} m3) do not fit in the box "
                                   "around them ({:.4g} x {:.4g} x {:.4g} mm, {:.4g} m3); are they all at one point?",
                                   path, p.size(), solid, 1e3 * size.x(), 1e3 * size.y(), 1e3 * size.z(), box));
}

// A shaped bed's bodies: every granule's unit orientation and a body for each of its materials.
void readShapes(const H5File& f, StoredBed& b, const std::string& path)
{
    if (!f.exists("/particles/orientation")) return;
    const ParticleStore& p = b.particles;
    const std::vector<double> q = f.read<double>("/particles/orientation", 4);
    b.orientation.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Quat qi(q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]);
        if (!qi.coeffs().allFinite() || std::abs(qi.norm() - 1) > 1e-6)
            throw DemError(fmt::format("{}: particle {} has orientation ({}, {}, {}, {}); an orientation is a unit "
                                       "quaternion w, x, y, z",
                                       path, i, q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]));
        b.orientation[i] = qi.normalized();
    }
    if (!f.exists("/shapes"))
        throw DemError(fmt::format("{}: /particles/orientation without /shapes: a bed of shaped granules stores "
                                   "each material's body under /shapes",
                                   path));
    std::uint16_t materials = 0;
    for (std::uint16_t m : p.material) materials = std::max<std::uint16_t>(materials, m + 1);
    for (std::uint16_t k = 0; k < materials; ++k) {
        const std::string g = fmt::format("/shapes/{}", k);
        if (!f.exists(g + "/core_vertices"))
            throw DemError(fmt::format("{}: material {} has granules but no {}/core_vertices", path, k, g));
        StoredShape s;
        s.coreVertices = unflat(f.read<double>(g + "/core_vertices", 3));
        s.rounding = f.attrDouble(g, "rounding");
        s.sphericity = f.attrDouble(g, "sphericity");
        s.boundingRadius = f.attrDouble(g, "bounding_radius");
        if (f.exists(g + "/principal_inertia_per_mass")) {
            const std::vector<double> I = f.read<double>(g + "/principal_inertia_per_mass");
            if (I.size() == 3 && I[0] > 0 && I[0] <= I[1] && I[1] <= I[2] && I[2] < 1e6)
                s.principalInertiaPerMass = Vec3(I[0], I[1], I[2]);
            else
                throw DemError(fmt::format("{}: {}/principal_inertia_per_mass holds {} values; it needs 3 positive "
                                           "moments in ascending order",
                                           path, g, I.size()));
        }
        bool finite = !s.coreVertices.empty();
        for (const Vec3& v : s.coreVertices) finite = finite && v.allFinite() && v.norm() <= s.boundingRadius;
        if (!finite || !(s.rounding > 0 && s.rounding <= 0.5) || !(s.sphericity > 0 && s.sphericity <= 1) ||
            !(s.boundingRadius >= 0.5 && s.boundingRadius < 1e3))
            throw DemError(fmt::format("{}: {} is no rounded body at unit equal-volume diameter (rounding {}, in (0, "
                                       "0.5]; sphericity {}, in (0, 1]; bounding radius {}, at least 0.5; {} core "
                                       "vertices, each finite and inside the bounding ball)",
                                       path, g, s.rounding, s.sphericity, s.boundingRadius, s.coreVertices.size()));
        b.shapes.push_back(std::move(s));
    }
}

// /particles: one row per particle in every dataset, each radius positive and each position and
// velocity finite; what a bed file does not store (forces, masses, liquid) is zero.
void readStoredParticles(const H5File& f, StoredBed& b, const std::string& path)
{
    const std::vector<double> r = f.read<double>("/particles/radius");
    const std::size_t n = r.size();
    // Every dataset of /particles has one row per particle (those this reader does not use too:
    // a file whose columns disagree was not written by the packer).
    for (const std::string& name : f.members("/particles")) {
        const std::size_t rows = f.rows("/particles/" + name);
        if (rows != n)
            throw DemError(fmt::format("{}: /particles/{} has {} rows, /particles/radius {}: every /particles dataset "
                                       "needs one row per particle",
                                       path, name, rows, n));
    }
    if (n == 0) throw DemError(fmt::format("{}: /particles/radius has 0 rows; a bed needs at least one particle", path));
    ParticleStore& p = b.particles;
    p.id = f.read<std::uint32_t>("/particles/id");
    p.material = f.read<std::uint16_t>("/particles/material");
    p.radius = r;
    p.x = unflat(f.read<double>("/particles/position", 3));
    p.v = unflat(f.read<double>("/particles/velocity", 3));
    p.w.assign(n, Vec3::Zero());
    p.mass.assign(n, 0.0);
    p.invMass.assign(n, 0.0);
    p.invInertia.assign(n, 0.0);
    p.liquid.assign(n, 0.0);
    p.f.assign(n, Vec3::Zero());
    p.t.assign(n, Vec3::Zero());
    p.xAtBuild = p.x;
    for (std::size_t i = 0; i < n; ++i) {
        if (!(std::isfinite(r[i]) && r[i] > 0.0))
            throw DemError(fmt::format("{}: particle {} has radius {} m; a radius must be positive and finite", path, i,
                                       r[i]));
        if (!p.x[i].allFinite())
            throw DemError(fmt::format("{}: particle {} has position {} m; a position must be finite", path, i,
                                       triple(p.x[i])));
        if (!p.v[i].allFinite())
            throw DemError(fmt::format("{}: particle {} has velocity {} m/s; a velocity must be finite", path, i,
                                       triple(p.v[i])));
    }
}

// The stored report is only shown beside the new analysis, so a damaged or missing
// one is no reason to refuse the bed: what cannot be read is NaN (or no profile).
BedReport readStoredReport(const H5File& f, std::size_t n)
{
    BedReport rep;
    rep.particles = n;
    const bool hasReport = f.exists("/report");
    auto stored = [&](const char* name) {
        if (!hasReport || !f.hasAttr("/report", name)) return std::nan("");
        try {
            return f.attrDouble("/report", name);
        } catch (const DemError&) {
            return std::nan("");
        }
    };
    rep.bedHeight = stored("bed_height");
    rep.meanDiameter = stored("mean_diameter");
    rep.sauterDiameter = stored("sauter_diameter");
    rep.porosityOverall = stored("porosity_overall");
    rep.porosityCore = stored("porosity_core");
    rep.firstMinimumFromWall = stored("radial_first_minimum_from_wall");
    auto profile = [&](const char* name) {
        std::vector<ProfilePoint> out;
        if (!f.exists(name)) return out;
        try {
            const std::vector<double> d = f.read<double>(name, 2);
            for (std::size_t k = 0; k + 1 < d.size(); k += 2) out.push_back({d[k], d[k + 1]});
        } catch (const DemError&) {
        }
        return out;
    };
    rep.radial = profile("/report/radial_porosity");
    rep.axial = profile("/report/axial_porosity");
    return rep;
}

} // namespace

void checkBedFitsPot(const ParticleStore& p, double potDiameter, std::optional<double> potHeight,
                     const std::string& path)
{
    const double R = 0.5 * potDiameter;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double r = p.radius[i], rho = std::hypot(p.x[i].x(), p.x[i].y()), z = p.x[i].z();
        if (2.0 * r >= potDiameter)
            throw DemError(fmt::format("{}: particle {} has diameter {:.6g} mm, not smaller than the pot's {:.6g} mm",
                                       path, i, 2e3 * r, 1e3 * potDiameter));
        if (rho > R + r)
            throw DemError(fmt::format("{}: particle {} (radius {:.6g} mm) lies wholly outside the pot: its centre is "
                                       "{:.6g} mm from the axis, the wall {:.6g} mm",
                                       path, i, 1e3 * r, 1e3 * rho, 1e3 * R));
        if (z < -r)
            throw DemError(fmt::format("{}: particle {} (radius {:.6g} mm) lies wholly below the pot's floor (z = 0): "
                                       "its centre is at z = {:.6g} mm",
                                       path, i, 1e3 * r, 1e3 * z));
        if (potHeight && z > *potHeight + r)
            throw DemError(fmt::format("{}: particle {} (radius {:.6g} mm) lies wholly above the pot's top (z = {:.6g} "
                                       "mm): its centre is at z = {:.6g} mm",
                                       path, i, 1e3 * r, 1e3 * *potHeight, 1e3 * z));
    }
}

StoredBed readBedFile(const std::string& path)
{
    H5File f = H5File::open(path);
    requireBedSchema(f);
    StoredBed b;
    b.schema = kBedSchema;
    b.recipeText = storedText(f, "recipe").value_or(std::string());
    b.codeVersion = f.hasAttr("/", "code_version") ? f.attrString("/", "code_version") : std::string("unknown");
    potFromRecipe(b, path);
    readStoredParticles(f, b, path);
    requireExtent(b.particles, path);
    readShapes(f, b, path);
    if (b.potDiameter) checkBedFitsPot(b.particles, *b.potDiameter, b.potHeight, path);
    b.report = readStoredReport(f, b.particles.size());
    return b;
}

void updateBedReport(const std::string& path, const BedReport& rep)
{
    requireBedSchema(H5File::open(path)); // refuses what is not a bed file before anything is written
    // A link is followed: its target is the bed that gets the new report.
    std::error_code ec;
    const std::string target = std::filesystem::canonical(path, ec).string();
    if (ec) throw DemError(fmt::format("{}: {}", path, ec.message()));
    H5File f = H5File::openForUpdate(target);
    if (!f.exists("/report")) f.group("/report"); // a damaged file's report is made anew
    for (const char* a : kAnalysisAttributes) f.removeAttr("/report", a);
    f.remove("/report/radial_porosity");
    f.remove("/report/axial_porosity");
    writeAnalysis(f, rep);
    f.removeAttr("/report", "reanalysed_by");
    f.attr("/report", "reanalysed_by", std::string(SINTERBED_DEM_VERSION));
    f.close(); // the file in memory replaces the target, or the target stays as it was
}

double bedPackWallTime(const std::string& path)
{
    return H5File::open(path).attrDouble("/report", "wall_time");
}

} // namespace sinterbed::dem
