// The DEM pack recipe that `sinterbed run` writes from a run recipe and its prepared granules:
// every choice it makes for the pour explained in a comment of the written file.
#include "run_recipe.hpp"

#include "sinterbed/dem/pour/soft_bed_limits.hpp"
#include "sinterbed/dem/recipe_shape.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <variant>

namespace sinterbed::app {
namespace gran = sinterbed::granulation;

namespace {

constexpr double kMm = 1e-3;
// Pour zone bottom above the bed top (pour.follow_gap): with the zone's own height (80 mm)
// and the 1 m/s release speed the granules land at 1.6 m/s at most.
constexpr double kFollowGap = 0.005;

double smallestSizeWithMass(const gran::SizeDistribution& d)
{
    double lo = d.topSize_m();
    for (const auto& c : d.classes())
        if (c.mass_percent > 0) lo = std::min(lo, c.lower_m);
    return lo;
}

// The written pack recipe; fmt fields in braces, TOML inline tables in doubled braces.
constexpr const char* kPackRecipeTemplate = R"(# DEM pack recipe written by `sinterbed run` from {source}
# blend {blend}, material {mat}{cut}, coarse graining {alpha:g};
# Sauter mean {sfull:.4f} mm (blend), {sused:.4f} mm (what is packed).
# Walls and grid: steel (E 200 GPa, in series with the granules: effectively rigid).
# Wall friction {wallMu:g}{wallNote}.
seed = {seed}

[[materials]]
name = "{mat}"
density = {rho}
youngs_modulus = {E}
poisson_ratio = {nu}
{liquid}{shape}
[[materials]]
name = "steel"
density = 7850.0
youngs_modulus = 2.0e11
poisson_ratio = 0.3

{interactions}[pot]
diameter = {D:.9g}
height = {H:.9g}
wall_material = "steel"
grid_material = "steel"
# A lid at the pot's rim, above the pour zone: a fine granule squeezed out of the bed
# (tens of m/s with the full distribution's 1/80 fines) bounces back instead of leaving.
top_plane = true
top_material = "steel"

[particles]
material = "{mat}"
within_class = "{within}"
sieve = [
{sieve}]

[pour]
zone_radius = {zr:.9g}
zone_bottom = {zb:.9g}
zone_top = {zt:.9g}
mass_rate = {rate}
batch_interval = 0.015
initial_velocity = -1.0
# The zone rides {gap:g} mm above the bed top: soft granules land at 1.6 m/s at most.
follow_gap = {gapm:.9g}
target_height = {hbed:.9g}

[settle]
# Settled: mean kinetic energy below 1e-10 J per particle (a 4 mm granule at 2 mm/s) and
# nothing flying (0.5 m/s). A soft adhesive bed keeps a few rattling fines faster than the
# packer's default 1 mm/s long after the bed itself has come to rest.
min_time = {tsettle}
max_time = {tmax}
kinetic_energy_per_particle = 1e-10
max_speed = 0.5
{fastMass}
[time_step]
{timeStep}
[checks]
# Soft granules (E ~ 0.1 MPa): a fine granule under a coarse one is squashed by far more
# than half its radius (10 mm on 0.5 mm alone: 0.2 mm at rest); the spring model allows it.
# Caught in an impact between two coarse granules it is squashed through: two 10 mm
# granules meeting at 1.6 m/s overlap by ~1 mm (v sqrt(m*/k), k = E d / 2), 4 radii of a
# 0.5 mm fine. So the limit is 5 radii when the size ratio exceeds 10; energy creation is
# still caught by the speed check.
max_overlap_ratio = {overlapLimit:g}
{speedLimit}
{embedding}
{engine}[neighbor]
# Verlet skin in smallest diameters: 1.5 mm for the 0.5 mm cut. The list is rebuilt when a
# particle has moved half of it; 0.25 d_min would rebuild it almost every step of the pour.
skin = {skin:.4g}

[output]
vtp = true
# a checkpoint every 0.05 s of simulated time: a killed run continues from it
checkpoint_interval = 0.05
snapshot_interval = {snapshot}
)";

// The recipe lines of the material's adhesion law: its name, its parameters against granules
// and against the steel walls, the liquid the granules carry, and the time step it needs.
struct AdhesionLines {
    std::string law = "none", params, wallParams, liquid;
    std::string timeStep = "# 0.15 of the Rayleigh time (the LIGGGHTS guideline, and the glass-bead protocol) and of\n"
                           "# the linear contact's duration: 6.7 steps per contact.\n"
                           "safety_rayleigh = 0.15\nsafety_contact = 0.15\n";
};

AdhesionLines adhesionLines(const RunRecipe& r, const gran::MaterialSet& m)
{
    AdhesionLines out;
    if (const auto* a = std::get_if<gran::ConstantForceFraction>(&m.adhesion)) {
        out.law = "force-fraction";
        out.params = fmt::format("adhesion_params = {{ force_fraction = {}, distance = {} }}", a->force_fraction, a->range_m);
        out.wallParams = out.params;
    } else if (const auto* l = std::get_if<gran::LinearCohesion>(&m.adhesion)) {
        out.law = "linear-cohesion";
        out.params = fmt::format("adhesion_params = {{ pull_off_force = {}, pull_off_distance = {} }}",
                                     l->pull_off_force_n, l->pull_off_distance_m);
        const gran::LinearCohesion wall = l->againstWall();
        out.wallParams = fmt::format("adhesion_params = {{ pull_off_force = {}, pull_off_distance = {} }}",
                                     wall.pull_off_force_n, wall.pull_off_distance_m);
    } else if (const auto* j = std::get_if<gran::JkrCohesion>(&m.adhesion)) {
        out.law = "jkr-simplified";
        out.params = fmt::format("adhesion_params = {{ cohesion_energy_density = {} }}", j->cohesion_energy_density_j_m3);
        out.wallParams = out.params;
    } else if (const auto* c = std::get_if<gran::CapillaryBridge>(&m.adhesion)) {
        // The DEM carries the liquid on the granules and forms each bridge from it: a fixed bridge
        // volume has nothing to map to, the moisture does.
        if (!m.moisture)
            throw RunRecipeError(fmt::format("{}: material '{}' uses capillary bridges of a fixed volume and declares no "
                                             "moisture; the DEM forms bridges from the granules' free water: give the "
                                             "material moisture_percent and free_water_fraction (granulation/README.md)",
                                             r.source, m.name));
        const double lf = gran::freeLiquidFraction(m);
        if (lf > 0.5)
            throw RunRecipeError(fmt::format("{}: material '{}': moisture_percent = {:g} with free_water_fraction = {:g} puts "
                                             "{:.3g} of the granule volume in free water: allowed at most 0.5 (bridges are "
                                             "pendular; a granule that wet is a slurry)",
                                             r.source, m.name, m.moisture->moisture_percent,
                                             m.moisture->free_water_fraction, lf));
        out.law = "capillary";
        // The same bridges against the steel wall and grid (the sphere-plate law, docs/theory).
        out.params = fmt::format("adhesion_params = {{ surface_tension = {}, contact_angle = {}, bridge_fraction = {} }}",
                                     c->surface_tension_n_m, c->contact_angle_rad, c->bridge_fraction);
        out.wallParams = out.params;
        // Bridges hold the contacts closed under 10-20 weights of a fine granule, where the
        // damped spring (e = 0.1, a damping ratio of 0.6) at 0.15 of its contact time is not
        // stable for a fine with several contacts; at half that step the pour settles as it does
        // at a much finer one (the changelog has the pours).
        out.timeStep = "# half the force-fraction runs' 0.15 of the Rayleigh time and of the contact's duration:\n"
                   "# 13 steps per contact. Capillary bridges hold the contacts closed under forces of\n"
                   "# 10-20 weights of a fine, and the damped spring at 0.15 is not stable there.\n"
                   "safety_rayleigh = 0.075\nsafety_contact = 0.075\n";
        out.liquid = fmt::format("# free water: {:g} % moisture (wet basis), {:g} of it on the surfaces: {:.6g} of the\n"
                             "# granule volume, a film of one thickness on every granule (liquid ~ d^2)\n"
                             "liquid_fraction = {:.9g}\nliquid_split = \"surface\"\n",
                             m.moisture->moisture_percent, m.moisture->free_water_fraction, lf, lf);
    }
    return out;
}

// The [particles] sieve array: each class with mass, as mass fractions.
std::string sieveLines(const PreparedGranules& g)
{
    std::string sieve;
    for (const auto& c : g.distribution.classes()) {
        if (c.mass_percent <= 0) continue;
        sieve += fmt::format("  {{ lower = {:.9g}, upper = {:.9g}, mass_fraction = {:.9g} }},\n", c.lower_m, c.upper_m,
                             c.mass_percent / g.distribution.totalMassPercent());
    }
    return sieve;
}

// The two [[interactions]] tables: granule-granule, and granule against the steel walls.
std::string interactionTables(const RunRecipe& r, const gran::MaterialSet& m, const AdhesionLines& adh, double wallMu)
{
    const std::string rolling = m.rolling_resistance > 0 ? "constant-torque" : "none";
    std::string interactions;
    for (const auto& [pairs, params] : {std::pair{"particle-particle", adh.params}, {"particle-wall", adh.wallParams}}) {
        const bool wall = std::string(pairs) == "particle-wall";
        interactions += fmt::format(R"([[interactions]]
materials = ["{0}", "{1}"]
pairs = "{2}"
normal = "{3}"
tangential = "history"
rolling = "{4}"
adhesion = "{5}"
restitution = {6}
friction = {7}
rolling_friction = {8}
{9}

)",
                                    m.name, wall ? "steel" : m.name, pairs, r.normalLaw, rolling, adh.law, m.restitution,
                                    wall ? wallMu : m.static_friction, m.rolling_resistance, params);
    }
    return interactions;
}

}  // namespace

std::string packRecipeToml(const RunRecipe& r, const PreparedGranules& g)
{
    const gran::MaterialSet& m = g.material;
    const double dmax = g.distribution.topSize_m();
    const double potHeight = r.bedHeight + r.freeboard;
    const double R = 0.5 * r.potDiameter;
    const AdhesionLines adh = adhesionLines(r, m);
    const double wallMu = r.wallFriction.value_or(m.static_friction);
    const std::string sieve = sieveLines(g), interactions = interactionTables(r, m, adh, wallMu);
    const dem::SoftBedLimits limits = dem::softBedLimits(smallestSizeWithMass(g.distribution), dmax);
    return fmt::format(
        kPackRecipeTemplate,
        fmt::arg("source", r.source), fmt::arg("blend", r.blend), fmt::arg("mat", m.name),
        fmt::arg("cut", r.cutSize > 0 ? fmt::format(", truncated below {:g} mm", r.cutSize / kMm) : ", full distribution"),
        fmt::arg("alpha", r.coarseGraining), fmt::arg("sfull", g.sauterFull / kMm), fmt::arg("sused", g.sauterUsed / kMm),
        fmt::arg("wallMu", wallMu), fmt::arg("wallNote", r.wallFriction ? "" : " (not published: the granules' own)"),
        fmt::arg("seed", r.seed), fmt::arg("snapshot", r.snapshotInterval), fmt::arg("within", r.withinClass), fmt::arg("rho", m.density_kg_m3), fmt::arg("E", m.young_modulus_pa),
        fmt::arg("nu", m.poisson_ratio), fmt::arg("liquid", adh.liquid),
        fmt::arg("shape", r.shape.kind == dem::ShapeKind::Sphere
                              ? std::string()
                              : "# the run recipe's [shape]: each granule a rounded solid, its sieve size the\n"
                                "# equal-volume diameter\n[materials.shape]\n" + dem::shapeTableToml(r.shape)), fmt::arg("timeStep", adh.timeStep), fmt::arg("interactions", interactions), fmt::arg("D", r.potDiameter),
        fmt::arg("H", potHeight), fmt::arg("sieve", sieve), fmt::arg("zr", R - 0.6 * dmax),
        fmt::arg("zb", potHeight - r.dropHeight), fmt::arg("zt", potHeight - 0.6 * dmax), fmt::arg("rate", r.pourRate),
        fmt::arg("hbed", r.bedHeight), fmt::arg("gap", 1e3 * kFollowGap), fmt::arg("gapm", kFollowGap), fmt::arg("tsettle", r.settleTime),
        fmt::arg("fastMass", r.settleFastMassFraction > 0
                                 ? fmt::format("# dem.settle_fast_mass_fraction: free fines still falling through the pores\n"
                                               "# (up to this share of the mass) do not hold the settle back\n"
                                               "fast_mass_fraction = {:g}\n", r.settleFastMassFraction)
                                 : std::string()),
        fmt::arg("overlapLimit", limits.maxOverlapRatio),
        fmt::arg("speedLimit", limits.maxSpeed > 0 ? fmt::format("max_speed = {:.1f}\n", limits.maxSpeed) : std::string()),
        fmt::arg("skin", limits.skinFraction), fmt::arg("tmax", std::max(1.0, 4 * r.settleTime)),
        fmt::arg("engine", r.engine == "lammps" ? fmt::format("[engine]\n# dem.engine: the pack runs as a LAMMPS deck (lammps/in.pack beside the bed)\n"
                                                        "kind = \"lammps\"\nranks = {}\n\n", r.ranks)
                                            : std::string()),
        fmt::arg("embedding", r.embedFines && r.shape.kind == dem::ShapeKind::Sphere ? "[embedding]\n"
                                             "# A fine whose centre a granule 4x its size or more has reached joins it (the\n"
                                             "# moist adhering layer; dem/README.md \"Embedded fines\"): a spring E d cannot\n"
                                             "# hold a 0.125 mm fine between two soft 10 mm granules. dem.embed_fines = false\n"
                                             "# turns it off.\n"
                                             "enabled = true\n"
                                             "min_size_ratio = 4.0\n"
                                             "overlap_of_radius = 1.0\n"
                                           : ""));
}

}  // namespace sinterbed::app
