// The spherical granules' contact family that the engine runs in one fused
// loop (system_fused_family.cpp): normal linear-size, linear-hysteretic or
// hertz, tangential history, rolling constant-torque, elastic-plastic or none,
// adhesion force-fraction or none. Inline functions and coefficient records
// shared by the laws (linear_spring_dashpot.cpp, linear_hysteretic.cpp,
// rolling_constant_torque.cpp, rolling_epsd.cpp, adhesion_force_fraction.cpp)
// and that loop: one arithmetic, one reading of the parameters and their
// defaults.
#pragma once
#include "sinterbed/dem/contact/contact_law.hpp"
#include "sinterbed/dem/contact/hertz_history.hpp"
#include "sinterbed/dem/contact/restitution.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace sinterbed::dem {

/// Linear spring-dashpot coefficients (both stiffness choices; see linear_spring_dashpot.cpp).
struct LinearCoefficients {
    double E = 0;            ///< E* (Hertz-overlap stiffness)
    double sizeModulus = 0;  ///< (4, or 2 for a wall) E_s: kn = sizeModulus R* (linear-size)
    double fixedK = 0;       ///< a stiffness given in N/m, or 0
    double vRef = 1;         ///< reference impact speed of the Hertz-overlap stiffness
    double ktRatio = 2.0 / 7.0;
    double tDamp = 1;
    double beta = 0;         ///< |ln e| / sqrt(pi^2 + ln^2 e) >= 0
    bool fromSize = true;    ///< linear-size (true) or linear (Hertz-overlap stiffness)

    /// The parameters of the linear laws; the Hertz-overlap stiffness (`linear`) also takes its
    /// reference speed.
    static LawParamList params(bool fromSize)
    {
        LawParamList l{{"stiffness", "N/m", 0.0, 1e15, 0.0, "a fixed normal stiffness (0: from the law's rule)"},
                       {"tangential_ratio", "", 0.0, 10.0, 2.0 / 7.0, "tangential over normal stiffness"},
                       {"tangential_damping", "", 0.0, 10.0, 1.0, "tangential over normal damping ratio"}};
        if (!fromSize)
            l.push_back({"reference_speed", "m/s", 1e-6, 1e3, 1.0,
                         "the impact speed whose Hertz overlap sets the stiffness"});
        return l;
    }

    static LinearCoefficients of(const PairProperties& p, const LawParams& q, bool fromSize)
    {
        LinearCoefficients c;
        c.fromSize = fromSize;
        c.E = p.youngsEff;
        c.sizeModulus = (p.wall ? 2.0 : 4.0) * p.youngsSeries;
        c.fixedK = q.value("stiffness");
        c.vRef = fromSize ? 1.0 : q.value("reference_speed");
        c.ktRatio = q.value("tangential_ratio");
        c.tDamp = q.value("tangential_damping");
        c.beta = -dampingRatioFromRestitution(p.restitution);
        return c;
    }

    double stiffness(double mEff, double rEff) const
    {
        if (fixedK > 0.0) return fixedK;
        if (fromSize) return sizeModulus * rEff;
        const double dH = std::pow(15.0 * mEff * vRef * vRef / (16.0 * E * std::sqrt(rEff)), 0.4);
        return mEff * vRef * vRef / (dH * dH);
    }
};

/// The normal force of an overlapping contact (delta > 0) of stiffness k:
/// Fn = k delta + 2 beta sqrt(m* k) vn.
inline double linearNormalForce(const LinearCoefficients& c, double k, double mEff, double delta, double vn)
{
    return k * delta + 2.0 * c.beta * std::sqrt(mEff * k) * vn;
}

/// The tangential damping gt = tangential_damping sqrt(m* kt).
inline double linearTangentialDamping(const LinearCoefficients& c, double kt, double mEff)
{
    return c.tDamp * std::sqrt(mEff * kt);
}

/// The hysteretic law's unloading stiffness over its loading one, K2 / K1 = 1 / e^2
/// (a head-on impact then rebounds with exactly e). `path` names the recipe field.
inline double hystereticStiffening(double restitution, const std::string& path)
{
    if (!(restitution >= 0.01 && restitution <= 1.0))
        throw RecipeError(fmt::format("{}: restitution = {}: the hysteretic linear law needs a restitution "
                                      "in [0.01, 1] (its unloading stiffness is K1 / e^2)",
                                      path, restitution));
    return 1.0 / (restitution * restitution);
}

/// The hysteretic law's loading spring K1: linear-size's, without its dashpot (the
/// loading-unloading loop is the damping).
inline LinearCoefficients hystereticLoadingSpring(const PairProperties& p, const LawParams& q)
{
    LinearCoefficients c = LinearCoefficients::of(p, q, true);
    c.beta = 0.0;
    return c;
}

/// The hysteretic (Walton-Braun) normal force of an overlapping contact (delta > 0)
/// of loading stiffness k1: K1 delta while loading (the deepest overlap dMax follows),
/// else K2 (delta - d_p) >= 0 with K2 = stiffening K1 and the dent
/// d_p = dMax (1 - 1 / stiffening). kn is the current branch's stiffness.
inline __attribute__((always_inline)) double hystereticNormalForce(double stiffening, double k1, double delta,
                                                                   double& dMax, double& kn)
{
    if (delta >= dMax) {
        dMax = delta;
        kn = k1;
        return k1 * delta;
    }
    const double k2 = stiffening * k1;
    const double dPlastic = dMax * (1.0 - 1.0 / stiffening);
    kn = k2;
    return delta > dPlastic ? k2 * (delta - dPlastic) : 0.0;
}

/// Constant directional torque: Mr = -mu_r R* |Fn| wr_t / |wr_t|, zero when the
/// contact does not roll (wr_t = 0) or does not overlap.
inline __attribute__((always_inline)) Vec3 constantRollingTorque(double mur, double rEff, double fn, const Vec3& wr, const Vec3& n)
{
    const Vec3 wt = wr - wr.dot(n) * n;
    const double wmag = wt.norm();
    if (wmag <= 0.0) return Vec3::Zero();
    return -(mur * rEff * std::abs(fn) / wmag) * wt;
}

/// Elastic-plastic spring-dashpot rolling resistance (see rolling_epsd.cpp): the spring
/// m (h[0..2], kept in the tangent plane) takes -kr wr_t dt, kr = 2.25 kn mu_r^2 R*^2, and is
/// capped at mu_r R* |Fn|; the viscous part acts only below the cap.
inline __attribute__((always_inline)) Vec3 elasticPlasticRollingTorque(double mur, double damping, double kn, double rEff, double fn,
                                        const Vec3& wr, const Vec3& n, double* h, double dt)
{
    const Vec3 wt = wr - wr.dot(n) * n;
    const double kr = 2.25 * kn * mur * mur * rEff * rEff;
    Vec3 m(h[0], h[1], h[2]);
    m -= m.dot(n) * n;
    m -= kr * dt * wt;
    const double mmax = mur * rEff * std::abs(fn);
    const double mag = m.norm();
    Vec3 out;
    if (mag > mmax) {
        m *= mmax / mag;
        out = m;
    } else {
        out = m - damping * wt;
    }
    h[0] = m.x();
    h[1] = m.y();
    h[2] = m.z();
    return out;
}

/// The elastic-plastic rolling law's `damping` parameter (N m s, default 0).
inline double elasticPlasticRollingDamping(const LawParams& q) { return q.value("damping"); }

inline LawParamList elasticPlasticRollingParams()
{
    return {{"damping", "N m s", 0.0, 1e6, 0.0, "the rolling dashpot's coefficient"}};
}

/// Constant force-fraction adhesion (see adhesion_force_fraction.cpp).
struct ForceFractionAdhesion {
    double fraction = 0;  ///< of the smaller weight
    double distance = 0;  ///< largest gap (m) at which it acts

    static ForceFractionAdhesion of(const LawParams& q)
    {
        return {q.value("force_fraction"), q.value("distance")};
    }
    static LawParamList params()
    {
        return {{"force_fraction", "", 0.0, 10.0, std::nullopt, "the attraction over the smaller particle's weight"},
                {"distance", "m", 0.0, 1.0, std::nullopt, "the largest gap at which it acts"}};
    }
    /// The attraction at overlap delta (a gap is delta < 0); mj = 0 for a wall.
    double force(double delta, double mi, double mj) const
    {
        if (delta < -distance) return 0.0;
        const double m = mj > 0.0 ? std::min(mi, mj) : mi;
        return fraction * m * kStandardGravity;
    }
};

/// The family's normal laws: linear-size (spring and dashpot), linear-hysteretic (the
/// same loading spring, no dashpot, one history value: the deepest overlap) and hertz.
enum class FamilyNormal { LinearSize, Hysteretic, Hertz };

/// The family's rolling laws.
enum class FamilyRolling { None, ConstantTorque, ElasticPlastic };

/// One interaction of the family, for the engine's fused loop.
struct ContactFamilyCoefficients {
    FamilyNormal normal = FamilyNormal::LinearSize;
    LinearCoefficients linear;      ///< normal linear-size, or linear-hysteretic's loading spring (beta 0)
    double stiffening = 1;          ///< linear-hysteretic: K2 / K1
    HertzHistoryCoefficients hertzC; ///< normal hertz (and its mu)
    double mu = 0;                  ///< sliding friction
    FamilyRolling rolling = FamilyRolling::None;
    double mur = 0;                 ///< rolling friction
    double rollingDamping = 0;      ///< elastic-plastic rolling's viscous part (N m s)
    ForceFractionAdhesion adhesion; ///< fraction 0: no adhesion law
};

} // namespace sinterbed::dem
