// The tangential spring's turn with the contact normal (rotateHistory) against
// the exact projection and rescale, evaluated in long double.
#include "sinterbed/dem/contact/history_rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using sinterbed::dem::rotateHistory;
using sinterbed::dem::Vec3;

namespace {

// xi projected onto the plane normal to n and scaled back to its length, in long double.
void exactTurn(const Vec3& xi, const Vec3& n, long double out[3])
{
    const long double x[3] = {xi.x(), xi.y(), xi.z()}, m[3] = {n.x(), n.y(), n.z()};
    const long double len2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const long double p = x[0] * m[0] + x[1] * m[1] + x[2] * m[2];
    long double l2 = 0;
    for (int k = 0; k < 3; ++k) {
        out[k] = x[k] - p * m[k];
        l2 += out[k] * out[k];
    }
    const long double s = std::sqrt(len2 / l2);
    for (int k = 0; k < 3; ++k) out[k] *= s;
}

// A spring lying in the plane normal to n0, and n0 turned by angle about a random axis.
struct Turn {
    Vec3 xi, n;
};

Turn randomTurn(std::mt19937_64& g, double angle)
{
    std::normal_distribution<double> z;
    const Vec3 n0 = Vec3(z(g), z(g), z(g)).normalized();
    Vec3 xi = Vec3(z(g), z(g), z(g));
    xi = 1e-5 * (xi - xi.dot(n0) * n0); // a 10 um spring
    const Vec3 axis = n0.cross(Vec3(z(g), z(g), z(g))).normalized();
    const Vec3 n = (std::cos(angle) * n0 + std::sin(angle) * axis.cross(n0)).normalized();
    return {xi, n};
}

} // namespace

TEST(HistoryRotation, MatchesExactTurnToRoundingOverEveryAngle)
{
    // Angles from a normal that hardly turns (the series branch) to one turned by a
    // third of a radian (the square-root branch), either side of the switch at
    // r = sin^2(angle) = 1e-4.
    std::mt19937_64 g(7);
    for (double angle : {1e-7, 1e-5, 1e-3, 5e-3, 9.9e-3, 1.01e-2, 3e-2, 0.1, 0.3}) {
        double worst = 0, worstNormal = 0;
        for (int k = 0; k < 2000; ++k) {
            const Turn t = randomTurn(g, angle);
            long double ref[3];
            exactTurn(t.xi, t.n, ref);
            Vec3 xi = t.xi;
            rotateHistory(xi, t.n);
            const long double refLen =
                std::sqrt(ref[0] * ref[0] + ref[1] * ref[1] + ref[2] * ref[2]);
            long double err2 = 0;
            for (int c = 0; c < 3; ++c) err2 += (xi[c] - ref[c]) * (xi[c] - ref[c]);
            worst = std::max(worst, double(std::sqrt(err2) / refLen));
            worstNormal = std::max(worstNormal, std::abs(xi.dot(t.n)) / xi.norm());
        }
        EXPECT_LT(worst, 1e-15) << "angle " << angle;      // a few units in the last place
        EXPECT_LT(worstNormal, 1e-15) << "angle " << angle; // in the new tangent plane
    }
}

TEST(HistoryRotation, KeepsTheSpringLength)
{
    std::mt19937_64 g(11);
    for (double angle : {1e-6, 2e-3, 0.2}) {
        const Turn t = randomTurn(g, angle);
        Vec3 xi = t.xi;
        rotateHistory(xi, t.n);
        EXPECT_NEAR(xi.norm() / t.xi.norm(), 1.0, 1e-15) << "angle " << angle;
    }
}

TEST(HistoryRotation, LeavesAnEmptySpringEmptyAndASpringInThePlaneAlone)
{
    Vec3 zero = Vec3::Zero();
    rotateHistory(zero, Vec3::UnitZ());
    EXPECT_EQ(zero, Vec3::Zero());
    Vec3 inPlane(3e-6, -4e-6, 0.0);
    rotateHistory(inPlane, Vec3::UnitZ());
    EXPECT_EQ(inPlane, Vec3(3e-6, -4e-6, 0.0));
}
