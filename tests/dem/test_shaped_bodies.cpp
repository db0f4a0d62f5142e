// Rounded granules in the engine against mechanics: a free tumbling body keeps
// its energy and angular momentum; spun near its intermediate axis it flips
// (Dzhanibekov) and near the others it does not; a rounded cube on an incline
// stays below tan(angle) = mu and slides above it at g (sin - mu cos); dropped
// flat on the grid it rebounds with the input restitution and without spin; two
// bodies colliding off-centre with friction keep the total linear and angular
// momentum; spheres given as point cores move as the sphere engine's.
#include "dem_test_support.hpp"

#include "sinterbed/dem/io/bed_file.hpp"
#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/size_sampler.hpp"
#include "sinterbed/dem/shape/rounded_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <omp.h>
#include <random>
#include <unistd.h>

using namespace sinterbed::dem;
using namespace sinterbed::dem::testing;

namespace {

RoundedSolid cube(double rounding) { return makeRoundedSolid(platonicShape("cube", rounding)); }

RoundedSolid irregular()
{
    ShapeSpec s;
    s.kind = ShapeKind::Polyhedron;
    s.corners = 9;
    s.elongation = 0.7;
    s.flatness = 0.6;
    s.seed = 5;
    s.rounding = 0.3;
    return makeRoundedSolid(s);
}

std::unique_ptr<DemSystem> shapedSystem(const PairSetup& setup, const RoundedSolid& solid)
{
    auto sys = makeSystem(setup);
    sys->shape = std::make_unique<RoundedShapes>(std::vector<RoundedSolid>{solid});
    sys->domainLo = Vec3::Constant(-1);
    sys->domainHi = Vec3::Constant(1);
    return sys;
}

Vec3 worldMomentum(const DemSystem& s, std::size_t i)
{
    const Eigen::Matrix3d R = s.p.orientation[i].toRotationMatrix();
    return R * s.p.principalInertia[i].cwiseProduct(R.transpose() * s.p.w[i]);
}

Vec3 bodyAngularVelocity(const DemSystem& s, std::size_t i) { return s.p.orientation[i].conjugate() * s.p.w[i]; }

} // namespace

TEST(ShapedBodies, FreeTumblingKeepsEnergyAndAngularMomentum)
{
    auto sys = shapedSystem(PairSetup{}, irregular());
    const double d = 0.01;
    sys->addParticle(0, 0.5 * d, Vec3::Zero());
    const Vec3 w0(3.0, 1.0, 2.0);
    sys->p.w[0] = w0;
    sys->dt = 2e-4 / w0.norm();
    const double e0 = sys->kineticEnergy();
    const Vec3 l0 = worldMomentum(*sys, 0);
    sys->run(100000);
    EXPECT_NEAR(sys->kineticEnergy() / e0, 1.0, 1e-6);
    EXPECT_LT((worldMomentum(*sys, 0) - l0).norm() / l0.norm(), 1e-6);
    // it did tumble: the angular velocity is not where it started
    EXPECT_GT((sys->p.w[0] - w0).norm(), 0.1 * w0.norm());
}

TEST(ShapedBodies, SpinNearTheIntermediateAxisFlips)
{
    ShapeSpec box;
    box.kind = ShapeKind::Vertices;
    for (int sx : {-1, 1})
        for (int sy : {-1, 1})
            for (int sz : {-1, 1}) box.points.emplace_back(3.0 * sx, 2.0 * sy, 1.0 * sz);
    box.rounding = 0.1;
    const RoundedSolid solid = makeRoundedSolid(box);
    for (int axis = 0; axis < 3; ++axis) {
        auto sys = shapedSystem(PairSetup{}, solid);
        sys->addParticle(0, 0.005, Vec3::Zero());
        Vec3 w = Vec3::Constant(0.01);
        w[axis] = 10.0;
        sys->p.w[0] = w; // the body starts in its principal frame: world = body axes
        sys->dt = 1e-4;
        bool flipped = false;
        for (int k = 0; k < 400 && !flipped; ++k) {
            sys->run(100);
            flipped = bodyAngularVelocity(*sys, 0)[axis] < 0.0;
        }
        EXPECT_EQ(flipped, axis == 1) << "axis " << axis << " (moments ascending)";
    }
}

namespace {
// A rounded cube resting flat on the grid, gravity tilted by `angle` about y.
std::unique_ptr<DemSystem> cubeOnIncline(double angle, double mu)
{
    PairSetup s;
    s.mu = mu;
    s.e = 0.3;
    const RoundedSolid c = cube(0.2);
    auto sys = shapedSystem(s, c);
    sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Zero(), Vec3::UnitZ()));
    sys->gravity = 9.81 * Vec3(std::sin(angle), 0.0, -std::cos(angle));
    sys->dt = 1e-5;
    const double d = 0.01;
    sys->addParticle(0, 0.5 * d, Vec3(0, 0, 0.5 * d * c.extents[2]));
    return sys;
}
} // namespace

TEST(ShapedBodies, RoundedCubeOnAnInclineSlidesAboveTheFrictionAngle)
{
    const double mu = 0.4, critical = std::atan(mu), g = 9.81;
    const double offset = 5.0 * M_PI / 180.0;
    {
        auto sys = cubeOnIncline(critical - offset, mu);
        sys->run(20000); // 0.2 s: the landing's bounce has died away
        const double x0 = sys->p.x[0].x();
        sys->run(30000);
        EXPECT_LT(std::abs(sys->p.x[0].x() - x0), 2e-5) << "it crept below the friction angle";
        EXPECT_LT(sys->p.w[0].norm(), 1e-2);
    }
    {
        const double angle = critical + offset;
        auto sys = cubeOnIncline(angle, mu);
        sys->run(20000);
        const double v0 = sys->p.v[0].x();
        sys->run(30000);
        const double a = (sys->p.v[0].x() - v0) / 0.3;
        EXPECT_NEAR(a, g * (std::sin(angle) - mu * std::cos(angle)), 0.03 * g * (std::sin(angle) - mu * std::cos(angle)));
        // it slid on its face, it did not tip or roll
        EXPECT_LT(sys->p.w[0].norm(), 0.05);
    }
}

TEST(ShapedBodies, CubeDroppedFlatReboundsWithTheRestitution)
{
    for (double e : {0.3, 0.7}) {
        PairSetup s;
        s.e = e;
        const RoundedSolid c = cube(0.25);
        auto sys = shapedSystem(s, c);
        sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Zero(), Vec3::UnitZ()));
        sys->dt = 1e-6;
        const double d = 0.01, v = 0.5;
        sys->addParticle(0, 0.5 * d, Vec3(0, 0, 0.5 * d * c.extents[2] + 1e-6), Vec3(0, 0, -v));
        for (int k = 0; k < 100000 && !(sys->p.v[0].z() > 0 && sys->p.x[0].z() > 0.5 * d * c.extents[2] + 2e-6); ++k)
            sys->run(10);
        EXPECT_NEAR(sys->p.v[0].z() / v, e, 0.02 * e);
        EXPECT_LT(sys->p.w[0].norm(), 1e-9);
    }
}

TEST(ShapedBodies, OffCentreCollisionKeepsLinearAndAngularMomentum)
{
    PairSetup s;
    s.mu = 0.5;
    s.e = 0.5;
    auto sys = shapedSystem(s, irregular());
    sys->dt = 1e-6;
    const double d = 0.01;
    sys->addParticle(0, 0.5 * d, Vec3(0, 0, 0));
    sys->addParticle(0, 0.5 * d, Vec3(-1.2 * d, 0.3 * d, 0.1 * d), Vec3(1.0, 0.05, 0.0));
    sys->p.orientation[1] = Eigen::Quaterniond(0.2, 0.7, -0.3, 0.5).normalized();
    sys->p.w[1] = Vec3(20, -40, 10);
    auto totals = [&](Vec3& P, Vec3& L) {
        P.setZero();
        L.setZero();
        for (std::size_t i = 0; i < sys->p.size(); ++i) {
            P += sys->p.mass[i] * sys->p.v[i];
            L += sys->p.x[i].cross(sys->p.mass[i] * sys->p.v[i]) + worldMomentum(*sys, i);
        }
    };
    Vec3 P0, L0, P1, L1;
    totals(P0, L0);
    sys->run(20000); // they meet and part
    totals(P1, L1);
    EXPECT_GT(sys->p.v[0].norm(), 0.05) << "they did not meet";
    EXPECT_GT(sys->p.w[0].norm(), 1.0) << "the contact did not turn the struck body";
    EXPECT_LT((P1 - P0).norm() / P0.norm(), 1e-12);
    EXPECT_LT((L1 - L0).norm() / L0.norm(), 1e-10);
}

TEST(ShapedBodies, PointCoresMoveAsTheSphereEngine)
{
    PairSetup s;
    s.mu = 0.4;
    auto run = [&](bool shaped) {
        auto sys = makeSystem(s);
        if (shaped) {
            ShapeSpec sphere;
            sys->shape = std::make_unique<RoundedShapes>(std::vector<RoundedSolid>{makeRoundedSolid(sphere)});
        }
        sys->domainLo = Vec3::Constant(-1);
        sys->domainHi = Vec3::Constant(1);
        sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3(0, 0, -0.004), Vec3::UnitZ()));
        sys->gravity = Vec3(0, 0, -9.81);
        sys->dt = 1e-6;
        sys->addParticle(0, 0.002, Vec3(0, 0, 0), Vec3(0.2, 0, -0.1));
        sys->addParticle(0, 0.003, Vec3(-0.0045, 0.002, 0.0), Vec3(1.0, 0, 0));
        sys->run(30000);
        std::vector<double> state;
        for (std::size_t i = 0; i < 2; ++i)
            for (int k = 0; k < 3; ++k) state.insert(state.end(), {sys->p.x[i][k], sys->p.v[i][k], sys->p.w[i][k]});
        return state;
    };
    const std::vector<double> a = run(false), b = run(true);
    double scale = 0, diff = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        scale = std::max(scale, std::abs(a[k]));
        diff = std::max(diff, std::abs(a[k] - b[k]));
    }
    EXPECT_LT(diff, 1e-9 * scale);
    double spin = 0; // the largest angular velocity component: friction turned them
    for (std::size_t k = 2; k < a.size(); k += 3) spin = std::max(spin, std::abs(a[k]));
    EXPECT_GT(spin, 1.0) << "the spheres did not turn each other";
}

namespace {
// Six irregular bodies falling into a cylinder onto the grid, in contact with each other and
// with both walls by the end.
std::unique_ptr<DemSystem> shapedHeap(bool shaped = true)
{
    PairSetup s;
    s.mu = 0.5;
    s.e = 0.4;
    auto sys = shaped ? shapedSystem(s, irregular()) : makeSystem(s);
    sys->domainLo = Vec3::Constant(-1);
    sys->domainHi = Vec3::Constant(1);
    sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Zero(), Vec3::UnitZ()));
    sys->walls.push_back(std::make_unique<CylinderWall>(0, 0.0, 0.0, 0.012));
    sys->gravity = Vec3(0, 0, -9.81);
    sys->dt = 2e-6;
    for (int k = 0; k < 6; ++k)
        sys->addParticle(0, 0.004, Vec3(0.004 * std::cos(k), 0.004 * std::sin(k), 0.006 + 0.0085 * k),
                         Vec3(0, 0, -0.3));
    return sys;
}

std::vector<double> bodyState(const DemSystem& s)
{
    std::vector<double> out = trajectoryState(s);
    for (std::size_t i = 0; i < s.p.size(); ++i)
        out.insert(out.end(), {s.p.orientation[i].w(), s.p.orientation[i].x(), s.p.orientation[i].y(),
                               s.p.orientation[i].z()});
    return out;
}
} // namespace

TEST(ShapedBodies, RestartContinuesBitForBit)
{
    const std::string path = ::testing::TempDir() + "shaped_restart_" + std::to_string(::getpid()) + ".h5";
    auto a = shapedHeap();
    a->run(15000);
    writeCheckpoint(path, *a, PourState{}, RunMetadata{""});
    a->run(15000);
    ContactStats st = a->contactStats();
    EXPECT_GT(st.pairContacts, 2u) << "the bodies did not meet";
    EXPECT_GT(st.wallContacts, 2u);
    auto b = shapedHeap();
    PourState pour;
    readCheckpoint(path, *b, pour, "");
    b->run(15000);
    EXPECT_EQ(bodyState(*a), bodyState(*b));
    // a recipe of spheres does not continue from shaped granules
    auto spheres = shapedHeap(false);
    EXPECT_THROW(readCheckpoint(path, *spheres, pour, ""), DemError);
    std::remove(path.c_str());
}

TEST(ShapedBodies, TwoThreadsGiveTheSameBodiesAsOne)
{
    auto run = [](int threads) {
        omp_set_num_threads(threads);
        auto sys = shapedHeap();
        sys->parallelMin = 1; // a thread team even for six bodies
        sys->run(15000);
        omp_set_num_threads(2);
        return bodyState(*sys);
    };
    EXPECT_EQ(run(1), run(2));
}

namespace {
// The small glass pour with its granules as rounded cubes (or any shape table).
std::string shapedPour(const std::string& shape)
{
    std::string text = smallGlassPour(3);
    const std::string anchor = "poisson_ratio = 0.25\n";
    text.insert(text.find(anchor) + anchor.size(), "[materials.shape]\n" + shape + "\n");
    const std::string count = "target_count = 400";
    text.replace(text.find(count), count.size(), "target_count = 150");
    // stiffer than the beads' 1e7 Pa: an impact must not dent deeper than the rounding
    const std::string soft = "youngs_modulus = 1e7";
    text.replace(text.find(soft), soft.size(), "youngs_modulus = 1e8");
    const std::string settle = "min_time = 0.05\nmax_time = 0.05";
    text.replace(text.find(settle), settle.size(), "min_time = 0.25\nmax_time = 0.25");
    return text;
}
} // namespace

TEST(ShapedBodies, RecipeShapesPourAsRoundedBodies)
{
    RecipePour run(shapedPour("kind = \"platonic\"\nsolid = \"cube\"\nrounding = 0.3"));
    ASSERT_TRUE(run.sys.shape->oriented());
    EXPECT_EQ(run.sys.forceLoop(), "generic");
    ASSERT_TRUE(run.pour->run());
    const auto& p = run.sys.p;
    ASSERT_GT(p.size(), 100u);
    // each granule's mass is its equal-volume sphere's at its drawn size, its bounding ball
    // the cube's, and the orientations are spread, not one
    const RoundedSolid cube = *run.sys.shape->solid(0);
    double spread = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        EXPECT_NEAR(p.mass[i], 2500 * M_PI / 6 * std::pow(p.scale[i], 3), 1e-12 * p.mass[i]);
        EXPECT_NEAR(p.radius[i], cube.boundingRadius * p.scale[i], 1e-15);
        EXPECT_GE(p.scale[i], 0.002 - 1e-12);
        EXPECT_LE(p.scale[i], 0.004 + 1e-12);
        spread += 1.0 - std::abs(p.orientation[i].dot(p.orientation[0]));
    }
    EXPECT_GT(spread / p.size(), 0.1);
    const ContactStats st = run.sys.contactStats();
    EXPECT_GT(st.pairContacts, p.size() / 2) << "the cubes did not form a bed";
}

TEST(ShapedBodies, BadShapeTablesAreRefusedBeforeAnyWork)
{
    auto refused = [](const std::string& shape, const std::string& words) {
        try {
            parseRecipe(shapedPour(shape));
            ADD_FAILURE() << "accepted: " << shape;
        } catch (const RecipeError& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    };
    refused("kind = \"blob\"", "materials[0].shape.kind = \"blob\"");
    refused("kind = \"polyhedron\"\ncorners = 2", "materials[0].shape.corners = 2");
    refused("kind = \"platonic\"\nsolid = \"cube\"\nrounding = 0", "materials[0].shape.rounding = 0");
    refused("kind = \"vertices\"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]",
            "materials[0].shape.vertices: the 4 points lie in one plane");
    refused("kind = \"platonic\"\nsolid = \"cube\"\ncorners = 5", "materials[0].shape.corners = 5: allowed not with kind = \"platonic\"");
}

TEST(ShapedBodies, PourBedTopCountsEachGranulesOwnVolume)
{
    // Granules of 4 mm at rest in one 4 mm slab of a 40 mm zone: the bed top is where the slab
    // is filled to 5 %. Four rounded tetrahedra fill 2.7 % of it; their bounding balls (1.67
    // times as wide) would fill 12 %. Ten fill 6.7 %: a bed whose top is the equal-volume top.
    for (const int n : {4, 10}) {
        PairSetup setup;
        auto sys = shapedSystem(setup, makeRoundedSolid(platonicShape("tetrahedron", 0.2)));
        for (int k = 0; k < n; ++k)
            sys->addParticle(0, 0.002, Vec3(0.012 * std::cos(0.6 * k), 0.012 * std::sin(0.6 * k), 0.005));
        ASSERT_GT(sys->p.radius[0], 0.0033);
        PourSpec pour;
        pour.zoneRadius = 0.02;
        pour.zoneBottom = 0.05;
        pour.zoneTop = 0.06;
        pour.targetCount = 100;
        const PourSettle ps(*sys, pour, SettleSpec{}, std::make_shared<MonodisperseSampler>(0.004), 1);
        EXPECT_EQ(ps.bedHeight(), n == 4 ? 0.0 : 0.007) << n;
    }
}

namespace {
// One pair of rounded cubes through the shape's own detector, its slot's cached axis set by
// hand: returns whether it is a contact, its overlap and its normal.
struct Detected {
    bool contact = false;
    double overlap = 0;
    Vec3 normal = Vec3::Zero();
};

Detected detectWithAxis(const DemSystem& sys, const Vec3& axis, double reach)
{
    const auto& shapes = *sys.shape;
    NeighborList nl;
    nl.stride = shapes.pairHistorySize();
    nl.offset = {0, 1, 1};
    nl.partner = {1};
    nl.inter = {0};
    nl.active = {0};
    nl.history.assign(nl.stride, 0.0);
    std::copy_n(axis.data(), 3, nl.history.data());
    const double reaches[1] = {reach};
    DetectionTables t;
    t.reachOfInteraction = reaches;
    t.stride = nl.stride;
    ContactBatch b;
    b.reserve(4);
    shapes.detectPairs(sys.p, nl, t, 0, 2, b);
    if (b.count != 1) return {};
    // the detector leaves the pair's normal in the slot for the next step
    EXPECT_LT((Vec3(nl.history[0], nl.history[1], nl.history[2]) - b.n[0]).norm(), 1e-12);
    return {true, b.delta[0], b.n[0]};
}
} // namespace

// The normal a pair had one step before only spares work: any axis in the slot (none, the true
// normal, its reverse, a stale or a random one) gives the contacts and overlaps of a search
// from scratch, for pairs touching, within reach and apart.
TEST(ShapedBodies, TheCachedNormalNeverChangesWhichPairsTouch)
{
    PairSetup s;
    auto sys = shapedSystem(s, cube(0.2));
    sys->addParticle(0, 0.004, Vec3::Zero(), Vec3::Zero());
    sys->addParticle(0, 0.004, Vec3::Zero(), Vec3::Zero());
    std::mt19937_64 rng(11);
    std::normal_distribution<double> g(0.0, 1.0);
    const double reach = 1e-4;
    int touching = 0, withinReach = 0, apart = 0;
    for (int trial = 0; trial < 300; ++trial) {
        sys->p.orientation[0] = Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
        sys->p.orientation[1] = Quat(g(rng), g(rng), g(rng), g(rng)).normalized();
        const Vec3 dir = Vec3(g(rng), g(rng), g(rng)).normalized();
        // centres from deep contact to beyond the bounding balls' reach
        sys->p.x[1] = dir * (0.0045 + 0.0045 * std::abs(g(rng)) / 2.0);
        const Detected fresh = detectWithAxis(*sys, Vec3::Zero(), reach);
        const Vec3 truth = fresh.contact ? fresh.normal : dir;
        for (const Vec3& axis : {Vec3(truth), Vec3(-truth), Vec3(Vec3(g(rng), g(rng), g(rng)).normalized()),
                                 Vec3((truth + 0.3 * Vec3::UnitZ()).normalized())}) {
            const Detected cached = detectWithAxis(*sys, axis, reach);
            ASSERT_EQ(cached.contact, fresh.contact) << "trial " << trial;
            if (fresh.contact) {
                EXPECT_NEAR(cached.overlap, fresh.overlap, 1e-12 * 0.004);
                EXPECT_LT((cached.normal - fresh.normal).norm(), 1e-7);
            }
        }
        if (fresh.contact) (fresh.overlap > 0 ? touching : withinReach)++;
        else ++apart;
    }
    // the trials cover all three cases
    EXPECT_GT(touching, 20);
    EXPECT_GT(apart, 20);
}
