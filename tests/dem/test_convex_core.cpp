// Distance between convex cores (GJK) against closed forms: a point (a sphere's
// core) over a face, a vertex over a face, two crossed edges, two parallel faces,
// two tetrahedra apex to apex, each in several orientations of the whole
// configuration; and a cube rolling over its edge on a flat core, whose distance
// follows H - a (cos t + sin t) through the change of the nearest vertex.
#include "sinterbed/dem/shape/convex_core.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sinterbed::dem;

namespace {

ConvexCore box(double hx, double hy, double hz)
{
    ConvexCore c;
    for (int sx : {-1, 1})
        for (int sy : {-1, 1})
            for (int sz : {-1, 1}) c.vertices.emplace_back(sx * hx, sy * hy, sz * hz);
    return c;
}

ConvexCore cube(double half) { return box(half, half, half); }

ConvexCore point() { return ConvexCore{{Vec3::Zero()}}; }

// A regular tetrahedron of circumradius sqrt(3), its apex at (1, 1, 1).
ConvexCore tetrahedron(double sign = 1.0)
{
    return ConvexCore{{sign * Vec3(1, 1, 1), sign * Vec3(1, -1, -1), sign * Vec3(-1, 1, -1), sign * Vec3(-1, -1, 1)}};
}

// Rigid motions applied to a whole configuration: the identity, then seeded random ones.
std::vector<Placement> motions()
{
    std::vector<Placement> m(1);
    std::mt19937_64 rng(7);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int k = 0; k < 6; ++k) {
        Placement p;
        p.orientation = Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
        p.position = Vec3(g(rng), g(rng), g(rng)) * 3.0;
        m.push_back(p);
    }
    return m;
}

Placement moved(const Placement& motion, const Vec3& position, const Quat& orientation = Quat::Identity())
{
    return {motion.position + motion.orientation * position, motion.orientation * orientation};
}

// The distance and the normal of a and b, placed as given and then moved by every motion.
void expectDistance(const ConvexCore& a, const Placement& pa, const ConvexCore& b, const Placement& pb,
                    double distance, const Vec3& normal)
{
    for (const Placement& m : motions()) {
        const CoreDistance d = coreDistance(a, moved(m, pa.position, pa.orientation), b,
                                            moved(m, pb.position, pb.orientation));
        ASSERT_FALSE(d.intersecting);
        EXPECT_NEAR(d.distance, distance, 1e-9 * distance);
        EXPECT_LT((d.normal - m.orientation * normal).norm(), 1e-9);
        EXPECT_NEAR((d.pointB - d.pointA).norm(), d.distance, 1e-12);
        EXPECT_LT(d.iterations, 100);
    }
}

const double kGaps[] = {1e-3, 0.05, 0.7, 4.0};

} // namespace

TEST(ConvexCore, PointOverAFace)
{
    const Quat tilt(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
    for (double h : kGaps) {
        // a point above the tilted cube's top face (local z = 1), inside its outline
        const Vec3 above = tilt * Vec3(0.3, -0.4, 1.0 + h);
        expectDistance(cube(1.0), {Vec3::Zero(), tilt}, point(), {above}, h, tilt * Vec3::UnitZ());
    }
}

TEST(ConvexCore, VertexOverAFace)
{
    // a tetrahedron whose only lowest vertex is its local origin
    const ConvexCore spike{{Vec3::Zero(), Vec3(1, 0, 1), Vec3(-0.5, 0.8, 1.2), Vec3(-0.5, -0.8, 1.1)}};
    for (double h : kGaps) expectDistance(cube(1.0), {}, spike, {Vec3(0.2, 0.1, 1.0 + h)}, h, Vec3::UnitZ());
}

TEST(ConvexCore, CrossedEdges)
{
    // cube a turned 45 deg about x: its top edge runs along x at z = sqrt 2;
    // cube b turned 45 deg about y: its bottom edge runs along y at z = zb - sqrt 2
    const Quat aboutX(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX())), aboutY(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitY()));
    for (double h : kGaps)
        expectDistance(cube(1.0), {Vec3::Zero(), aboutX}, cube(1.0), {Vec3(0, 0, 2 * std::sqrt(2.0) + h), aboutY}, h,
                       Vec3::UnitZ());
}

TEST(ConvexCore, ParallelFaces)
{
    for (double h : kGaps) {
        expectDistance(cube(1.0), {}, cube(1.0), {Vec3(0.3, 0.2, 2.0 + h)}, h, Vec3::UnitZ());
        // a thin plate under a cube, offset so that only part of the faces face each other
        expectDistance(box(5, 5, 0.1), {}, cube(0.5), {Vec3(4.8, -4.9, 0.6 + h)}, h, Vec3::UnitZ());
    }
}

TEST(ConvexCore, TetrahedraApexToApex)
{
    // apexes at (1, 1, 1) and (1 + s)(1, 1, 1): both bodies lie behind their apexes
    for (double s : kGaps)
        expectDistance(tetrahedron(), {}, tetrahedron(-1.0), {Vec3(1, 1, 1) * (2.0 + s)}, s * std::sqrt(3.0),
                       Vec3(1, 1, 1).normalized());
}

// A finely faceted ball (600 vertices on the unit sphere, one of them on the query
// axis) and a point outside on that axis: the vertex is the hull's farthest point in
// that direction, so the distance is |c| - 1, reached only after GJK has walked over
// many facets to that vertex.
TEST(ConvexCore, PointOverAFacetedBallFindsTheNearestVertex)
{
    ConvexCore ball;
    const int n = 600;
    for (int k = 0; k < n; ++k) {
        const double z = 1.0 - (k + 0.5) * 2.0 / n, rho = std::sqrt(1.0 - z * z);
        const double phi = k * M_PI * (3.0 - std::sqrt(5.0));
        ball.vertices.emplace_back(rho * std::cos(phi), rho * std::sin(phi), z);
    }
    const Vec3 axis = ball.vertices[237];
    // the ball's centre off its reference point, so that GJK does not start on the axis
    const Vec3 centre(0.9, -0.6, 0.4);
    for (Vec3& v : ball.vertices) v += centre;
    for (double h : kGaps) expectDistance(ball, {}, point(), {centre + axis * (1.0 + h)}, h, axis);
}

TEST(ConvexCore, CoresThatOverlapAreReported)
{
    EXPECT_TRUE(coreDistance(cube(1.0), {}, cube(1.0), {Vec3(0.5, 0.5, 1.9)}).intersecting);
    EXPECT_TRUE(coreDistance(cube(1.0), {}, point(), {Vec3(0.1, 0.2, 0.3)}).intersecting);
    const RoundedContact c = roundedContact(cube(1.0), {}, 0.1, cube(1.0), {Vec3(0.5, 0.5, 1.9)}, 0.1);
    EXPECT_TRUE(c.touching);
    EXPECT_TRUE(c.coresIntersect);
}

// A rounded cube (core half-size 1, rounding 0.2) turned by t about y over a flat slab,
// centre 1.5 above it: the core's lowest point is 1.5 - (cos t + sin t) above the slab
// for t in [0, pi/2], so the overlap 0.2 - that is continuous, also where the nearest
// feature changes from face to edge to face.
TEST(ConvexCore, CubeRollingOverItsEdgeHasAContinuousOverlap)
{
    const ConvexCore slab = box(50, 50, 1);
    const Placement slabAt{Vec3(0, 0, -1)};
    const int n = 2000;
    double previous = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double t = 0.5 * M_PI * k / n;
        const Placement cubeAt{Vec3(0.3, -0.2, 1.5), Quat(Eigen::AngleAxisd(t, Vec3::UnitY()))};
        const RoundedContact c = roundedContact(slab, slabAt, 0.0, cube(1.0), cubeAt, 0.2);
        ASSERT_FALSE(c.coresIntersect);
        const double expected = 0.2 - (1.5 - (std::cos(t) + std::sin(t)));
        EXPECT_NEAR(c.overlap, expected, 1e-12) << "t = " << t;
        EXPECT_LT((c.normal - Vec3::UnitZ()).norm(), 1e-9);
        if (k > 0) EXPECT_LT(std::abs(c.overlap - previous), std::sqrt(2.0) * 0.5 * M_PI / n + 1e-12);
        previous = c.overlap;
    }
}

// The same roll, each search started from the simplex the one before it ended on (as a pair's
// history carries it from step to step): the closed form still holds, the search ends in
// fewer support points than one started along the last normal alone, and a cache naming
// vertices the cores do not have is passed over.
TEST(ConvexCore, ASearchFromTheLastSimplexGivesTheSameDistanceInFewerSteps)
{
    const ConvexCore slab = box(50, 50, 1), c1 = cube(1.0);
    const Placement slabAt{Vec3(0, 0, -1)};
    const int n = 2000;
    SimplexCache cache;
    Vec3 last = Vec3::Zero();
    long warm = 0, cold = 0;
    for (int k = 0; k <= n; ++k) {
        const double t = 0.5 * M_PI * k / n;
        const OrientedCore a(slab, slabAt), b(c1, {Vec3(0.3, -0.2, 1.5), Quat(Eigen::AngleAxisd(t, Vec3::UnitY()))});
        const CoreDistance w = coreDistance(a, b, 1e-13, last, &cache);
        const CoreDistance c = coreDistance(a, b, 1e-13, last);
        ASSERT_FALSE(w.intersecting);
        EXPECT_NEAR(w.distance, 1.5 - (std::cos(t) + std::sin(t)), 1e-12) << "t = " << t;
        EXPECT_LT((w.normal - Vec3::UnitZ()).norm(), 1e-9);
        EXPECT_GE(cache.size, 1);
        warm += w.iterations;
        cold += c.iterations;
        last = w.normal;
    }
    EXPECT_LT(warm, 0.6 * cold) << "warm " << warm << " against cold " << cold << " iterations";

    SimplexCache stale;
    stale.size = 3;
    stale.a = {0, 1, 999};
    stale.b = {2, 3, 4};
    const OrientedCore a(slab, slabAt), b(c1, {Vec3(0.3, -0.2, 1.5)});
    const CoreDistance d = coreDistance(a, b, 1e-13, Vec3::Zero(), &stale);
    EXPECT_NEAR(d.distance, 0.5, 1e-12);
    EXPECT_GE(stale.size, 1);
}

TEST(ConvexCore, EmptyCoreIsAnError)
{
    EXPECT_THROW(coreDistance(ConvexCore{}, {}, cube(1.0), {}), DemError);
}
