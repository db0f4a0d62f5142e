// Rounded granules against STL walls: the contact is the core's distance to the nearest facet
// (GJK against the facet as a flat core), so a mesh feature a body's corners do not reach (the
// edge of a fin under a face) is felt, and the overlap is the rounding minus the distance the
// geometry gives in closed form; a body dropped on an STL floor comes to rest on it.
#include "dem_test_support.hpp"
#include "sinterbed/dem/shape/rounded_shapes.hpp"
#include "sinterbed/dem/shape/rounded_solid.hpp"
#include "sinterbed/dem/shape/shape_spec.hpp"
#include "sinterbed/dem/wall/mesh_wall.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace sinterbed::dem;
using namespace sinterbed::dem::testing;

namespace {

const double kRounding = 0.2;

std::unique_ptr<DemSystem> oneCube(const Vec3& x, const Eigen::Quaterniond& q, double radius = 0.002)
{
    PairSetup s;
    s.E = 1e8;
    s.e = 0.4;
    s.mu = 0.5;
    auto sys = makeSystem(s);
    sys->shape = std::make_unique<RoundedShapes>(
        std::vector<RoundedSolid>{makeRoundedSolid(platonicShape("cube", kRounding))});
    sys->domainLo = Vec3::Constant(-0.05);
    sys->domainHi = Vec3::Constant(0.05);
    sys->addParticle(0, radius, x);
    sys->p.orientation[0] = q;
    return sys;
}

// The core's lowest point in the world (its support point along -z).
double coreBottom(const DemSystem& sys)
{
    const RoundedSolid& A = *sys.shape->solid(0);
    double z = 1e300;
    for (const Vec3& v : A.core.vertices) z = std::min(z, (sys.p.x[0] + sys.p.orientation[0] * (sys.p.scale[0] * v)).z());
    return z;
}

std::vector<Triangle> plate(double half, double z)
{
    const Vec3 a(-half, -half, z), b(half, -half, z), c(half, half, z), d(-half, half, z);
    return {Triangle{a, b, c}, Triangle{a, c, d}};
}

} // namespace

// A face, an edge and a corner of the core down onto a plate: the overlap is the rounding minus
// the height of the core's lowest point above the plate.
TEST(ShapedMeshWall, OverlapWithAPlateIsTheRoundingLessTheCoresHeight)
{
    const Eigen::Quaterniond face = Eigen::Quaterniond::Identity();
    const Eigen::Quaterniond edge(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()));
    const Eigen::Quaterniond corner = Eigen::Quaterniond(Eigen::AngleAxisd(std::atan(std::sqrt(0.5)), Vec3::UnitY())) *
                                      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 4, Vec3::UnitX()));
    for (const Eigen::Quaterniond& q : {face, edge, corner}) {
        auto sys = oneCube(Vec3(0.0003, -0.0002, 0.01), q);
        const double ra = sys->p.scale[0] * sys->shape->solid(0)->rounding;
        for (const double gap : {0.7 * ra, 0.2 * ra, 0.95 * ra}) {
            const MeshWall floor(0, plate(0.02, coreBottom(*sys) - gap), MeshWall::Sides::Both);
            EXPECT_NEAR(sys->shape->wallOverlap(sys->p, 0, floor), ra - gap, 1e-12 * ra);
        }
    }
}

// A vertical fin whose top edge runs under the middle of the cube's bottom face: no corner of
// the core is near it (each is half the face's width away), yet the face meets the edge; the
// overlap is the rounding less the edge's distance below the face.
TEST(ShapedMeshWall, AFinUnderAFaceIsFeltThoughNoCornerIsNearIt)
{
    auto sys = oneCube(Vec3(0.0, 0.0, 0.01), Eigen::Quaterniond::Identity());
    const double ra = sys->p.scale[0] * sys->shape->solid(0)->rounding;
    const double gap = 0.4 * ra, top = coreBottom(*sys) - gap, L = 0.02;
    const Vec3 a(-L, 0, top - L), b(L, 0, top - L), c(L, 0, top), d(-L, 0, top);
    const MeshWall fin(0, {Triangle{a, b, c}, Triangle{a, c, d}}, MeshWall::Sides::Both);
    EXPECT_NEAR(sys->shape->wallOverlap(sys->p, 0, fin), ra - gap, 1e-12 * ra);
    // the corners alone: each is (half the face's width, gap) from the edge, out of contact
    const RoundedSolid& A = *sys->shape->solid(0);
    double nearest = 1e300;
    for (const Vec3& v : A.core.vertices) {
        Vec3 n;
        nearest = std::min(nearest, fin.distance(sys->p.x[0] + sys->p.scale[0] * v, n));
    }
    EXPECT_GT(nearest, 2 * ra);
}

// Dropped onto an STL floor raised above the grid, a rounded cube comes to rest on it: slower
// than 1 mm/s, its rounding pressed into the floor by a positive overlap below a tenth of it,
// its core above the floor; and the run raises no error.
TEST(ShapedMeshWall, ACubeDroppedOnAnStlFloorComesToRestOnIt)
{
    const double floorZ = 0.005;
    auto sys = oneCube(Vec3(0.0, 0.0, 0.012), Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec3(1, 2, 0).normalized())));
    sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Zero(), Vec3::UnitZ()));
    sys->walls.push_back(std::make_unique<MeshWall>(0, plate(0.03, floorZ), MeshWall::Sides::Both));
    sys->gravity = Vec3(0, 0, -9.81);
    sys->dt = 2e-6;  // a twentieth of the 4 mm cube's Rayleigh time
    sys->run(200000); // 0.4 s
    const double ra = sys->p.scale[0] * sys->shape->solid(0)->rounding;
    const double overlap = sys->shape->wallOverlap(sys->p, 0, *sys->walls[1]);
    EXPECT_LT(sys->p.v[0].norm(), 1e-3);
    EXPECT_GT(overlap, 0.0);
    EXPECT_LT(overlap, 0.1 * ra);
    EXPECT_GT(coreBottom(*sys), floorZ);
    EXPECT_GT(sys->p.x[0].z(), floorZ);
}

// On an STL floor a resting face keeps its corners' contacts, each with its own friction
// history (as on the grid): below the friction angle the cube stays put, above it it slides
// at g (sin a - mu cos a).
TEST(ShapedMeshWall, ARoundedCubeOnAnStlInclineSlidesAboveTheFrictionAngleOnly)
{
    const double mu = 0.4, critical = std::atan(mu), g = 9.81, offset = 5.0 * M_PI / 180.0;
    auto onIncline = [&](double angle) {
        PairSetup s;
        s.mu = mu;
        s.e = 0.3;
        auto sys = makeSystem(s);
        const RoundedSolid c = makeRoundedSolid(platonicShape("cube", 0.2));
        sys->shape = std::make_unique<RoundedShapes>(std::vector<RoundedSolid>{c});
        sys->domainLo = Vec3::Constant(-1);
        sys->domainHi = Vec3::Constant(1);
        sys->walls.push_back(std::make_unique<MeshWall>(0, plate(0.5, 0.0), MeshWall::Sides::Both));
        sys->gravity = 9.81 * Vec3(std::sin(angle), 0.0, -std::cos(angle));
        sys->dt = 1e-5;
        sys->addParticle(0, 0.005, Vec3(0, 0, 0.005 * c.extents[2]));
        return sys;
    };
    {
        auto sys = onIncline(critical - offset);
        sys->run(20000); // 0.2 s: the landing's bounce has died away
        const double x0 = sys->p.x[0].x();
        sys->run(30000);
        EXPECT_LT(std::abs(sys->p.x[0].x() - x0), 2e-5) << "it crept below the friction angle";
    }
    {
        const double angle = critical + offset, expected = g * (std::sin(angle) - mu * std::cos(angle));
        auto sys = onIncline(angle);
        sys->run(20000);
        const double v0 = sys->p.v[0].x();
        sys->run(30000);
        EXPECT_NEAR((sys->p.v[0].x() - v0) / 0.3, expected, 0.03 * expected);
    }
}

// A cube dropped face-down onto the top edge of a thin STL fin is held by the edge: no corner
// is near it, so only the core's distance to the mesh stops the face. The run raises no error
// (a core crossing a facet would), and the core never reaches the fin.
TEST(ShapedMeshWall, ACubeDroppedOnAFinsEdgeIsHeldByIt)
{
    auto sys = oneCube(Vec3(0.0, 0.0, 0.016), Eigen::Quaterniond::Identity());
    const double L = 0.02, top = 0.01;
    const Vec3 a(-L, 0, 0), b(L, 0, 0), c(L, 0, top), d(-L, 0, top);
    sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Zero(), Vec3::UnitZ()));
    sys->walls.push_back(std::make_unique<MeshWall>(0, std::vector<Triangle>{Triangle{a, b, c}, Triangle{a, c, d}},
                                                    MeshWall::Sides::Both));
    sys->gravity = Vec3(0, 0, -9.81);
    sys->dt = 2e-6;
    const double ra = sys->p.scale[0] * sys->shape->solid(0)->rounding;
    double deepest = -1;
    for (int k = 0; k < 100; ++k) {
        ASSERT_NO_THROW(sys->run(1000));
        deepest = std::max(deepest, sys->shape->wallOverlap(sys->p, 0, *sys->walls[1]));
    }
    EXPECT_GT(deepest, 0.0) << "the cube never reached the fin";
    EXPECT_LT(deepest, ra) << "the core reached the fin";
}
