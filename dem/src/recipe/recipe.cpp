// The pack recipe: its parse in order (each table's reader in recipe_*.cpp), the pot and
// the particles, whose sizes give the defaults of what follows, and the system it builds.
#include "sinterbed/dem/recipe.hpp"

#include "sinterbed/dem/shape/rounded_shapes.hpp"
#include "sinterbed/dem/time_step.hpp"
#include "recipe_readers.hpp"

#include <fmt/core.h>
#include <toml++/toml.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace sinterbed::dem {
namespace {

using namespace recipe_detail;

// [pot]: the cylinder, its grid and lid, and their materials.
void readPot(Section& top, Recipe& r)
{
    Section pot = top.sub("pot", true);
    r.potDiameter = pot.number("diameter", kMinPotDiameter, kMaxPotDiameter, std::nullopt, "m");
    r.potHeight = pot.number("height", kMinPotHeight, kMaxPotHeight, std::nullopt, "m");
    r.wallMaterial = materialIndex(r, pot, "wall_material", r.materials[0].name);
    r.gridMaterial = materialIndex(r, pot, "grid_material", r.materials[0].name);
    r.topPlane = pot.boolean("top_plane", false);
    r.topMaterial = materialIndex(r, pot, "top_material", r.materials[0].name);
    pot.finish();
}

// [particles]: one diameter or a sieve table, and the particles' material.
void readParticles(Section& top, Recipe& r)
{
    Section part = top.sub("particles", true);
    r.particleMaterial = materialIndex(r, part, "material", r.materials[0].name);
    const toml::array* sieve = part.array("sieve");
    if (part.has("diameter") == (sieve != nullptr))
        throw RecipeError("particles: give exactly one of particles.diameter (m) or particles.sieve (table)");
    if (part.has("diameter")) r.diameter = part.number("diameter", 1e-6, 0.5 * r.potDiameter, std::nullopt, "m");
    if (sieve) {
        double total = 0;
        for (std::size_t k = 0; k < sieve->size(); ++k) {
            const std::string path = fmt::format("particles.sieve[{}]", k);
            if (!(*sieve)[k].as_table()) throw RecipeError(fmt::format("{}: must be an inline table", path));
            Section c((*sieve)[k].as_table(), path);
            SieveSampler::SizeClass sc;
            sc.lower = c.number("lower", 1e-6, 0.5 * r.potDiameter, std::nullopt, "m");
            sc.upper = c.number("upper", sc.lower, 0.5 * r.potDiameter, std::nullopt, "m (>= lower)");
            sc.massFraction = c.number("mass_fraction", 0.0, 1.0, std::nullopt);
            c.finish();
            total += sc.massFraction;
            r.sieve.push_back(sc);
        }
        if (r.sieve.empty() || std::abs(total - 1.0) > 1e-3)
            throw RecipeError(fmt::format("particles.sieve: mass fractions sum to {}, must sum to 1 (within 0.001)", total));
        const std::string law =
            part.text("within_class", {"number-log-uniform", "mass-log-uniform"}, "number-log-uniform");
        r.withinClass = law == "mass-log-uniform" ? SieveSampler::WithinClass::MassLogUniform
                                                  : SieveSampler::WithinClass::NumberLogUniform;
    }
    part.finish();
}

// The film of each surface-split material, from the size distribution.
void setLiquidFilms(Recipe& r)
{
    // Surface split: one film thickness h on every particle, chosen so that the pour's liquid,
    // h x (its surface), is liquid_fraction x (its volume) in expectation over the size
    // distribution: h = liquid_fraction E[d^3] / (6 E[d^2]) (liquid_fraction d32 / 6).
    {
        const auto sampler = r.sampler();
        const double volumeOverSurface = sampler->meanCube() / (6.0 * sampler->meanSquare());
        for (Material& m : r.materials)
            if (m.liquidSplit == LiquidSplit::Surface) m.liquidFilm = m.liquidFraction * volumeOverSurface;
    }
}

Recipe parseRecipeFields(const std::string& tomlText, const std::string& source)
{
    Recipe r;
    r.text = tomlText;
    r.source = source;
    toml::table root;
    try {
        root = toml::parse(tomlText, source);
    } catch (const toml::parse_error& e) {
        throw RecipeError(fmt::format("TOML syntax error at line {}: {}", e.source().begin.line,
                                      e.description()));
    }
    Section top(&root, "");
    r.seed = top.integer("seed", 0, std::numeric_limits<std::int64_t>::max(), 1);
    // In this order: the pot and the particles give the defaults of what follows.
    readMaterials(top, r);
    readPot(top, r);
    readParticles(top, r);
    setLiquidFilms(r);
    readMeshWalls(top, r, source);
    readInteractions(top, r);
    readPour(top, r);
    readRunControls(top, r);
    top.finish();
    return r;
}

} // namespace

Recipe parseRecipe(const std::string& tomlText, const std::string& source)
{
    try {
        return parseRecipeFields(tomlText, source);
    } catch (const RecipeError& e) {
        throw RecipeError(fmt::format("{}: {}", source, e.what()));
    }
}

Recipe loadRecipe(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw RecipeError(fmt::format("{}: cannot read the recipe", path));
    std::stringstream ss;
    ss << in.rdbuf();
    return parseRecipe(ss.str(), path);
}

bool sameRecipeInputs(const std::string& a, const std::string& b)
{
    if (a == b) return true;
    try {
        return toml::parse(a) == toml::parse(b);
    } catch (const toml::parse_error&) {
        return false;
    }
}

std::shared_ptr<const SizeSampler> Recipe::sampler() const
{
    if (diameter > 0) return std::make_shared<MonodisperseSampler>(diameter);
    return std::make_shared<SieveSampler>(sieve, withinClass);
}

std::string buildSystem(const Recipe& r, DemSystem& sys)
{
    sys.materials = r.materials;
    if (r.shaped()) {
        std::vector<RoundedSolid> solids;
        for (const ShapeSpec& s : r.shapes) solids.push_back(makeRoundedSolid(s));
        sys.shape = std::make_unique<RoundedShapes>(std::move(solids));
    }
    sys.interactions.resize(r.materials.size());
    for (const auto& e : r.interactions) sys.interactions.set(e.a, e.b, e.spec);
    const double R = 0.5 * r.potDiameter;
    sys.walls.clear();
    sys.walls.push_back(std::make_unique<PlaneWall>(static_cast<std::uint16_t>(r.gridMaterial), Vec3::Zero(), Vec3::UnitZ()));
    sys.walls.push_back(std::make_unique<CylinderWall>(static_cast<std::uint16_t>(r.wallMaterial), 0.0, 0.0, R));
    if (r.topPlane)
        sys.walls.push_back(std::make_unique<PlaneWall>(static_cast<std::uint16_t>(r.topMaterial),
                                                        Vec3(0, 0, r.potHeight), -Vec3::UnitZ()));
    for (const auto& m : r.meshWalls)
        sys.walls.push_back(std::make_unique<MeshWall>(static_cast<std::uint16_t>(m.material), m.mesh->facets, m.sides));
    auto sampler = r.sampler();
    const double dmax = sampler->maxDiameter(), dmin = sampler->minDiameter();
    sys.domainLo = Vec3(-R - dmax, -R - dmax, -dmax);
    sys.domainHi = Vec3(R + dmax, R + dmax, r.potHeight + dmax);
    sys.skin = r.skinFraction * dmin;
    sys.limits.maxOverlapRatio = r.maxOverlapRatio;
    sys.embedding = r.embedding;
    sys.limits.maxSpeed = r.maxSpeed > 0 ? r.maxSpeed : 5.0 * std::max(1.0, r.impactSpeed);
    const TimeStepChoice c = chooseTimeStep(sys, 0.5 * dmin, r.materials[r.particleMaterial].density, r.impactSpeed,
                                            r.safetyRayleigh, r.safetyContact, r.fixedTimeStep, static_cast<int>(r.particleMaterial));
    if (r.fixedTimeStep > 0 && r.fixedTimeStep < kMinStepOfCriteria * std::min(c.rayleigh, c.contact))
        throw RecipeError(fmt::format(
            "{}: time_step.fixed = {:g} s: below {:g} of the Rayleigh time ({:.4g} s) or of the contact time ({:.4g} s) "
            "of the smallest particles, the shortest step that time_step.safety_rayleigh and safety_contact allow: "
            "it resolves no contact better and only makes the pack longer ({:.3g} steps per simulated second)",
            r.source, r.fixedTimeStep, kMinStepOfCriteria, c.rayleigh, c.contact, 1.0 / r.fixedTimeStep));
    sys.dt = c.dt;
    std::string meshes;
    for (std::size_t k = 0; k < r.meshWalls.size(); ++k) {
        const auto& m = r.meshWalls[k];
        meshes += fmt::format("; wall from {}: {} facets{}, {}", m.resolved, m.mesh->facets.size(),
                              m.mesh->degenerateDropped ? fmt::format(" ({} of zero area dropped)", m.mesh->degenerateDropped) : "",
                              m.sides == MeshWall::Sides::Both ? "both sides" : "normal side only");
    }
    return fmt::format("time step {:.5g} s ({}; Rayleigh time {:.5g} s, contact time {:.5g} s at {:.3g} m/s: "
                       "dt/t_R = {:.3f}, dt/t_c = {:.3f}){}",
                       c.dt, c.limitedBy, c.rayleigh, c.contact, r.impactSpeed, c.dt / c.rayleigh, c.dt / c.contact, meshes);
}

} // namespace sinterbed::dem
