// The four slots of a contact model (normal, tangential, rolling, adhesion),
// each a small class chosen by name per material pair (LAMMPS granular style).
// Every law processes a run of contacts of one interaction in a ContactBatch.
#pragma once
#include "sinterbed/dem/contact/contact_batch.hpp"
#include "sinterbed/dem/contact/law_params.hpp"

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sinterbed::dem {

/// What a law may know about the material pair it serves.
struct PairProperties {
    double youngsEff = 0;        ///< E* (Pa)
    double youngsSeries = 0;     ///< 1/(1/E1 + 1/E2) (Pa): two size-springs in series (linear-size law)
    double shearEff = 0;         ///< G* (Pa)
    double restitution = 0.5;    ///< normal coefficient of restitution
    double friction = 0.5;       ///< Coulomb sliding friction
    double rollingFriction = 0;  ///< rolling friction coefficient (dimensionless)
    bool wall = false;           ///< particle-wall pair
};

struct LawContext {
    double dt = 0;
};

/// One history value per entry; on a pair swap (i <-> j) entries flagged
/// antisymmetric change sign (tangential spring, rolling spring).
struct HistoryLayout {
    int size = 0;
    std::vector<bool> antisymmetric;
};

class ContactLaw {
public:
    virtual ~ContactLaw() = default;
    virtual HistoryLayout history() const { return {}; }
    /// Separation (m) beyond contact over which this law still acts (adhesion).
    virtual double reach() const { return 0.0; }
    /// Process contacts [begin, end) of the batch; `hist[c] + offset` is this law's history.
    virtual void apply(ContactBatch& b, std::size_t begin, std::size_t end, int offset,
                       const LawContext& ctx) const = 0;
};

class NormalLaw : public ContactLaw {
public:
    /// Duration of a head-on contact at impact speed v (for the time-step criterion).
    virtual double contactTime(double mEff, double rEff, double impactSpeed) const = 0;
};
class TangentialLaw : public ContactLaw {};
class RollingLaw : public ContactLaw {};
class AdhesionLaw : public ContactLaw {
public:
    /// Whether the law is defined for particle-wall pairs.
    virtual bool allowsWalls() const { return true; }
};

/// Name -> creator table for one law slot.
template <class Law>
class LawRegistry {
public:
    using Creator = std::function<std::unique_ptr<Law>(const PairProperties&, const LawParams&)>;
    static LawRegistry& instance()
    {
        static LawRegistry r;
        return r;
    }
    void add(const std::string& name, Creator c, LawParamList params)
    {
        creators_[name] = std::move(c);
        params_[name] = std::move(params);
    }
    bool has(const std::string& name) const { return creators_.count(name) != 0; }
    /// The parameters law `name` declares (none for a name not registered).
    const LawParamList& params(const std::string& name) const
    {
        static const LawParamList none;
        const auto it = params_.find(name);
        return it == params_.end() ? none : it->second;
    }
    std::vector<std::string> names() const
    {
        std::vector<std::string> out;
        for (const auto& kv : creators_) out.push_back(kv.first);
        return out;
    }
    /// Law `name` for the pair, its parameters checked against its declaration first.
    std::unique_ptr<Law> create(const std::string& name, const PairProperties& p, const LawParams& q) const;

private:
    std::map<std::string, Creator> creators_;
    std::map<std::string, LawParamList> params_;
};

/// Registers every built-in law (idempotent). Called by the interaction table.
void registerBuiltinLaws();

/// Helper used by each law file: `registerLaw<NormalLaw, HertzMindlin>("hertz", {})`, with the
/// law's parameters.
template <class Slot, class Law>
void registerLaw(const std::string& name, LawParamList params)
{
    LawRegistry<Slot>::instance().add(
        name,
        [](const PairProperties& p, const LawParams& q) { return std::unique_ptr<Slot>(std::make_unique<Law>(p, q)); },
        std::move(params));
}

} // namespace sinterbed::dem
