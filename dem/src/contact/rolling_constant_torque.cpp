// Constant directional torque rolling resistance (model A of Ai et al. 2011,
// LIGGGHTS "cdt"): a torque of fixed size opposing the relative rolling
// angular velocity,
//   Mr = -mu_r R* |Fn| wr_t / |wr_t|,   wr_t = (w_i - w_j) minus its twist part.
// It decelerates a rolling sphere uniformly; at rest it chatters with an
// amplitude of order mu_r R* Fn dt / I, which is the known weakness of model A.
#include "sinterbed/dem/contact/contact_law.hpp"
#include "sinterbed/dem/contact/contact_family.hpp"

#include <cmath>

namespace sinterbed::dem {
namespace {

class RollingConstantTorque final : public RollingLaw {
public:
    RollingConstantTorque(const PairProperties& p, const LawParams& q) : mur_(p.rollingFriction)
    {
    }
    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int, const LawContext&) const override
    {
        for (std::size_t c = begin; c < end; ++c) {
            if (b.delta[c] <= 0.0) { b.mr[c].setZero(); continue; }
            b.mr[c] = constantRollingTorque(mur_, b.rEff[c], b.fn[c], b.wr[c], b.n[c]);
        }
    }

private:
    double mur_;
};

class NoRolling final : public RollingLaw {
public:
    NoRolling(const PairProperties&, const LawParams&) {}
    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int, const LawContext&) const override
    {
        for (std::size_t c = begin; c < end; ++c) b.mr[c].setZero();
    }
};

} // namespace

void registerRollingConstantTorque()
{
    registerLaw<RollingLaw, RollingConstantTorque>("constant-torque", {});
    registerLaw<RollingLaw, NoRolling>("none", {});
}

} // namespace sinterbed::dem
