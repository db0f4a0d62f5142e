// Linear cohesion with pull-off force F0 and pull-off distance D0 (the
// upscaling study's PFC model): the attraction is F0 while the particles
// overlap and falls linearly to zero at a gap of D0,
//   F_adh = F0                  gap <= 0
//   F_adh = F0 (1 - gap / D0)   0 < gap < D0
//   F_adh = 0                   gap >= D0.
// So F0 is the force needed to pull a touching pair apart and D0 the distance
// over which it must be applied (work of separation F0 D0 / 2).
#include "sinterbed/dem/contact/contact_law.hpp"

namespace sinterbed::dem {
namespace {

class AdhesionLinearCohesion final : public AdhesionLaw {
public:
    AdhesionLinearCohesion(const PairProperties&, const LawParams& q)
        : f0_(q.value("pull_off_force")), d0_(q.value("pull_off_distance"))
    {
    }
    double reach() const override { return d0_; }
    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int, const LawContext&) const override
    {
        for (std::size_t c = begin; c < end; ++c) {
            const double gap = -b.delta[c];
            b.fadh[c] = gap <= 0.0 ? f0_ : (gap < d0_ ? f0_ * (1.0 - gap / d0_) : 0.0);
        }
    }

private:
    double f0_, d0_;
};

} // namespace

void registerAdhesionLinearCohesion()
{
    registerLaw<AdhesionLaw, AdhesionLinearCohesion>(
        "linear-cohesion", {{"pull_off_force", "N", 1e-15, 1e6, std::nullopt, "the attraction at contact"},
                            {"pull_off_distance", "m", 1e-12, 1.0, std::nullopt, "the gap at which it falls to 0"}});
}

} // namespace sinterbed::dem
