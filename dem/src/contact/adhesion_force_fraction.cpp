// Constant force-fraction adhesion (Rocky's adhesive model as the pot-grate
// study describes it):
//   F_adh = f_adh min(m_i, m_j) g    while the gap is at most delta_adh.
// Mass: the smaller of the two particle masses, as in the study; for a wall the
// particle's own mass (a wall has no mass to take the minimum with).
// g is standard gravity 9.81 m/s2 (a property of the law, not of the run's
// gravity vector, so that a test without gravity still sees adhesion).
#include "sinterbed/dem/contact/contact_law.hpp"
#include "sinterbed/dem/contact/contact_family.hpp"

#include <algorithm>

namespace sinterbed::dem {
namespace {

class AdhesionForceFraction final : public AdhesionLaw {
public:
    AdhesionForceFraction(const PairProperties&, const LawParams& q)
        : a_(ForceFractionAdhesion::of(q))
    {
    }
    double reach() const override { return a_.distance; }
    void apply(ContactBatch& b, std::size_t begin, std::size_t end, int, const LawContext&) const override
    {
        for (std::size_t c = begin; c < end; ++c) b.fadh[c] = a_.force(b.delta[c], b.mi[c], b.mj[c]);
    }

private:
    ForceFractionAdhesion a_;
};

class NoAdhesion final : public AdhesionLaw {
public:
    NoAdhesion(const PairProperties&, const LawParams&) {}
    void apply(ContactBatch&, std::size_t, std::size_t, int, const LawContext&) const override {}
};

} // namespace

void registerAdhesionForceFraction()
{
    registerLaw<AdhesionLaw, AdhesionForceFraction>("force-fraction", ForceFractionAdhesion::params());
    registerLaw<AdhesionLaw, NoAdhesion>("none", {});
}

} // namespace sinterbed::dem
