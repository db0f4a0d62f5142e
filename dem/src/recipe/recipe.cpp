#include "sinterbed/dem/recipe.hpp"

#include "sinterbed/dem/shape/rounded_shapes.hpp"
#include "sinterbed/dem/time_step.hpp"
#include "sinterbed/granulation/message_text.hpp"
#include "recipe_section.hpp"

#include <fmt/core.h>
#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

namespace sinterbed::dem {
namespace {

using namespace recipe_detail;

std::size_t materialIndex(const Recipe& r, Section& s, const std::string& key, std::optional<std::string> fallback)
{
    std::vector<std::string> names;
    for (const auto& m : r.materials) names.push_back(m.name);
    const std::string name = s.text(key, names, fallback);
    return std::find(names.begin(), names.end(), name) - names.begin();
}

// A pour ends when one of its targets is reached, so one that no target can end never ends:
// the pot cannot hold the count or the mass (even as solid without pores), or the mass rate
// needs longer than kMaxSimulatedTime to deliver it. A target height (below the zone) can
// always be reached, and its mass is not known before the pour.
void requireReachablePour(const Recipe& r, double dmin)
{
    const PourSpec& P = r.pour;
    if (P.targetHeight > 0) return;
    const double density = r.materials[r.particleMaterial].density;
    const double potVolume = M_PI * 0.25 * r.potDiameter * r.potDiameter * r.potHeight;
    const double smallestMass = density * M_PI / 6 * dmin * dmin * dmin;
    // The least mass each target needs, and whether the pot can hold it.
    const double countMass = P.targetCount > 0 ? static_cast<double>(P.targetCount) * smallestMass : kInf;
    const double massMass = P.targetMass > 0 ? P.targetMass : kInf;
    const bool countFits = countMass <= density * potVolume, massFits = massMass <= density * potVolume;
    if (!countFits && !massFits) {
        std::string what;
        if (P.targetCount > 0)
            what = fmt::format("pour.target_count = {}: {} particles of at least {:g} mm hold {:.4g} m3 of solid",
                               P.targetCount, P.targetCount, 1e3 * dmin, countMass / density);
        if (P.targetMass > 0)
            what += fmt::format("{}pour.target_mass = {:g} kg: {:.4g} m3 of solid", what.empty() ? "" : "; ",
                                P.targetMass, P.targetMass / density);
        throw RecipeError(fmt::format("{}, more than the whole pot holds ({:.4g} m3, {:g} m wide and {:g} m tall, "
                                      "with no pores at all): the pour would never reach its target",
                                      what, potVolume, r.potDiameter, r.potHeight));
    }
    const double leastMass = std::min(countMass, massMass);
    if (leastMass / P.massRate > kMaxSimulatedTime)
        throw RecipeError(fmt::format("pour.mass_rate = {:g} kg/s: the pour's target ({:.4g} kg at the least) would take "
                                      "{:.4g} s of simulated time to pour, more than {:g} s: raise the mass rate",
                                      P.massRate, leastMass, leastMass / P.massRate, kMaxSimulatedTime));
}

// [materials.shape]: the granules' shape (rounded_solid.hpp); spheres when absent.
ShapeSpec readShape(Section s, const std::string& path)
{
    ShapeSpec spec;
    spec.path = path;
    if (!s.present()) return spec;
    spec.kind = parseShapeKind(s.text("kind", {"sphere", "polyhedron", "platonic", "polygon", "vertices"}, "sphere"),
                               spec.path);
    if (spec.kind != ShapeKind::Sphere) spec.rounding = s.number("rounding", 0.0, 1e3, 0.2);
    switch (spec.kind) {
    case ShapeKind::Polyhedron:
        spec.corners = static_cast<int>(s.integer("corners", 0, 1000, std::nullopt));
        spec.elongation = s.number("elongation", -1e3, 1e3, 1.0);
        spec.flatness = s.number("flatness", -1e3, 1e3, 1.0);
        spec.seed = s.integer("seed", 0, std::numeric_limits<std::int64_t>::max(), 1);
        break;
    case ShapeKind::Platonic: spec.platonic = s.text("solid", {}, std::nullopt); break;
    case ShapeKind::Polygon:
        spec.corners = static_cast<int>(s.integer("corners", 0, 1000, std::nullopt));
        spec.thickness = s.number("thickness", -1e3, 1e3, 0.5);
        break;
    case ShapeKind::Vertices: {
        const toml::array* a = s.array("vertices");
        if (!a) throw RecipeError(fmt::format("{}.vertices is missing: required, an array of [x, y, z] points", spec.path));
        for (std::size_t k = 0; k < a->size(); ++k) {
            const toml::array* q = (*a)[k].as_array();
            Vec3 v;
            bool ok = q && q->size() == 3;
            for (std::size_t c = 0; ok && c < 3; ++c) {
                if (auto d = (*q)[c].as_floating_point()) v[c] = d->get();
                else if (auto i = (*q)[c].as_integer()) v[c] = static_cast<double>(i->get());
                else ok = false;
            }
            if (!ok) throw RecipeError(fmt::format("{}.vertices[{}]: must be a point [x, y, z] of three numbers", spec.path, k));
            spec.points.push_back(v);
        }
        break;
    }
    case ShapeKind::Sphere: break;
    }
    s.finish();
    (void)makeRoundedSolid(spec); // the hull too: a flat set of points is refused here, before any work
    return spec;
}

// [[materials]]: each material's name (unique), density, stiffness and liquid.
void readMaterials(Section& top, Recipe& r)
{
    const toml::array* mats = top.array("materials");
    if (!mats || mats->empty()) throw RecipeError("materials is missing: required, an array of tables [[materials]]");
    std::set<std::string> seen;
    for (std::size_t k = 0; k < mats->size(); ++k) {
        const std::string path = fmt::format("materials[{}]", k);
        if (!(*mats)[k].as_table()) throw RecipeError(fmt::format("{}: must be a table", path));
        Section s((*mats)[k].as_table(), path);
        Material m;
        m.name = s.text("name", {}, std::nullopt);
        if (m.name.empty() || seen.count(m.name))
            throw RecipeError(fmt::format("{}.name = {}: must be a non-empty name not used before", path, quotedText(m.name)));
        seen.insert(m.name);
        // required: a default (glass, 2500) would silently give a sinter granule the wrong mass
        m.density = s.number("density", 1.0, 30000.0, std::nullopt, "kg/m3");
        m.youngsModulus = s.number("youngs_modulus", 1e3, 1e13, std::nullopt, "Pa");
        m.poissonRatio = s.number("poisson_ratio", 0.0, 0.499, 0.25);
        m.liquidFraction = s.number("liquid_fraction", 0.0, 0.5, 0.0,
                                    "(free liquid volume / particle volume, over all the material's particles)");
        // The film of the surface split needs the size distribution: set below, after [particles].
        m.liquidSplit = s.text("liquid_split", {"surface", "mass"}, "surface") == "mass" ? LiquidSplit::Mass
                                                                                          : LiquidSplit::Surface;
        r.shapes.push_back(readShape(s.sub("shape", false), path + ".shape"));
        s.finish();
        r.materials.push_back(m);
    }
}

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

// [[walls]]: STL meshes, resolved beside the recipe file.
void readMeshWalls(Section& top, Recipe& r, const std::string& source)
{
    if (const toml::array* ws = top.array("walls")) {
        const std::filesystem::path sourcePath(source);
        const std::filesystem::path base =
            std::filesystem::is_regular_file(sourcePath) ? sourcePath.parent_path() : std::filesystem::path();
        const double R = 0.5 * r.potDiameter;
        for (std::size_t k = 0; k < ws->size(); ++k) {
            const std::string path = fmt::format("walls[{}]", k);
            if (!(*ws)[k].as_table()) throw RecipeError(fmt::format("{}: must be a table", path));
            Section s((*ws)[k].as_table(), path);
            Recipe::MeshWallEntry e;
            e.file = s.text("file", {}, std::nullopt);
            if (e.file.empty()) throw RecipeError(fmt::format("{}.file = \"\": must name an STL file", path));
            const std::string shownFile = quotedText(e.file);
            const std::filesystem::path f(e.file);
            e.resolved = (f.is_absolute() || base.empty() ? f : base / f).string();
            e.material = materialIndex(r, s, "material", r.materials[0].name);
            e.scale = s.number("scale", 1e-9, 1e3, 1.0, "m per STL unit (1e-3 for a file in mm)");
            const std::string sides = s.text("sides", {"both", "normal-side"}, "both");
            e.sides = sides == "both" ? MeshWall::Sides::Both : MeshWall::Sides::NormalSide;
            s.finish();
            try {
                e.mesh = std::make_shared<const StlMesh>(readStl(e.resolved, e.scale));
            } catch (const DemError& err) {
                // The reader names the path it opened: shown escaped and cut, as the value is.
                std::string why = err.what();
                const std::string shownPath = messageText(e.resolved);
                for (auto at = why.find(e.resolved); at != std::string::npos;
                     at = why.find(e.resolved, at + shownPath.size()))
                    why.replace(at, e.resolved.size(), shownPath);
                throw RecipeError(fmt::format("{}.file = {}: {}", path, shownFile, why));
            }
            // A file in mm read as metres (or the reverse) lies far outside the pot: say so.
            if (!anyFacetMeetsBox(e.mesh->facets, Vec3(-R, -R, 0.0), Vec3(R, R, r.potHeight))) {
                Vec3 lo, hi;
                facetBox(e.mesh->facets, lo, hi);
                throw RecipeError(fmt::format(
                    "{}.file = {}: no facet lies inside the pot (x, y in [{:g}, {:g}] m, z in [0, {:g}] m); the "
                    "mesh spans [{:.4g}, {:.4g}, {:.4g}] to [{:.4g}, {:.4g}, {:.4g}] m at {}.scale = {:g} (1e-3 for a file in mm)",
                    path, shownFile, -R, R, r.potHeight, lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z(), path, e.scale));
            }
            r.meshWalls.push_back(std::move(e));
        }
    }
}

// [[interactions]]: the contact model of each material pair and kind.
void readInteractions(Section& top, Recipe& r)
{
    const double dmax = r.sampler()->maxDiameter();
    const toml::array* its = top.array("interactions");
    if (!its || its->empty()) throw RecipeError("interactions is missing: required, an array of tables [[interactions]]");
    registerBuiltinLaws();
    for (std::size_t k = 0; k < its->size(); ++k) {
        const std::string path = fmt::format("interactions[{}]", k);
        if (!(*its)[k].as_table()) throw RecipeError(fmt::format("{}: must be a table", path));
        Section s((*its)[k].as_table(), path);
        const toml::array* pair = s.array("materials");
        std::vector<std::string> names;
        for (const auto& m : r.materials) names.push_back(m.name);
        if (!pair || pair->size() != 2 || !(*pair)[0].as_string() || !(*pair)[1].as_string())
            throw RecipeError(fmt::format("{}.materials: must be two material names, e.g. [\"glass\", \"glass\"]", path));
        std::size_t ab[2];
        for (int q = 0; q < 2; ++q) {
            const std::string nm = (*pair)[q].as_string()->get();
            auto it = std::find(names.begin(), names.end(), nm);
            if (it == names.end())
                throw RecipeError(fmt::format("{}.materials[{}] = {}: must be one of {}", path, q, quotedText(nm),
                                              quotedList(names)));
            ab[q] = it - names.begin();
        }
        const std::string kinds = s.text("pairs", {"particle-particle", "particle-wall", "both"}, "both");
        InteractionSpec spec;
        spec.props.youngsEff = effectiveYoungs(r.materials[ab[0]], r.materials[ab[1]]);
        spec.props.shearEff = effectiveShear(r.materials[ab[0]], r.materials[ab[1]]);
        spec.props.youngsSeries =
            1.0 / (1.0 / r.materials[ab[0]].youngsModulus + 1.0 / r.materials[ab[1]].youngsModulus);
        spec.props.restitution = s.number("restitution", 0.0, 1.0, std::nullopt);
        spec.props.friction = s.number("friction", 0.0, 10.0, std::nullopt);
        spec.props.rollingFriction = s.number("rolling_friction", 0.0, 10.0, 0.0);
        spec.normal = {s.text("normal", LawRegistry<NormalLaw>::instance().names(), "hertz"), s.params("normal_params")};
        spec.tangential = {s.text("tangential", LawRegistry<TangentialLaw>::instance().names(), "history"),
                           s.params("tangential_params")};
        spec.rolling = {s.text("rolling", LawRegistry<RollingLaw>::instance().names(), "none"), s.params("rolling_params")};
        spec.adhesion = {s.text("adhesion", LawRegistry<AdhesionLaw>::instance().names(), "none"),
                         s.params("adhesion_params")};
        if (spec.adhesion.name == "capillary" && !spec.adhesion.params.has("max_bridge_volume")) {
            // Largest bridge: two of the wettest, largest particles at the formation fraction
            // (its rupture distance is the law's reach, which the neighbour lists must cover).
            double most = 0; // free liquid of the largest particle, m3
            for (std::size_t q : ab) {
                const Material& m = r.materials[q];
                most = std::max(most, m.liquidSplit == LiquidSplit::Surface ? m.liquidFilm * M_PI * dmax * dmax
                                                                             : m.liquidFraction * M_PI / 6 * dmax * dmax * dmax);
            }
            const double frac = spec.adhesion.params.has("bridge_fraction") ? 0.5 : 0.1;
            spec.adhesion.params.set("max_bridge_volume", std::max(1e-30, 2 * frac * most));
        }
        s.finish();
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
}

// [pour]: the insertion zone, the rate and the targets that end it.
void readPour(Section& top, Recipe& r)
{
    const double dmax = r.sampler()->maxDiameter(), dmin = r.sampler()->minDiameter();
    Section pour = top.sub("pour", true);
    PourSpec& P = r.pour;
    P.material = static_cast<std::uint16_t>(r.particleMaterial);
    const double R = 0.5 * r.potDiameter;
    P.zoneRadius = pour.number("zone_radius", 0.5 * dmax, R, R - 0.6 * dmax, "m");
    P.zoneTop = pour.number("zone_top", dmax, r.potHeight, r.potHeight - 0.6 * dmax, "m");
    P.zoneBottom = pour.number("zone_bottom", 0.0, P.zoneTop - dmax, std::max(0.0, r.potHeight - 0.04), "m (<= zone_top - largest diameter)");
    P.massRate = pour.number("mass_rate", 1e-12, 1e6, std::nullopt, "kg/s");
    P.batchInterval = pour.number("batch_interval", 1e-6, 100.0, 0.035, "s");
    P.initialVelocity = Vec3(0, 0, pour.number("initial_velocity", -100.0, 0.0, -1.0, "m/s (vertical, <= 0)"));
    P.maxAttempts = static_cast<int>(pour.integer("max_attempts", 1, 1000000, 200));
    P.targetCount = pour.integer("target_count", 1, 100000000, 0);
    P.targetMass = pour.number("target_mass", 1e-12, 1e6, 0.0, "kg");
    P.targetHeight = pour.number("target_height", 1e-4, P.zoneBottom, 0.0, "m (below zone_bottom)");
    P.followGap = pour.number("follow_gap", 0.0, P.zoneBottom, 0.0, "m (0 = fixed zone)");
    if (P.followGap > 0 && std::abs(P.initialVelocity.z()) < 0.7)
        throw RecipeError(fmt::format("pour.initial_velocity = {:g}: with pour.follow_gap the particles must leave the "
                                      "zone at 0.7 m/s or faster (<= -0.7) so that none is taken for the bed top",
                                      P.initialVelocity.z()));
    if (P.targetCount == 0 && P.targetMass == 0 && P.targetHeight == 0)
        throw RecipeError("pour: give at least one of pour.target_count, pour.target_mass (kg), pour.target_height (m)");
    pour.finish();
    requireReachablePour(r, dmin);
}

// [settle], [time_step], [neighbor], [output], [embedding] and [checks].
void readRunControls(Section& top, Recipe& r)
{
    Section settle = top.sub("settle", false);
    SettleSpec& S = r.settle;
    S.minTime = settle.number("min_time", 0.0, kMaxSimulatedTime, 0.0, "s");
    S.maxTime = settle.number("max_time", S.minTime, kMaxSimulatedTime, std::max(S.minTime, 2.0), "s (>= min_time)");
    S.kineticEnergyPerParticle = settle.number("kinetic_energy_per_particle", 0.0, 1.0, 1e-9, "J");
    S.maxSpeed = settle.number("max_speed", 0.0, 100.0, 1e-3, "m/s");
    S.fastMassFraction = settle.number("fast_mass_fraction", 0.0, 0.01, 0.0,
                                       "(share of the bed's mass allowed at or above max_speed)");
    S.checkInterval = settle.number("check_interval", 1e-6, 100.0, 0.01, "s");
    settle.finish();

    Section ts = top.sub("time_step", false);
    r.safetyRayleigh = ts.number("safety_rayleigh", 1e-3, 1.0, 0.15);
    r.safetyContact = ts.number("safety_contact", 1e-3, 1.0, 0.1);
    r.fixedTimeStep = ts.zeroOrNumber("fixed", kMinFixedTimeStep, 1.0, "s (0 = from the criteria)");
    r.impactSpeed = ts.number("impact_speed", 0.0, 1000.0, std::sqrt(2 * 9.81 * r.potHeight) - r.pour.initialVelocity.z(), "m/s");
    ts.finish();

    Section nb = top.sub("neighbor", false);
    r.skinFraction = nb.number("skin", 0.01, 10.0, 0.25, "(fraction of the smallest diameter)");
    nb.finish();

    Section out = top.sub("output", false);
    r.checkpointInterval =
        out.zeroOrNumber("checkpoint_interval", kMinOutputInterval, kMaxSimulatedTime, "s of simulated time (0 = end only)");
    r.writeVtp = out.boolean("vtp", true);
    r.snapshotInterval = out.zeroOrNumber("snapshot_interval", kMinOutputInterval, kMaxSimulatedTime,
                                          "s of simulated time between particle snapshots in pour/ (0 = none)");
    out.finish();

    Section emb = top.sub("embedding", false);
    r.embedding.enabled = emb.boolean("enabled", false);
    r.embedding.minSizeRatio = emb.number("min_size_ratio", 1.5, 1e3, 4.0, "(host radius / fine radius)");
    r.embedding.overlapOfRadius = emb.number("overlap_of_radius", 0.1, 2.0, 1.0, "(overlap / fine radius)");
    emb.finish();

    Section chk = top.sub("checks", false);
    r.maxOverlapRatio = chk.number("max_overlap_ratio", 1e-3, 10.0, 0.3, "(overlap / smaller radius)");
    r.maxSpeed = chk.number("max_speed", 0.0, 1e4, 0.0, "m/s (0 = automatic)");
    chk.finish();

    Section eng = top.sub("engine", false);
    r.engine.kind = eng.text("kind", {"sinterbed", "lammps"}, std::string("sinterbed"));
    r.engine.ranks = static_cast<int>(eng.integer("ranks", 1, 4096, 1));
    eng.finish();
    if (r.engine.kind == "sinterbed" && r.engine.ranks != 1)
        throw RecipeError(fmt::format("engine.ranks = {}: MPI ranks are for engine.kind = \"lammps\"; this engine "
                                      "runs on threads (sinterbed pack --threads N)",
                                      r.engine.ranks));
    if (r.embedding.enabled && r.embedding.overlapOfRadius >= r.maxOverlapRatio)
        throw RecipeError(fmt::format("embedding.overlap_of_radius = {}: must be below checks.max_overlap_ratio = {} "
                                      "(the overlap check would stop the run before a fine is embedded)",
                                      r.embedding.overlapOfRadius, r.maxOverlapRatio));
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
