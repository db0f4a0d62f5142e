// Hysteretic linear spring (Walton & Braun 1986), the elastic-plastic normal
// law of Rocky's "hysteretic linear spring" model: a moist green granule
// dents permanently where it is struck and keeps the dent.
//   loading  (d >= d_max):  Fn = K1 d,                  d_max <- d
//   otherwise:              Fn = max(0, K2 (d - d_p)),  d_p = d_max (1 - K1/K2)
// K2 = K1 / e^2, so a head-on impact rebounds with exactly the restitution e
// (the kinetic energy K1 d_max^2 / 2 stored on loading, K2 (d_max - d_p)^2 / 2
// returned on unloading) and leaves a residual overlap d_p = d_max (1 - e^2):
// with the granules' e = 0.1 that is 99 % of the deepest overlap of the impact.
// The bed's overlaps therefore follow the pour's impacts, d_max = v sqrt(m*/K1),
// i.e. E^(-1/2), instead of the much smaller static overlaps of the elastic law
// (weight / K1) - which is what makes the pot-grate study's bed denser and its
// pressure drop higher as E falls. There is no dashpot: the loop is the damping.
//
// K1 comes from the particle sizes as in `linear-size` (1/K1 = 1/(E_i d_i) +
// 1/(E_j d_j)), or is `stiffness` (N/m); the parameters and the force are the
// contact family's (contact_family.hpp), which the fused loop shares. History:
// d_max (reset when the surfaces part). Tangential stiffness `tangential_ratio` K1 (default 2/7),
// damping `tangential_damping` sqrt(m* kt) (default 1), as the linear law. The normal
// stiffness handed on (the elastic-plastic rolling law's kr) is the current branch's:
// K1 while loading, K2 otherwise.
// The time step must resolve the stiff branch: the contact time reported is
// that of the spring K2.
#include "sinterbed/dem/contact/contact_family.hpp"

#include <cmath>

namespace sinterbed::dem {
namespace {

class LinearHysteretic final : public NormalLaw {
public:
    LinearHysteretic(const PairProperties& p, const LawParams& q)
        : stiffening_(hystereticStiffening(p.restitution, q.path())), c_(hystereticLoadingSpring(p, q))
    {
    }

    HistoryLayout history() const override { return {1, {false}}; }

    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int off, const LawContext&) const override
    {
        for (std::size_t c = begin; c < end; ++c) {
            double* dMax = b.hist[c] + off;
            const double d = b.delta[c];
            if (d <= 0.0) {
                *dMax = 0.0;
                b.fn[c] = b.kn[c] = b.kt[c] = b.gt[c] = 0.0;
                continue;
            }
            const double k1 = c_.stiffness(b.mEff[c], b.rEff[c]);
            const double kt = c_.ktRatio * k1;
            b.kt[c] = kt;
            b.gt[c] = linearTangentialDamping(c_, kt, b.mEff[c]);
            b.fn[c] = hystereticNormalForce(stiffening_, k1, d, *dMax, b.kn[c]);
        }
    }

    double contactTime(double mEff, double rEff, double) const override
    {
        return M_PI * std::sqrt(mEff / (stiffening_ * c_.stiffness(mEff, rEff)));
    }

private:
    double stiffening_; // K2 / K1 = 1 / e^2 (checked before the spring reads the restitution)
    LinearCoefficients c_;
};

} // namespace

void registerLinearHysteretic()
{
    registerLaw<NormalLaw, LinearHysteretic>("linear-hysteretic", LinearCoefficients::params(true));
}

} // namespace sinterbed::dem
