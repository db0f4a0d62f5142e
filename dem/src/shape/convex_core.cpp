// GJK distance between convex cores: the simplex of support points of the
// Minkowski difference A - B is reduced each iteration to the face, edge or
// vertex nearest the origin (its Voronoi region), and a new support point is
// taken against that nearest point, until the support point brings it no
// nearer. For polytopes this ends after finitely many steps on the exact
// closest features; the barycentric weights of the final simplex give the
// closest points on A and on B.
#include "sinterbed/dem/shape/convex_core.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace sinterbed::dem {

Vec3 supportPoint(const ConvexCore& core, const Placement& at, const Vec3& dir)
{
    const Vec3 local = at.orientation.conjugate() * dir;
    std::size_t best = 0;
    double bestDot = -std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < core.vertices.size(); ++k) {
        const double d = core.vertices[k].dot(local);
        if (d > bestDot) {
            bestDot = d;
            best = k;
        }
    }
    return at.position + at.orientation * (at.scale * core.vertices[best]);
}

namespace {

// One support point of A - B with the points of A and B it came from, and their vertices.
struct SupportPair {
    Vec3 w, a, b;
    std::uint32_t ia = 0, ib = 0;
};

// The simplex, its size and the barycentric weights of its point nearest the origin.
struct Simplex {
    std::array<SupportPair, 4> p;
    std::array<double, 4> lambda{};
    int size = 0;

    // Whether the simplex already holds the point w of the difference.
    bool holds(const Vec3& w) const
    {
        for (int k = 0; k < size; ++k)
            if ((p[k].w - w).squaredNorm() == 0.0) return true;
        return false;
    }

    Vec3 nearest() const
    {
        Vec3 v = Vec3::Zero();
        for (int k = 0; k < size; ++k) v += lambda[k] * p[k].w;
        return v;
    }
    // Keep only the points whose weight is used (in their order), renormalised.
    void keep(std::initializer_list<std::pair<int, double>> kept)
    {
        std::array<SupportPair, 4> q;
        std::array<double, 4> l{};
        int n = 0;
        for (const auto& [k, w] : kept) {
            q[n] = p[k];
            l[n] = w;
            ++n;
        }
        p = q;
        lambda = l;
        size = n;
    }
};

void nearestOnSegment(Simplex& s)
{
    const Vec3 a = s.p[0].w, b = s.p[1].w;
    const Vec3 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? -a.dot(ab) / len2 : 0.0;
    if (t <= 0.0) s.keep({{0, 1.0}});
    else if (t >= 1.0) s.keep({{1, 1.0}});
    else s.keep({{0, 1.0 - t}, {1, t}});
}

// Ericson's closest point of a triangle to a point (here the origin), by Voronoi regions.
// Returns the squared distance; i, j, k index the triangle's corners in the simplex.
struct TriangleNearest {
    int n = 0;                    // points kept
    std::array<int, 3> idx{};     // their simplex indices
    std::array<double, 3> w{};    // their weights
    double dist2 = 0;
};

TriangleNearest nearestOnTriangle(const Simplex& s, int i, int j, int k)
{
    const Vec3 a = s.p[i].w, b = s.p[j].w, c = s.p[k].w;
    const Vec3 ab = b - a, ac = c - a;
    TriangleNearest r;
    auto finish = [&](std::initializer_list<std::pair<int, double>> kept) {
        Vec3 v = Vec3::Zero();
        r.n = 0;
        for (const auto& [q, wt] : kept) {
            r.idx[r.n] = q;
            r.w[r.n] = wt;
            ++r.n;
            v += wt * s.p[q].w;
        }
        r.dist2 = v.squaredNorm();
        return r;
    };
    const double d1 = ab.dot(-a), d2 = ac.dot(-a);
    if (d1 <= 0.0 && d2 <= 0.0) return finish({{i, 1.0}});
    const double d3 = ab.dot(-b), d4 = ac.dot(-b);
    if (d3 >= 0.0 && d4 <= d3) return finish({{j, 1.0}});
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
        const double v = d1 / (d1 - d3);
        return finish({{i, 1.0 - v}, {j, v}});
    }
    const double d5 = ab.dot(-c), d6 = ac.dot(-c);
    if (d6 >= 0.0 && d5 <= d6) return finish({{k, 1.0}});
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
        const double w = d2 / (d2 - d6);
        return finish({{i, 1.0 - w}, {k, w}});
    }
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
        const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        return finish({{j, 1.0 - w}, {k, w}});
    }
    const double denom = 1.0 / (va + vb + vc);
    const double v = vb * denom, w = vc * denom;
    return finish({{i, 1.0 - v - w}, {j, v}, {k, w}});
}

void keepTriangle(Simplex& s, const TriangleNearest& t)
{
    if (t.n == 1) s.keep({{t.idx[0], t.w[0]}});
    else if (t.n == 2) s.keep({{t.idx[0], t.w[0]}, {t.idx[1], t.w[1]}});
    else s.keep({{t.idx[0], t.w[0]}, {t.idx[1], t.w[1]}, {t.idx[2], t.w[2]}});
}

// The tetrahedron: the origin inside it means the cores intersect (returns false).
// Otherwise the nearest of the faces the origin lies outside of (a face's plane
// separates the origin from the fourth corner; every face of a flat one counts).
bool nearestOnTetrahedron(Simplex& s)
{
    static constexpr int kFace[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
    const double scale = std::max({s.p[0].w.norm(), s.p[1].w.norm(), s.p[2].w.norm(), s.p[3].w.norm()});
    TriangleNearest best;
    best.dist2 = std::numeric_limits<double>::infinity();
    bool outsideAny = false;
    for (const auto& f : kFace) {
        const Vec3 a = s.p[f[0]].w;
        const Vec3 nrm = (s.p[f[1]].w - a).cross(s.p[f[2]].w - a);
        const double signOrigin = (-a).dot(nrm);
        const double signOpposite = (s.p[f[3]].w - a).dot(nrm);
        const bool flat = std::abs(signOpposite) <= 1e-12 * scale * scale * scale;
        if (!flat && signOrigin * signOpposite >= 0.0) continue;
        outsideAny = true;
        const TriangleNearest t = nearestOnTriangle(s, f[0], f[1], f[2]);
        if (t.dist2 < best.dist2) best = t;
    }
    if (!outsideAny) return false;
    keepTriangle(s, best);
    return true;
}

} // namespace

CoreDistance coreDistance(const ConvexCore& a, const Placement& pa, const ConvexCore& b, const Placement& pb,
                          double relTol)
{
    if (a.vertices.empty() || b.vertices.empty()) throw DemError("coreDistance: a core without vertices");
    return coreDistance(OrientedCore(a, pa), OrientedCore(b, pb), relTol);
}

namespace {

// The support pair of vertices ia of A and ib of B.
SupportPair pairOf(const OrientedCore& ca, const OrientedCore& cb, std::uint32_t ia, std::uint32_t ib)
{
    SupportPair s;
    s.ia = ia;
    s.ib = ib;
    s.a = ca.vertex(ia);
    s.b = cb.vertex(ib);
    s.w = s.a - s.b;
    return s;
}

// The cached simplex at the bodies' new places, reduced to its part nearest the origin; false
// when there is none, it names a vertex the cores do not have, or it has become degenerate.
bool seedFromCache(const OrientedCore& ca, const OrientedCore& cb, const SimplexCache& cache, Simplex& s)
{
    if (cache.size < 1 || cache.size > 3) return false;
    const std::size_t na = ca.vertices->size(), nb = cb.vertices->size();
    s.size = 0;
    for (int k = 0; k < cache.size; ++k) {
        if (cache.a[k] >= na || cache.b[k] >= nb) return false;
        const SupportPair q = pairOf(ca, cb, cache.a[k], cache.b[k]);
        if (!s.holds(q.w)) s.p[s.size++] = q;
    }
    if (s.size == 1) s.lambda[0] = 1.0;
    else if (s.size == 2) nearestOnSegment(s);
    else keepTriangle(s, nearestOnTriangle(s, 0, 1, 2));
    return s.nearest().allFinite();
}

} // namespace

CoreDistance coreDistance(const OrientedCore& ca, const OrientedCore& cb, double relTol, const Vec3& start,
                          SimplexCache* cache)
{
    auto support = [&](const Vec3& d) { return pairOf(ca, cb, static_cast<std::uint32_t>(ca.supportIndex(-d)),
                                                      static_cast<std::uint32_t>(cb.supportIndex(d))); };
    CoreDistance out;
    Simplex s;
    if (!cache || !seedFromCache(ca, cb, *cache, s)) {
        Vec3 d = start.squaredNorm() > 0.0 ? start : Vec3(cb.position - ca.position);
        if (d.squaredNorm() == 0.0) d = Vec3::UnitZ();
        s.p[0] = support(-d);
        s.lambda[0] = 1.0;
        s.size = 1;
    }
    auto forget = [&] {
        if (cache) cache->size = 0;
    };
    Vec3 v = s.nearest();
    // The scale of the difference's points, for the test of the origin on the simplex.
    double scale2 = 0.0;
    for (int k = 0; k < s.size; ++k) scale2 = std::max(scale2, s.p[k].w.squaredNorm());
    scale2 = std::max(scale2, 1e-300);
    constexpr int kMaxIterations = 128;
    for (out.iterations = 1; out.iterations <= kMaxIterations; ++out.iterations) {
        const double v2 = v.squaredNorm();
        // The origin on the simplex: the cores touch or overlap.
        if (v2 <= 1e-28 * scale2) {
            out.intersecting = true;
            forget();
            return out;
        }
        const SupportPair w = support(v);
        // No nearer support point: v is the Minkowski difference's nearest point.
        if (v2 - v.dot(w.w) <= relTol * v2) break;
        if (s.holds(w.w)) break;
        Simplex next = s;
        next.p[next.size++] = w;
        if (next.size == 2) nearestOnSegment(next);
        else if (next.size == 3) keepTriangle(next, nearestOnTriangle(next, 0, 1, 2));
        else if (!nearestOnTetrahedron(next)) {
            out.intersecting = true;
            forget();
            return out;
        }
        const Vec3 vNext = next.nearest();
        // Rounding can stall the descent on a degenerate simplex: keep the best one found.
        if (vNext.squaredNorm() >= v2) break;
        s = next;
        v = vNext;
    }
    out.pointA = Vec3::Zero();
    out.pointB = Vec3::Zero();
    for (int k = 0; k < s.size; ++k) {
        out.pointA += s.lambda[k] * s.p[k].a;
        out.pointB += s.lambda[k] * s.p[k].b;
    }
    out.distance = v.norm();
    out.normal = -v / out.distance;
    if (cache) {
        cache->size = s.size;
        for (int k = 0; k < s.size; ++k) {
            cache->a[k] = s.p[k].ia;
            cache->b[k] = s.p[k].ib;
        }
    }
    return out;
}

RoundedContact roundedContact(const ConvexCore& a, const Placement& pa, double ra, const ConvexCore& b,
                              const Placement& pb, double rb)
{
    return roundedContact(OrientedCore(a, pa), ra, OrientedCore(b, pb), rb);
}

RoundedContact roundedContact(const OrientedCore& a, double ra, const OrientedCore& b, double rb, const Vec3& start,
                              SimplexCache* cache)
{
    RoundedContact c;
    const CoreDistance d = coreDistance(a, b, 1e-13, start, cache);
    if (d.intersecting) {
        c.touching = c.coresIntersect = true;
        return c;
    }
    c.overlap = ra + rb - d.distance;
    c.touching = c.overlap > 0.0;
    c.normal = d.normal;
    // Midway between the two rounded surfaces' deepest points along the normal.
    c.point = 0.5 * ((d.pointA + ra * d.normal) + (d.pointB - rb * d.normal));
    return c;
}

} // namespace sinterbed::dem
