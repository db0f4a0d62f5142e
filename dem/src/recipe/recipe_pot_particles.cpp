// [pot] and [particles]: the cylinder, its grid and lid, and the particles' sizes (one
// diameter or a sieve table) and material; and the film each surface-split material's liquid
// makes on them.
#include "recipe_readers.hpp"

#include <fmt/core.h>

#include <cmath>
#include <optional>

namespace sinterbed::dem::recipe_detail {
namespace {

struct PotFields {
    double diameter = 0, height = 0;
    std::string wallMaterial, gridMaterial, topMaterial;
    bool topPlane = false;
};

const FieldTable<PotFields>& potTable()
{
    static const FieldTable<PotFields> t = [] {
        FieldTable<PotFields> t("pot", "the cylinder the particles are poured into");
        const char* material = "a name of [[materials]]";
        t.number("diameter", &PotFields::diameter, kMetre, Range{kMinPotDiameter, kMaxPotDiameter}, 0.0,
                 "the cylinder's inner diameter").required();
        t.number("height", &PotFields::height, kMetre, Range{kMinPotHeight, kMaxPotHeight}, 0.0,
                 "the cylinder's height above the grid").required();
        t.text("wall_material", &PotFields::wallMaterial, "", material, "the cylinder wall's material",
               "the first material");
        t.text("grid_material", &PotFields::gridMaterial, "", material, "the grid's material (the plane z = 0)",
               "the first material");
        t.flag("top_plane", &PotFields::topPlane, false, "a lid at the pot's height");
        t.text("top_material", &PotFields::topMaterial, "", material, "the lid's material", "the first material");
        return t;
    }();
    return t;
}

// Sizes are bounded by half the largest pot; the recipe's own pot bounds them further.
constexpr double kMinDiameter = 1e-6, kMaxDiameter = 0.5 * kMaxPotDiameter;

const FieldTable<SieveSampler::SizeClass>& sieveClassTable()
{
    using C = SieveSampler::SizeClass;
    static const FieldTable<C> t = [] {
        FieldTable<C> t("particles.sieve", "one size class, an inline table of the sieve array");
        t.number("lower", &C::lower, kMetre, Range{kMinDiameter, kMaxDiameter}, 0.0,
                 "the class's smallest diameter (at most half the pot's diameter)").required();
        t.number("upper", &C::upper, kMetre, Range{kMinDiameter, kMaxDiameter}, 0.0,
                 "the class's largest diameter (at least lower, at most half the pot's diameter)").required();
        t.number("mass_fraction", &C::massFraction, unit::none, Range{0.0, 1.0}, 0.0,
                 "the class's share of the mass; the classes' shares sum to 1 (within 0.001)").required();
        return t;
    }();
    return t;
}

struct ParticleFields {
    std::string material;
    std::optional<double> diameter;
    std::vector<SieveSampler::SizeClass> sieve;
    bool sieveGiven = false;
    SieveSampler::WithinClass withinClass = SieveSampler::WithinClass::NumberLogUniform;
};

bool readSieve(const toml::node& n, ParticleFields& p)
{
    std::vector<const toml::table*> classes;
    if (!tablesOf(n, classes)) return false;
    for (std::size_t k = 0; k < classes.size(); ++k) {
        SieveSampler::SizeClass c{};
        sieveClassTable().read(classes[k], c, "", fmt::format("particles.sieve[{}]", k));
        p.sieve.push_back(c);
    }
    p.sieveGiven = true;
    return true;
}

const FieldTable<ParticleFields>& particleTable()
{
    using W = SieveSampler::WithinClass;
    static const FieldTable<ParticleFields> t = [] {
        FieldTable<ParticleFields> t("particles", "the particles' sizes and material");
        t.text("material", &ParticleFields::material, "", "a name of [[materials]]", "the particles' material",
               "the first material");
        t.number("diameter", &ParticleFields::diameter, kMetre, Range{kMinDiameter, kMaxDiameter},
                 "none: give the sieve", "one diameter for every particle (at most half the pot's diameter); "
                 "exactly one of diameter and sieve");
        t.parsed("sieve", readSieve, "", "a non-empty array of inline tables {lower, upper, mass_fraction}",
                 "none: give the diameter", "the size classes, each an inline table of [particles.sieve]");
        t.choice("within_class", &ParticleFields::withinClass,
                 {{"number-log-uniform", W::NumberLogUniform}, {"mass-log-uniform", W::MassLogUniform}},
                 W::NumberLogUniform,
                 "how sizes spread within a class: number density as 1/d, or mass density as 1/d (with the sieve)");
        return t;
    }();
    return t;
}

void readPot(const RecipeRoot& root, Recipe& r)
{
    PotFields p;
    potTable().applyDefaults(p);
    potTable().read(root.pot, p, "");
    r.potDiameter = p.diameter;
    r.potHeight = p.height;
    r.wallMaterial = materialIndex(r, p.wallMaterial, "pot", "wall_material");
    r.gridMaterial = materialIndex(r, p.gridMaterial, "pot", "grid_material");
    r.topPlane = p.topPlane;
    r.topMaterial = materialIndex(r, p.topMaterial, "pot", "top_material");
}

// A size no larger than half the pot: a larger particle does not fit through the pour zone.
void requireInPot(const Recipe& r, double d, const std::string& table, const std::string& key, double lo)
{
    const double hi = 0.5 * r.potDiameter;
    if (!(d >= lo && d <= hi))
        config::refuseField("", table, key, config::numberText(d),
                            fmt::format("[{}, {}] m ({} half the pot's diameter)", config::numberText(lo),
                                        config::numberText(hi), lo > kMinDiameter ? "from lower to" : "at most"));
}

void readParticles(const RecipeRoot& root, Recipe& r)
{
    ParticleFields p;
    particleTable().applyDefaults(p);
    const config::GivenKeys given = particleTable().read(root.particles, p, "");
    r.particleMaterial = materialIndex(r, p.material, "particles", "material");
    if (p.diameter.has_value() == p.sieveGiven)
        throw RecipeError("particles: give exactly one of particles.diameter (m) or particles.sieve (table)");
    if (p.diameter) {
        if (given.count("within_class"))
            config::refuseField("", "particles", "within_class", "given", "only with particles.sieve");
        requireInPot(r, *p.diameter, "particles", "diameter", kMinDiameter);
        r.diameter = *p.diameter;
        return;
    }
    double total = 0;
    for (std::size_t k = 0; k < p.sieve.size(); ++k) {
        const auto& c = p.sieve[k];
        const std::string table = fmt::format("particles.sieve[{}]", k);
        requireInPot(r, c.lower, table, "lower", kMinDiameter);
        requireInPot(r, c.upper, table, "upper", c.lower);
        total += c.massFraction;
    }
    if (std::abs(total - 1.0) > 1e-3)
        throw RecipeError(fmt::format("particles.sieve: mass fractions sum to {}, must sum to 1 (within 0.001)", total));
    r.sieve = p.sieve;
    r.withinClass = p.withinClass;
}

// Surface split: one film thickness h on every particle, chosen so that the pour's liquid,
// h x (its surface), is liquid_fraction x (its volume) in expectation over the size
// distribution: h = liquid_fraction E[d^3] / (6 E[d^2]) (liquid_fraction d32 / 6).
void setLiquidFilms(Recipe& r)
{
    const auto sampler = r.sampler();
    const double volumeOverSurface = sampler->meanCube() / (6.0 * sampler->meanSquare());
    for (Material& m : r.materials)
        if (m.liquidSplit == LiquidSplit::Surface) m.liquidFilm = m.liquidFraction * volumeOverSurface;
}

} // namespace

void readPotAndParticles(const RecipeRoot& root, Recipe& r)
{
    readPot(root, r);
    readParticles(root, r);
    setLiquidFilms(r);
}

std::vector<config::TableDoc> potAndParticleDocs()
{
    return {{"[pot]", potTable().docs()},
            {"[particles]", particleTable().docs()},
            {"[particles.sieve] (each element of the array)", sieveClassTable().docs()}};
}

} // namespace sinterbed::dem::recipe_detail
