// Coulomb friction with a tangential spring history ("tangential history" of
// LIGGGHTS/LAMMPS): the spring xi accumulates vt dt, is projected on the
// current tangent plane (keeping its length) so that it follows the rotating
// contact, and
//   Ft = -kt xi - gt vt          while |kt xi| <= mu |Fn|
//   Ft = -mu |Fn| xi/|xi|,  xi rescaled to |kt xi| = mu |Fn|  when sliding.
// kt and gt come from the normal law (Mindlin for Hertz). Fn is the normal
// contact force without adhesion.
#include "sinterbed/dem/contact/contact_law.hpp"
#include "sinterbed/dem/contact/history_rotation.hpp"

#include <cmath>

namespace sinterbed::dem {
namespace {

class TangentialHistory final : public TangentialLaw {
public:
    TangentialHistory(const PairProperties& p, const LawParams& q) : mu_(p.friction) {}

    HistoryLayout history() const override { return {3, {true, true, true}}; }

    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int off, const LawContext& ctx) const override
    {
        for (std::size_t c = begin; c < end; ++c) {
            double* h = b.hist[c] + off;
            if (b.delta[c] <= 0.0) {
                h[0] = h[1] = h[2] = 0.0;
                b.ft[c].setZero();
                continue;
            }
            b.ft[c] = tangentialSpringForce(b.kt[c], b.gt[c], mu_, b.fn[c], b.vt[c], b.n[c], h, ctx.dt);
        }
    }

private:
    double mu_;
};

// Frictionless contact: no tangential force, no history.
class NoTangential final : public TangentialLaw {
public:
    NoTangential(const PairProperties&, const LawParams&) {}
    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int, const LawContext&) const override
    {
        for (std::size_t c = begin; c < end; ++c) b.ft[c].setZero();
    }
};

} // namespace

void registerTangentialHistory()
{
    registerLaw<TangentialLaw, TangentialHistory>("history", {});
    registerLaw<TangentialLaw, NoTangential>("none", {});
}

} // namespace sinterbed::dem
