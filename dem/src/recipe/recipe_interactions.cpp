// [[interactions]]: the contact laws of each material pair, for particle pairs, particle-wall
// pairs or both.
#include "recipe_readers.hpp"

#include <fmt/core.h>
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace sinterbed::dem::recipe_detail {
namespace {

struct InteractionFields {
    std::array<std::string, 2> materials;
    std::string pairs = "both";
    double restitution = 0, friction = 0, rollingFriction = 0;
    std::string normal, tangential, rolling, adhesion;
    const toml::table* normalParams = nullptr;
    const toml::table* tangentialParams = nullptr;
    const toml::table* rollingParams = nullptr;
    const toml::table* adhesionParams = nullptr;
};

bool readMaterialPair(const toml::node& n, InteractionFields& f)
{
    const toml::array* pair = n.as_array();
    if (!pair || pair->size() != 2 || !(*pair)[0].as_string() || !(*pair)[1].as_string()) return false;
    for (std::size_t q = 0; q < 2; ++q) f.materials[q] = (*pair)[q].as_string()->get();
    return true;
}

// A law's parameter table: numbers only, which the law itself checks by name and range.
std::function<bool(const toml::node&, InteractionFields&)> paramsAt(const toml::table* InteractionFields::*member)
{
    return [member](const toml::node& n, InteractionFields& f) {
        const toml::table* t = n.as_table();
        if (!t) return false;
        for (const auto& kv : *t)
            if (!kv.second.is_number()) return false;
        f.*member = t;
        return true;
    };
}

// The registered laws of one kind, as the reference and the messages list them.
template <class Law>
const char* lawNames()
{
    static const std::string names = [] {
        registerBuiltinLaws();
        std::string s;
        for (const auto& n : LawRegistry<Law>::instance().names()) s += (s.empty() ? "`" : ", `") + n + "`";
        return s;
    }();
    return names.c_str();
}

template <class Law>
bool isLaw(const std::string& name)
{
    registerBuiltinLaws();
    const auto names = LawRegistry<Law>::instance().names();
    return std::find(names.begin(), names.end(), name) != names.end();
}

const FieldTable<InteractionFields>& interactionTable()
{
    using F = InteractionFields;
    static const FieldTable<F> t = [] {
        FieldTable<F> t("interactions", "the contact laws of one pair of materials");
        t.parsed("materials", readMaterialPair, "", "two names of [[materials]], e.g. [\"glass\", \"glass\"]",
                 "required", "the pair's materials").required();
        t.choice("pairs", &F::pairs,
                 {{"particle-particle", std::string("particle-particle")},
                  {"particle-wall", std::string("particle-wall")},
                  {"both", std::string("both")}},
                 std::string("both"), "the contacts these laws govern");
        t.number("restitution", &F::restitution, unit::none, Range{0.0, 1.0}, 0.0,
                 "normal coefficient of restitution").required();
        t.number("friction", &F::friction, unit::none, Range{0.0, 10.0}, 0.0, "Coulomb sliding friction coefficient")
            .required();
        t.number("rolling_friction", &F::rollingFriction, unit::none, Range{0.0, 10.0}, 0.0,
                 "rolling friction coefficient (with a rolling law)");
        const auto law = [&t](const char* key, std::string F::*member, const char* def, const char* allowed,
                              bool (*valid)(const std::string&), const char* doc) {
            t.text(key, member, def, allowed, doc, "", valid);
        };
        law("normal", &F::normal, "hertz", lawNames<NormalLaw>(), isLaw<NormalLaw>, "the normal force law");
        t.parsed("normal_params", paramsAt(&F::normalParams), "", "a table of numbers", "none",
                 "the normal law's parameters (each law's table below)");
        law("tangential", &F::tangential, "history", lawNames<TangentialLaw>(), isLaw<TangentialLaw>,
            "the tangential force law");
        t.parsed("tangential_params", paramsAt(&F::tangentialParams), "", "a table of numbers", "none",
                 "the tangential law's parameters");
        law("rolling", &F::rolling, "none", lawNames<RollingLaw>(), isLaw<RollingLaw>, "the rolling resistance law");
        t.parsed("rolling_params", paramsAt(&F::rollingParams), "", "a table of numbers", "none",
                 "the rolling law's parameters");
        law("adhesion", &F::adhesion, "none", lawNames<AdhesionLaw>(), isLaw<AdhesionLaw>, "the adhesion law");
        t.parsed("adhesion_params", paramsAt(&F::adhesionParams), "", "a table of numbers", "none",
                 "the adhesion law's parameters");
        return t;
    }();
    return t;
}

// A law's parameters, named in its messages by `path`.
LawParams paramsOf(const toml::table* table, const std::string& path)
{
    LawParams q(path);
    if (table)
        for (const auto& kv : *table) q.set(std::string(kv.first.str()), kv.second.value<double>().value());
    return q;
}

// Largest bridge: two of the wettest, largest particles at the formation fraction (its
// rupture distance is the law's reach, which the neighbour lists must cover).
double largestBridgeVolume(const Recipe& r, const std::array<std::size_t, 2>& ab, const LawParams& params)
{
    const double dmax = r.sampler()->maxDiameter();
    double most = 0; // free liquid of the largest particle, m3
    for (std::size_t q : ab) {
        const Material& m = r.materials[q];
        most = std::max(most, m.liquidSplit == LiquidSplit::Surface ? m.liquidFilm * M_PI * dmax * dmax
                                                                     : m.liquidFraction * M_PI / 6 * dmax * dmax * dmax);
    }
    const double frac = params.has("bridge_fraction") ? 0.5 : 0.1;
    return std::max(1e-30, 2 * frac * most);
}

// The pair's properties and its laws with their parameter tables.
InteractionSpec pairLaws(const InteractionFields& f, const Recipe& r, const std::array<std::size_t, 2>& ab,
                         const std::string& path)
{
    InteractionSpec spec;
    spec.props.youngsEff = effectiveYoungs(r.materials[ab[0]], r.materials[ab[1]]);
    spec.props.shearEff = effectiveShear(r.materials[ab[0]], r.materials[ab[1]]);
    spec.props.youngsSeries = 1.0 / (1.0 / r.materials[ab[0]].youngsModulus + 1.0 / r.materials[ab[1]].youngsModulus);
    spec.props.restitution = f.restitution;
    spec.props.friction = f.friction;
    spec.props.rollingFriction = f.rollingFriction;
    spec.normal = {f.normal, paramsOf(f.normalParams, path + ".normal_params")};
    spec.tangential = {f.tangential, paramsOf(f.tangentialParams, path + ".tangential_params")};
    spec.rolling = {f.rolling, paramsOf(f.rollingParams, path + ".rolling_params")};
    spec.adhesion = {f.adhesion, paramsOf(f.adhesionParams, path + ".adhesion_params")};
    if (spec.adhesion.name == "capillary" && !spec.adhesion.params.has("max_bridge_volume"))
        spec.adhesion.params.set("max_bridge_volume", largestBridgeVolume(r, ab, spec.adhesion.params));
    return spec;
}

// One entry per pair kind that PAIRS names.
void addInteractions(Recipe& r, const std::array<std::size_t, 2>& ab, InteractionSpec spec, const std::string& kinds)
{
    for (PairKind kind : {PairKind::ParticleParticle, PairKind::ParticleWall}) {
        if (kinds == "particle-particle" && kind != PairKind::ParticleParticle) continue;
        if (kinds == "particle-wall" && kind != PairKind::ParticleWall) continue;
        spec.kind = kind;
        spec.props.wall = kind == PairKind::ParticleWall;
        // Built once here, so that law parameter errors surface at parse time; the recipe keeps
        // the parameters as checked, their defaults filled.
        const Interaction probe(spec);
        r.interactions.push_back({ab[0], ab[1], probe.spec()});
    }
}

} // namespace

void readInteractions(const RecipeRoot& root, Recipe& r)
{
    std::vector<const toml::table*> tables;
    tablesOf(*root.interactions, tables);
    for (std::size_t k = 0; k < tables.size(); ++k) {
        const std::string path = fmt::format("interactions[{}]", k);
        InteractionFields f;
        interactionTable().applyDefaults(f);
        interactionTable().read(tables[k], f, "", path);
        std::array<std::size_t, 2> ab{};
        for (std::size_t q = 0; q < 2; ++q) {
            if (f.materials[q].empty())
                config::refuseField("", path, fmt::format("materials[{}]", q), "\"\"", "one of " + materialNames(r));
            ab[q] = materialIndex(r, f.materials[q], path, fmt::format("materials[{}]", q));
        }
        addInteractions(r, ab, pairLaws(f, r, ab, path), f.pairs);
    }
}

namespace {

// One table per law that takes parameters: its `slot`_params as the law declares them.
template <class Law>
void addLawDocs(std::vector<config::TableDoc>& docs, const std::string& slot)
{
    registerBuiltinLaws();
    const auto& registry = LawRegistry<Law>::instance();
    for (const std::string& name : registry.names()) {
        const LawParamList& params = registry.params(name);
        if (params.empty()) continue;
        config::TableDoc d{fmt::format("[interactions.{}_params] with {} = \"{}\"", slot, slot, name), {}};
        for (const LawParam& q : params)
            d.fields.push_back({"interactions." + slot + "_params", q.key, q.unit, Range{q.lo, q.hi}.text(q.unit),
                                q.def ? config::numberText(*q.def) : std::string(q.absent), q.doc});
        docs.push_back(std::move(d));
    }
}

} // namespace

std::vector<config::TableDoc> interactionDocs()
{
    std::vector<config::TableDoc> docs{{"[[interactions]]", interactionTable().docs()}};
    addLawDocs<NormalLaw>(docs, "normal");
    addLawDocs<TangentialLaw>(docs, "tangential");
    addLawDocs<RollingLaw>(docs, "rolling");
    addLawDocs<AdhesionLaw>(docs, "adhesion");
    return docs;
}

} // namespace sinterbed::dem::recipe_detail
