#include "run_inputs.hpp"

#include <fmt/format.h>

#include <cmath>
#include <variant>

namespace sinterbed::app {
namespace gran = sinterbed::granulation;

nlohmann::json runLaws(const RunRecipe& r, const PreparedGranules& g)
{
    // The same choices packRecipeToml and `sinterbed flow` make, named as they name them.
    return {{"normal", r.normalLaw},
            {"tangential", "history"},
            {"rolling", g.material.rolling_resistance > 0 ? "constant-torque" : "none"},
            {"adhesion", std::string(gran::adhesionLawName(g.material.adhesion))},
            {"drag", r.drag.empty() ? "Gidaspow" : r.drag},
            {"ergun_preset", r.ergunPreset}};
}

nlohmann::json runSetup(const RunRecipe& r)
{
    return {{"pot_diameter_m", r.potDiameter},
            {"fill_height_m", r.bedHeight},
            {"cut_m", r.cutSize},
            {"coarse_graining", r.coarseGraining},
            {"within_class", r.withinClass},
            {"embed_fines", r.embedFines},
            {"drive", r.suction ? "suction" : "velocity"},
            // null: the pot's gradient over the bed (1000 mm H2O x its height / 535 mm)
            {"suction_pa", r.suction && r.suctionPa ? nlohmann::json(*r.suctionPa) : nlohmann::json()}};
}

nlohmann::json blendInputs(const PreparedGranules& g)
{
    const gran::MaterialSet& m = g.material;
    nlohmann::json adhesion = {{"law", std::string(gran::adhesionLawName(m.adhesion))}};
    if (const auto* a = std::get_if<gran::ConstantForceFraction>(&m.adhesion)) {
        adhesion["force_fraction"] = a->force_fraction;
        adhesion["range_m"] = a->range_m;
    } else if (const auto* l = std::get_if<gran::LinearCohesion>(&m.adhesion)) {
        adhesion["pull_off_force_n"] = l->pull_off_force_n;
        adhesion["pull_off_distance_m"] = l->pull_off_distance_m;
    } else if (const auto* j = std::get_if<gran::JkrCohesion>(&m.adhesion)) {
        adhesion["cohesion_energy_density_j_m3"] = j->cohesion_energy_density_j_m3;
    } else if (const auto* c = std::get_if<gran::CapillaryBridge>(&m.adhesion)) {
        adhesion["surface_tension_n_m"] = c->surface_tension_n_m;
        adhesion["bridge_volume_m3"] = c->bridge_volume_m3;
        adhesion["contact_angle_rad"] = c->contact_angle_rad;
    }
    nlohmann::json sieve = nlohmann::json::array();
    for (const auto& c : g.distribution.classes())
        if (c.mass_percent > 0)
            sieve.push_back({{"lower_m", c.lower_m}, {"upper_m", c.upper_m},
                             {"mass_fraction", c.mass_percent / g.distribution.totalMassPercent()}});
    return {{"material",
             {{"name", m.name},
              {"density_kg_m3", m.density_kg_m3},
              {"young_modulus_pa", m.young_modulus_pa},
              {"poisson_ratio", m.poisson_ratio},
              {"static_friction", m.static_friction},
              {"rolling_resistance", m.rolling_resistance},
              {"restitution", m.restitution},
              {"adhesion", adhesion},
              {"moisture_percent", m.moisture ? nlohmann::json(m.moisture->moisture_percent) : nlohmann::json()},
              {"free_water_fraction", m.moisture ? nlohmann::json(m.moisture->free_water_fraction) : nlohmann::json()}}},
            {"sieve_classes", sieve},
            {"sauter_mean_blend_m", g.sauterFull},
            {"sauter_mean_packed_m", g.sauterUsed}};
}

namespace {

std::string shown(const nlohmann::json& v) { return v.is_null() ? "missing" : v.dump(); }

bool same(const nlohmann::json& a, const nlohmann::json& b)
{
    if (a.is_number() && b.is_number()) {
        const double x = a.get<double>(), y = b.get<double>();
        return std::abs(x - y) <= 1e-9 * std::max(std::abs(x), std::abs(y));
    }
    return a == b;
}

}  // namespace

std::string firstMismatch(const nlohmann::json& expected, const nlohmann::json& actual)
{
    for (const auto& [key, want] : expected.items()) {
        const nlohmann::json have = actual.contains(key) ? actual.at(key) : nlohmann::json();
        if (!same(want, have)) return fmt::format("{}: {} here, {} in the calibration", key, shown(have), shown(want));
    }
    return {};
}

}  // namespace sinterbed::app
