// Elastic-plastic spring-dashpot rolling resistance (Ai et al. 2011 model C,
// as LIGGGHTS "epsd2"): a rolling spring of stiffness
//   kr = 2.25 kn mu_r^2 R*^2
// accumulates -kr wr_t dt, and is capped at the full mobilisation torque
// Mmax = mu_r R* |Fn|. The optional viscous part (`damping`, N m s) acts only
// while the spring is below the cap. Unlike the constant-torque model it holds
// a sphere at rest without chattering.
#include "sinterbed/dem/contact/contact_law.hpp"
#include "sinterbed/dem/contact/contact_family.hpp"

#include <cmath>

namespace sinterbed::dem {
namespace {

class RollingEpsd final : public RollingLaw {
public:
    RollingEpsd(const PairProperties& p, const LawParams& q)
        : mur_(p.rollingFriction), damping_(elasticPlasticRollingDamping(q))
    {
    }
    HistoryLayout history() const override { return {3, {true, true, true}}; }

    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int off, const LawContext& ctx) const override
    {
        for (std::size_t c = begin; c < end; ++c) {
            double* h = b.hist[c] + off;
            if (b.delta[c] <= 0.0) {
                h[0] = h[1] = h[2] = 0.0;
                b.mr[c].setZero();
                continue;
            }
            b.mr[c] = elasticPlasticRollingTorque(mur_, damping_, b.kn[c], b.rEff[c], b.fn[c], b.wr[c], b.n[c], h,
                                                  ctx.dt);
        }
    }

private:
    double mur_, damping_;
};

} // namespace

void registerRollingEpsd() { registerLaw<RollingLaw, RollingEpsd>("elastic-plastic", elasticPlasticRollingParams()); }

} // namespace sinterbed::dem
