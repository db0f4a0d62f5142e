// Rounded solids against independent results: the rounded cube's volume and
// surface in closed form (Steiner), a rounded box's inertia tensor by slicing it
// (each slice a rounded rectangle, integrated over the height by Gauss-Legendre:
// another partition of the body than the code's), the same box turned, a rounded
// regular tetrahedron's volume from its intrinsic volumes, a random rounded
// polyhedron's moments by columns through it found with GJK, and the sphere
// limit. Then the shapes themselves (corners, equal volume, principal frame,
// sphericity) and their bad inputs.
#include "sinterbed/dem/shape/rounded_solid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

using namespace sinterbed::dem;
using Mat3 = Eigen::Matrix3d;

namespace {

HullMesh boxHull(double hx, double hy, double hz)
{
    std::vector<Vec3> p;
    for (int sx : {-1, 1})
        for (int sy : {-1, 1})
            for (int sz : {-1, 1}) p.emplace_back(sx * hx, sy * hy, sz * hz);
    return convexHull(p, "box");
}

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n).
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w)
{
    x.assign(n, 0.0);
    w.assign(n, 0.0);
    for (int i = 0; i < n; ++i) {
        double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
        for (int it = 0; it < 100; ++it) {
            double p0 = 1, p1 = z;
            for (int k = 2; k <= n; ++k) {
                const double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            dp = n * (z * p1 - p0) / (z * z - 1);
            const double dz = p1 / dp;
            z -= dz;
            if (std::abs(dz) < 1e-16) break;
        }
        x[i] = z;
        w[i] = 2.0 / ((1 - z * z) * dp * dp);
    }
}

// A rounded rectangle [-a, a] x [-b, b] swept by a disk of radius rho: area, the integral of
// x^2 and of y^2.
struct Slice {
    double area, xx, yy;
};
Slice roundedRectangle(double a, double b, double rho)
{
    auto second = [&](double a1, double b1) { // integral of x^2, the x-half-width a1
        const double centre = 2 * b1 * 2 * a1 * a1 * a1 / 3;
        const double sides = 2 * 2 * b1 * (std::pow(a1 + rho, 3) - a1 * a1 * a1) / 3;
        const double caps = 2 * rho * 2 * a1 * a1 * a1 / 3;
        const double quarter = a1 * a1 * M_PI * rho * rho / 4 + 2 * a1 * rho * rho * rho / 3 + M_PI * std::pow(rho, 4) / 16;
        return centre + sides + caps + 4 * quarter;
    };
    return {4 * a * b + 4 * rho * (a + b) + M_PI * rho * rho, second(a, b), second(b, a)};
}

// The rounded box's volume and diagonal second moments by slices along z.
struct BoxMoments {
    double volume, xx, yy, zz;
};
BoxMoments slicedBox(double hx, double hy, double hz, double r)
{
    std::vector<double> x, w;
    gaussLegendre(40, x, w);
    BoxMoments m{0, 0, 0, 0};
    auto add = [&](double z, double rho, double weight) {
        const Slice s = roundedRectangle(hx, hy, rho);
        m.volume += weight * s.area;
        m.xx += weight * s.xx;
        m.yy += weight * s.yy;
        m.zz += weight * z * z * s.area;
    };
    for (int k = 0; k < 40; ++k) {
        add(hz * x[k], r, hz * w[k]); // the straight part, |z| <= hz
        // the caps, z = +-(hz + r sin t), t in [0, pi/2]: dz = r cos t dt, rho = r cos t
        const double t = M_PI / 4 * (x[k] + 1), wt = M_PI / 4 * w[k];
        for (double side : {-1.0, 1.0}) add(side * (hz + r * std::sin(t)), r * std::cos(t), wt * r * std::cos(t));
    }
    return m;
}

Mat3 tensorOfBox(const BoxMoments& m) { return Vec3(m.xx, m.yy, m.zz).asDiagonal(); }

double relativeError(const Mat3& a, const Mat3& b) { return (a - b).norm() / b.norm(); }

} // namespace

TEST(RoundedSolid, RoundedCubeVolumeAndSurfaceAreSteiners)
{
    for (double a : {1.0, 0.3})
        for (double r : {0.0, 0.05, 0.4, 2.0}) {
            const RoundedMassProperties m = roundedMassProperties(boxHull(a / 2, a / 2, a / 2), r);
            const double V = a * a * a + 6 * a * a * r + 3 * M_PI * a * r * r + 4.0 / 3.0 * M_PI * r * r * r;
            const double S = 6 * a * a + 6 * M_PI * a * r + 4 * M_PI * r * r;
            EXPECT_NEAR(m.volume, V, 1e-13 * V) << a << " " << r;
            EXPECT_NEAR(m.surface, S, 1e-13 * S) << a << " " << r;
            EXPECT_LT(m.centroid.norm(), 1e-14 * a);
        }
}

TEST(RoundedSolid, RoundedBoxSecondMomentsMatchItsSlices)
{
    for (double r : {0.0, 0.1, 0.7}) {
        const double hx = 0.5, hy = 0.3, hz = 0.2;
        const RoundedMassProperties m = roundedMassProperties(boxHull(hx, hy, hz), r);
        const BoxMoments s = slicedBox(hx, hy, hz, r);
        EXPECT_NEAR(m.volume, s.volume, 1e-13 * s.volume) << r;
        EXPECT_LT(relativeError(m.secondMoment, tensorOfBox(s)), 1e-13) << r << "\n" << m.secondMoment;
    }
}

TEST(RoundedSolid, TurnedAndMovedBoxKeepsItsMomentsInTheTurnedFrame)
{
    const double hx = 0.5, hy = 0.3, hz = 0.2, r = 0.15;
    const Mat3 body = tensorOfBox(slicedBox(hx, hy, hz, r));
    const Mat3 R = Eigen::Quaterniond(0.3, -0.5, 0.8, 0.1).normalized().toRotationMatrix();
    const Vec3 shift(1.5, -2.0, 0.7);
    HullMesh h = boxHull(hx, hy, hz);
    for (Vec3& v : h.vertices) v = R * v + shift;
    const RoundedMassProperties m = roundedMassProperties(h, r);
    EXPECT_LT((m.centroid - shift).norm(), 1e-13);
    EXPECT_LT(relativeError(m.secondMoment, R * body * R.transpose()), 1e-12);
}

TEST(RoundedSolid, RoundedTetrahedronVolumeFromItsIntrinsicVolumes)
{
    // edge a: V0 = a^3 / (6 sqrt 2), S0 = sqrt(3) a^2, half the sum of L phi over the six
    // edges = 3 a (pi - arccos 1/3)
    const std::vector<Vec3> p{{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
    const double a = 2 * std::sqrt(2.0);
    for (double r : {0.1, 1.0}) {
        const RoundedMassProperties m = roundedMassProperties(convexHull(p, "tetrahedron"), r);
        const double M0 = 3 * a * (M_PI - std::acos(1.0 / 3.0));
        const double V = a * a * a / (6 * std::sqrt(2.0)) + std::sqrt(3.0) * a * a * r + M0 * r * r +
                         4.0 / 3.0 * M_PI * r * r * r;
        EXPECT_NEAR(m.volume, V, 1e-13 * V);
        EXPECT_NEAR(m.surface, std::sqrt(3.0) * a * a + 2 * M0 * r + 4 * M_PI * r * r, 1e-13 * m.surface);
        // symmetric: an isotropic tensor about the centre
        EXPECT_LT(m.centroid.norm(), 1e-14);
        EXPECT_LT(relativeError(m.secondMoment, m.secondMoment.trace() / 3 * Mat3::Identity()), 1e-13);
    }
}

TEST(RoundedSolid, RandomPolyhedronMomentsMatchColumnsThroughIt)
{
    ShapeSpec spec;
    spec.kind = ShapeKind::Polyhedron;
    spec.corners = 9;
    spec.elongation = 0.8;
    spec.flatness = 0.6;
    spec.seed = 11;
    const HullMesh h = convexHull(shapeCorePoints(spec), "polyhedron");
    const double r = 0.6;
    const RoundedMassProperties m = roundedMassProperties(h, r);
    // Each vertical column meets the convex body in one interval, its ends where the distance
    // to the core is r (bisection on GJK's distance); the z-integrals over it are exact, the
    // columns are summed by the midpoint rule.
    const ConvexCore core{h.vertices};
    const ConvexCore point{{Vec3::Zero()}};
    auto distance = [&](const Vec3& q) {
        const CoreDistance d = coreDistance(core, Placement{}, point, Placement{q, Eigen::Quaterniond::Identity()});
        return d.intersecting ? 0.0 : d.distance;
    };
    Vec3 lo = Vec3::Constant(1e9), hi = Vec3::Constant(-1e9);
    for (const Vec3& v : h.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    lo.array() -= r;
    hi.array() += r;
    const int n = 160;
    const double dx = (hi.x() - lo.x()) / n, dy = (hi.y() - lo.y()) / n;
    double V = 0;
    Vec3 m1 = Vec3::Zero();
    Mat3 m2 = Mat3::Zero();
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double x = lo.x() + (i + 0.5) * dx, y = lo.y() + (j + 0.5) * dy;
            // the column's deepest point: the z nearest the core, by golden-section search
            auto at = [&](double z) { return distance(Vec3(x, y, z)); };
            const double g = 0.5 * (std::sqrt(5.0) - 1.0);
            double a = lo.z(), b = hi.z();
            double c1 = b - g * (b - a), c2 = a + g * (b - a), f1 = at(c1), f2 = at(c2);
            for (int k = 0; k < 40 && f1 > 0.0 && f2 > 0.0; ++k) {
                if (f1 < f2) {
                    b = c2;
                    c2 = c1;
                    f2 = f1;
                    c1 = b - g * (b - a);
                    f1 = at(c1);
                } else {
                    a = c1;
                    c1 = c2;
                    f1 = f2;
                    c2 = a + g * (b - a);
                    f2 = at(c2);
                }
            }
            const double zin = f1 < f2 ? c1 : c2;
            if (at(zin) > r) continue;
            auto end = [&](double inside, double outside) {
                for (int k = 0; k < 60; ++k) {
                    const double mid = 0.5 * (inside + outside);
                    (at(mid) <= r ? inside : outside) = mid;
                }
                return 0.5 * (inside + outside);
            };
            const double z0 = end(zin, lo.z()), z1 = end(zin, hi.z());
            const double A = dx * dy, L = z1 - z0, Z1 = 0.5 * (z1 * z1 - z0 * z0),
                         Z2 = (z1 * z1 * z1 - z0 * z0 * z0) / 3;
            V += A * L;
            m1 += A * Vec3(x * L, y * L, Z1);
            Mat3 c;
            c << x * x * L, x * y * L, x * Z1, x * y * L, y * y * L, y * Z1, x * Z1, y * Z1, Z2;
            m2 += A * c;
        }
    const Vec3 centroid = m1 / V;
    const Mat3 central = m2 - V * centroid * centroid.transpose();
    // (the columns themselves are good to about 6e-5 here)
    EXPECT_NEAR(m.volume, V, 3e-4 * V);
    EXPECT_LT((m.centroid - centroid).norm(), 3e-4);
    EXPECT_LT(relativeError(m.secondMoment, central), 3e-4) << m.secondMoment << "\n\n" << central;
}

TEST(RoundedSolid, TinyCoreIsASphere)
{
    const double eps = 1e-7;
    const std::vector<Vec3> p{{eps, eps, eps}, {eps, -eps, -eps}, {-eps, eps, -eps}, {-eps, -eps, eps}};
    const RoundedMassProperties m = roundedMassProperties(convexHull(p, "t"), 1.0);
    EXPECT_NEAR(m.volume, 4.0 / 3.0 * M_PI, 1e-5);
    EXPECT_NEAR(m.surface, 4.0 * M_PI, 1e-5);
    EXPECT_LT(relativeError(m.inertiaPerDensity(), 0.4 * m.volume * Mat3::Identity()), 1e-5);
}


TEST(RoundedSolid, ShapesHaveUnitEqualVolumeDiameterAndPrincipalFrame)
{
    std::vector<ShapeSpec> specs;
    for (const char* n : {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"})
        specs.push_back(platonicShape(n, 0.2));
    ShapeSpec poly;
    poly.kind = ShapeKind::Polyhedron;
    poly.corners = 25;
    poly.elongation = 0.7;
    poly.flatness = 0.5;
    specs.push_back(poly);
    ShapeSpec prism;
    prism.kind = ShapeKind::Polygon;
    prism.corners = 4;
    prism.thickness = 0.3;
    specs.push_back(prism);
    const std::vector<int> corners{4, 8, 6, 20, 12, 25, 8};
    for (std::size_t k = 0; k < specs.size(); ++k) {
        const RoundedSolid s = makeRoundedSolid(specs[k]);
        EXPECT_EQ(s.corners, corners[k]) << k;
        EXPECT_NEAR(s.volume, M_PI / 6, 1e-13) << k;
        EXPECT_NEAR(s.rounding, 0.5 * specs[k].rounding, 1e-15);
        // the stored core, rounded again, has its centroid at the origin and a diagonal tensor
        const RoundedMassProperties m = roundedMassProperties(s.hull, s.rounding);
        EXPECT_LT(m.centroid.norm(), 1e-13) << k;
        const Mat3 J = m.inertiaPerDensity() / m.volume;
        EXPECT_LT((J - Mat3(s.principalInertiaPerMass.asDiagonal())).norm(), 1e-13) << k << "\n" << J;
        EXPECT_LE(s.principalInertiaPerMass[0], s.principalInertiaPerMass[1]);
        EXPECT_LE(s.principalInertiaPerMass[1], s.principalInertiaPerMass[2]);
        EXPECT_GT(s.sphericity, 0.5);
        EXPECT_LT(s.sphericity, 1.0);
        EXPECT_GE(s.boundingRadius, 0.5); // no body of volume pi/6 fits a smaller ball
        EXPECT_GE(s.extents[0], s.extents[1]);
        EXPECT_GE(s.extents[1], s.extents[2]);
    }
}

TEST(RoundedSolid, RoundedCubeSphericityIsTheClosedForm)
{
    for (double rho : {0.05, 0.3, 0.8}) {
        const RoundedSolid s = makeRoundedSolid(platonicShape("cube", rho));
        // cube of side a rounded by r = rho / 2 with volume pi/6: solve for a, then psi = pi^(1/3) (6V)^(2/3) / S
        const double r = rho / 2;
        double lo = 0, hi = 1;
        for (int k = 0; k < 200; ++k) {
            const double a = 0.5 * (lo + hi);
            const double V = a * a * a + 6 * a * a * r + 3 * M_PI * a * r * r + 4.0 / 3.0 * M_PI * r * r * r;
            (V < M_PI / 6 ? lo : hi) = a;
        }
        const double a = 0.5 * (lo + hi);
        const double S = 6 * a * a + 6 * M_PI * a * r + 4 * M_PI * r * r;
        EXPECT_NEAR(s.sphericity, std::cbrt(M_PI) * std::pow(M_PI, 2.0 / 3.0) / S, 1e-12) << rho;
        EXPECT_NEAR(s.extents[0], a + 2 * r, 1e-12);
        EXPECT_NEAR(s.principalInertiaPerMass[0], s.principalInertiaPerMass[2], 1e-13);
    }
    // sharper is less spherical; the sharp cube's (pi / 6)^(1/3) = 0.806 bounds it below
    EXPECT_LT(makeRoundedSolid(platonicShape("cube", 0.05)).sphericity, makeRoundedSolid(platonicShape("cube", 0.3)).sphericity);
    EXPECT_GT(makeRoundedSolid(platonicShape("cube", 0.05)).sphericity, std::cbrt(M_PI / 6));
}

TEST(RoundedSolid, RandomPolyhedraFollowTheirSeedAndRatios)
{
    ShapeSpec a;
    a.kind = ShapeKind::Polyhedron;
    a.corners = 12;
    a.seed = 3;
    ShapeSpec b = a;
    EXPECT_EQ(shapeCorePoints(a), shapeCorePoints(b));
    b.seed = 4;
    EXPECT_NE(shapeCorePoints(a), shapeCorePoints(b));
    // an elongated, flat body: its widths fall in the order of the axes' ratios
    ShapeSpec flat = a;
    flat.corners = 40;
    flat.elongation = 0.5;
    flat.flatness = 0.4;
    flat.rounding = 0.05;
    const RoundedSolid s = makeRoundedSolid(flat);
    EXPECT_NEAR(s.extents[1] / s.extents[0], 0.5, 0.1);
    EXPECT_NEAR(s.extents[2] / s.extents[1], 0.4, 0.1);
}

namespace {
void expectRefused(const ShapeSpec& s, const std::vector<std::string>& words)
{
    try {
        makeRoundedSolid(s);
        ADD_FAILURE() << "accepted";
    } catch (const RecipeError& e) {
        for (const std::string& w : words) EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << e.what();
    }
}
} // namespace

TEST(RoundedSolid, BadShapesAreRefusedNamingTheField)
{
    ShapeSpec s;
    s.kind = ShapeKind::Vertices;
    s.path = "materials[0].shape";
    s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5, 0.2, 0}};
    expectRefused(s, {"materials[0].shape.vertices", "one plane"});
    s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    expectRefused(s, {"materials[0].shape.vertices", "3 point(s)", "at least 4"});
    s.points = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    expectRefused(s, {"one line"});
    s = ShapeSpec{};
    s.kind = ShapeKind::Platonic;
    s.platonic = "cube";
    s.rounding = 0.0;
    expectRefused(s, {"shape.rounding = 0", "(0, 1)", "sharp"});
    s.rounding = 1.2;
    expectRefused(s, {"shape.rounding = 1.2", "larger than the body"});
    s.rounding = 0.2;
    s.platonic = "prism";
    expectRefused(s, {"shape.solid = \"prism\"", "icosahedron"});
    s = ShapeSpec{};
    s.kind = ShapeKind::Polyhedron;
    s.corners = 3;
    expectRefused(s, {"shape.corners = 3", "4 to 64"});
    s.corners = 8;
    s.elongation = 1.5;
    expectRefused(s, {"shape.elongation = 1.5", "(0, 1]"});
    s.elongation = 1;
    s.flatness = 0;
    expectRefused(s, {"shape.flatness = 0", "(0, 1]"});
    s = ShapeSpec{};
    s.kind = ShapeKind::Polygon;
    s.corners = 5;
    s.thickness = 2;
    expectRefused(s, {"shape.thickness = 2"});
    EXPECT_THROW(parseShapeKind("blob", "materials[1].shape"), RecipeError);
    EXPECT_EQ(parseShapeKind("polygon", "x"), ShapeKind::Polygon);
}
