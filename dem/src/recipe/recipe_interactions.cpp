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

// interactions[k].materials: the indices of its two materials.
std::array<std::size_t, 2> materialPair(Section& s, const Recipe& r, const std::string& path)
{
    const toml::array* pair = s.array("materials");
    std::vector<std::string> names;
    for (const auto& m : r.materials) names.push_back(m.name);
    if (!pair || pair->size() != 2 || !(*pair)[0].as_string() || !(*pair)[1].as_string())
        throw RecipeError(fmt::format("{}.materials: must be two material names, e.g. [\"glass\", \"glass\"]", path));
    std::array<std::size_t, 2> ab{};
    for (int q = 0; q < 2; ++q) {
        const std::string nm = (*pair)[q].as_string()->get();
        auto it = std::find(names.begin(), names.end(), nm);
        if (it == names.end())
            throw RecipeError(fmt::format("{}.materials[{}] = {}: must be one of {}", path, q, quotedText(nm),
                                          quotedList(names)));
        ab[q] = it - names.begin();
    }
    return ab;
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
InteractionSpec readPairLaws(Section& s, const Recipe& r, const std::array<std::size_t, 2>& ab)
{
    InteractionSpec spec;
    spec.props.youngsEff = effectiveYoungs(r.materials[ab[0]], r.materials[ab[1]]);
    spec.props.shearEff = effectiveShear(r.materials[ab[0]], r.materials[ab[1]]);
    spec.props.youngsSeries = 1.0 / (1.0 / r.materials[ab[0]].youngsModulus + 1.0 / r.materials[ab[1]].youngsModulus);
    spec.props.restitution = s.number("restitution", 0.0, 1.0, std::nullopt);
    spec.props.friction = s.number("friction", 0.0, 10.0, std::nullopt);
    spec.props.rollingFriction = s.number("rolling_friction", 0.0, 10.0, 0.0);
    spec.normal = {s.text("normal", LawRegistry<NormalLaw>::instance().names(), "hertz"), s.params("normal_params")};
    spec.tangential = {s.text("tangential", LawRegistry<TangentialLaw>::instance().names(), "history"),
                       s.params("tangential_params")};
    spec.rolling = {s.text("rolling", LawRegistry<RollingLaw>::instance().names(), "none"), s.params("rolling_params")};
    spec.adhesion = {s.text("adhesion", LawRegistry<AdhesionLaw>::instance().names(), "none"),
                     s.params("adhesion_params")};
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
        // Build once here so that law parameter errors surface at parse time.
        Interaction probe(spec);
        (void)probe;
        r.interactions.push_back({ab[0], ab[1], spec});
    }
}

} // namespace

void readInteractions(Section& top, Recipe& r)
{
    const toml::array* its = top.array("interactions");
    if (!its || its->empty()) throw RecipeError("interactions is missing: required, an array of tables [[interactions]]");
    registerBuiltinLaws();
    for (std::size_t k = 0; k < its->size(); ++k) {
        const std::string path = fmt::format("interactions[{}]", k);
        if (!(*its)[k].as_table()) throw RecipeError(fmt::format("{}: must be a table", path));
        Section s((*its)[k].as_table(), path);
        const std::array<std::size_t, 2> ab = materialPair(s, r, path);
        const std::string kinds = s.text("pairs", {"particle-particle", "particle-wall", "both"}, "both");
        const InteractionSpec spec = readPairLaws(s, r, ab);
        s.finish();
        addInteractions(r, ab, spec, kinds);
    }
}

} // namespace sinterbed::dem::recipe_detail
