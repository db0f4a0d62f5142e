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

// A table field of the top level: `node` must be a TOML table.
std::function<bool(const toml::node&, RecipeRoot&)> tableAt(const toml::table* RecipeRoot::*member)
{
    return [member](const toml::node& n, RecipeRoot& root) { return (root.*member = n.as_table()) != nullptr; };
}

// An array-of-tables field of the top level ([[materials]]).
std::function<bool(const toml::node&, RecipeRoot&)> tablesAt(const toml::array* RecipeRoot::*member)
{
    return [member](const toml::node& n, RecipeRoot& root) {
        std::vector<const toml::table*> entries;
        if (!tablesOf(n, entries)) return false;
        root.*member = n.as_array();
        return true;
    };
}

const FieldTable<RecipeRoot>& rootTable()
{
    static const FieldTable<RecipeRoot> t = [] {
        FieldTable<RecipeRoot> t("", "the recipe's top level");
        t.whole("seed", &RecipeRoot::seed, Range{0, 9.2e18}, std::uint64_t{1},
                "seed of the pour's random placement (the same seed gives the same bed)");
        const char* table = "a table";
        const char* tables = "a non-empty array of tables";
        t.parsed("materials", tablesAt(&RecipeRoot::materials), "", tables, "required",
                 "[[materials]]: the materials of the particles and walls").required();
        t.parsed("pot", tableAt(&RecipeRoot::pot), "", table, "required", "[pot]: the cylinder and its grid").required();
        t.parsed("particles", tableAt(&RecipeRoot::particles), "", table, "required",
                 "[particles]: their sizes and material").required();
        t.parsed("walls", tablesAt(&RecipeRoot::walls), "", tables, "none", "[[walls]]: STL walls besides the pot's");
        t.parsed("interactions", tablesAt(&RecipeRoot::interactions), "", tables, "required",
                 "[[interactions]]: the contact laws of each material pair").required();
        t.parsed("pour", tableAt(&RecipeRoot::pour), "", table, "required", "[pour]: how the pot is filled").required();
        t.parsed("settle", tableAt(&RecipeRoot::settle), "", table, "the defaults", "[settle]: when the bed is at rest");
        t.parsed("time_step", tableAt(&RecipeRoot::timeStep), "", table, "the defaults", "[time_step]: the step");
        t.parsed("neighbor", tableAt(&RecipeRoot::neighbor), "", table, "the defaults", "[neighbor]: the list skin");
        t.parsed("output", tableAt(&RecipeRoot::output), "", table, "the defaults", "[output]: checkpoints and files");
        t.parsed("embedding", tableAt(&RecipeRoot::embedding), "", table, "off",
                 "[embedding]: fines that join much larger granules");
        t.parsed("checks", tableAt(&RecipeRoot::checks), "", table, "the defaults", "[checks]: the blow-up limits");
        t.parsed("engine", tableAt(&RecipeRoot::engine), "", table, "this engine", "[engine]: which engine packs");
        return t;
    }();
    return t;
}

// What shaped granules cannot take, refused before any work (the engine holds a system built
// in code to the same rules): embedding merges spheres, and liquid bridges join spheres.
void requireShapesAllowed(const Recipe& r)
{
    if (!r.shaped()) return;
    if (r.embedding.enabled)
        config::refuseField("", "embedding", "enabled", "true", "false with shaped granules (embedding merges spheres only)");
    for (std::size_t k = 0; k < r.materials.size(); ++k)
        if (r.materials[k].liquidFraction > 0.0)
            config::refuseField("", fmt::format("materials[{}]", k), "liquid_fraction",
                                config::numberText(r.materials[k].liquidFraction),
                                "0 with shaped granules (liquid bridges join spheres only)");
}

Recipe parseRecipeFields(const std::string& tomlText, const std::string& source)
{
    Recipe r;
    r.text = tomlText;
    r.source = source;
    toml::table file;
    try {
        file = toml::parse(tomlText, source);
    } catch (const toml::parse_error& e) {
        throw RecipeError(fmt::format("TOML syntax error at line {}: {}", e.source().begin.line,
                                      e.description()));
    }
    RecipeRoot root;
    rootTable().applyDefaults(root);
    rootTable().read(&file, root, "");
    r.seed = root.seed;
    // In this order: the materials, the pot and the particles give the defaults of what follows.
    readMaterials(root, r);
    readPotAndParticles(root, r);
    readMeshWalls(root, r, source);
    readInteractions(root, r);
    readPour(root, r);
    readRunControls(root, r);
    requireShapesAllowed(r);
    return r;
}

} // namespace

Recipe parseRecipe(const std::string& tomlText, const std::string& source)
{
    try {
        return parseRecipeFields(tomlText, source);
    } catch (const RecipeError& e) {
        throw RecipeError(fmt::format("{}: {}", source, e.what()));
    } catch (const config::ConfigError& e) {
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

std::vector<config::TableDoc> packRecipeDocs()
{
    std::vector<config::TableDoc> docs{{"top level", rootTable().docs()}};
    for (auto part : {materialDocs, potAndParticleDocs, meshWallDocs, interactionDocs, pourDocs, runControlDocs})
        for (auto& d : part()) docs.push_back(std::move(d));
    return docs;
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
    sys.fusedKernel = r.engine.forceLoop != Recipe::Engine::ForceLoop::Generic;
    sys.uniformFastPath = r.engine.forceLoop == Recipe::Engine::ForceLoop::Auto;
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
