// The list of built-in contact laws: a new law is one file in this folder
// plus one line here.
#include "sinterbed/dem/contact/contact_law.hpp"

#include <fmt/core.h>
#include <fmt/format.h>

namespace sinterbed::dem {

void registerHertzMindlin();
void registerLinearSpringDashpot();
void registerLinearHysteretic();
void registerTangentialHistory();
void registerRollingConstantTorque();
void registerRollingEpsd();
void registerAdhesionForceFraction();
void registerAdhesionLinearCohesion();
void registerAdhesionJkrSimplified();
void registerAdhesionCapillarySoulie();

void registerBuiltinLaws()
{
    static const bool done = [] {
        registerHertzMindlin();
        registerLinearSpringDashpot();
        registerLinearHysteretic();
        registerTangentialHistory();
        registerRollingConstantTorque();
        registerRollingEpsd();
        registerAdhesionForceFraction();
        registerAdhesionLinearCohesion();
        registerAdhesionJkrSimplified();
        registerAdhesionCapillarySoulie();
        return true;
    }();
    (void)done;
}

template <class Law>
std::unique_ptr<Law> LawRegistry<Law>::create(const std::string& name, const PairProperties& p,
                                              const LawParams& q) const
{
    auto it = creators_.find(name);
    if (it == creators_.end())
        throw RecipeError(fmt::format("{} = \"{}\": unknown law; allowed: {}", q.path(), name,
                                      fmt::join(names(), ", ")));
    LawParams checked = q;
    checked.check(params(name));
    return it->second(p, checked);
}

template class LawRegistry<NormalLaw>;
template class LawRegistry<TangentialLaw>;
template class LawRegistry<RollingLaw>;
template class LawRegistry<AdhesionLaw>;

} // namespace sinterbed::dem
