// Linear spring-dashpot normal law of the pot-grate study:
//   Fn = kn d + 2 |beta| sqrt(m* kn) vn,  beta = ln e / sqrt(pi^2 + ln^2 e)
// (the study writes +2 beta sqrt(m kn) vn with its own sign of vn; with vn > 0
// while approaching the dashpot must resist, hence |beta|). Restitution is
// exactly e for a contact that ends at d = 0.
//
// Stiffness from Young's modulus: unless `stiffness` (N/m) is given, kn is the
// linear stiffness that gives the same maximum overlap as Hertz for a head-on
// impact at `reference_speed` (default 1 m/s):
//   d_H = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5),  kn = m* v^2 / d_H^2.
// `linear-size` takes the stiffness from the particle size instead, as Rocky's
// linear models do (and so, we take it, the pot-grate study): each body is a
// spring E_i L_i with L_i its diameter, the two in series,
//   1/kn = 1/(E_i d_i) + 1/(E_j d_j).
// With the law's pair data (R*, E_s = 1/(1/E_i + 1/E_j)) that is exact for equal
// moduli or equal sizes: kn = 4 E_s R* for two particles, and for a wall
// (R* = R_i, the wall spring also E_w d_i) kn = 2 E_s R_i, i.e. E_p d_p for a rigid
// wall. The stiffness then grows with size, kn ~ E d, and is independent of speed.
// Tangential: kt = `tangential_ratio` kn (default 2/7, which makes the
// tangential and normal oscillation periods of a sphere equal), damping
// gt = `tangential_damping` sqrt(m* kt) (default 1, the study's formula).
#include "sinterbed/dem/contact/contact_law.hpp"
#include "sinterbed/dem/contact/contact_family.hpp"

#include <cmath>

namespace sinterbed::dem {
namespace {

enum class StiffnessFrom { HertzOverlap, ParticleSize };

template <StiffnessFrom From>
class LinearSpringDashpot final : public NormalLaw {
public:
    LinearSpringDashpot(const PairProperties& p, const LawParams& q)
        : c_(LinearCoefficients::of(p, q, From == StiffnessFrom::ParticleSize))
    {
    }

    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int, const LawContext&) const override
    {
        // Most batches are monodisperse: cache the stiffness of the last (m*, R*).
        double lastM = -1, lastR = -1, k = 0;
        for (std::size_t c = begin; c < end; ++c) {
            const double d = b.delta[c];
            if (d <= 0.0) {
                b.fn[c] = b.kn[c] = b.kt[c] = b.gt[c] = 0.0;
                continue;
            }
            if (b.mEff[c] != lastM || b.rEff[c] != lastR) {
                lastM = b.mEff[c];
                lastR = b.rEff[c];
                k = c_.stiffness(lastM, lastR);
            }
            const double kt = c_.ktRatio * k;
            b.kn[c] = k;
            b.kt[c] = kt;
            b.gt[c] = linearTangentialDamping(c_, kt, b.mEff[c]);
            b.fn[c] = linearNormalForce(c_, k, b.mEff[c], d, b.vn[c]);
        }
    }

    double contactTime(double mEff, double rEff, double) const override
    {
        const double k = c_.stiffness(mEff, rEff);
        const double w0 = std::sqrt(k / mEff);
        return M_PI / (w0 * std::sqrt(1.0 - c_.beta * c_.beta));
    }

private:
    LinearCoefficients c_;
};

} // namespace

void registerLinearSpringDashpot()
{
    registerLaw<NormalLaw, LinearSpringDashpot<StiffnessFrom::HertzOverlap>>("linear", LinearCoefficients::params(false));
    registerLaw<NormalLaw, LinearSpringDashpot<StiffnessFrom::ParticleSize>>("linear-size",
                                                                             LinearCoefficients::params(true));
}

} // namespace sinterbed::dem
