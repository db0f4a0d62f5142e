#include "run_recipe.hpp"

#include "sinterbed/granulation/blend_file.hpp"
#include "sinterbed/granulation/coarse_graining.hpp"
#include "sinterbed/granulation/log_uniform_law.hpp"
#include "sinterbed/granulation/material_file.hpp"
#include "sinterbed/granulation/number_log_uniform_law.hpp"
#include "sinterbed/granulation/sauter_mean.hpp"
#include "sinterbed/granulation/truncation.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <variant>

namespace sinterbed::app {
namespace gran = sinterbed::granulation;

namespace {

constexpr double kMm = 1e-3;

// (a name too long for the file system is no file, not a filesystem_error)
bool isRegularFile(const std::filesystem::path& p)
{
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec);
}

// The file a recipe's blend or material names, or nothing when it is a name in the data folder.
// A relative path is read beside the recipe, as a pack recipe's STL walls are, so that a recipe
// and its files move together; one that only exists from the working folder is still taken.
std::optional<std::filesystem::path> besideRecipe(const std::string& file, const std::string& recipe)
{
    const std::filesystem::path p(file);
    const std::filesystem::path beside = std::filesystem::path(recipe).parent_path() / p;
    if (p.is_absolute()) return p;
    if (isRegularFile(beside)) return beside;
    if (isRegularFile(p)) return p;
    if (file.find('/') != std::string::npos) return beside;  // "cannot open" names where it was looked for
    return std::nullopt;
}

}  // namespace

PreparedGranules prepareGranules(const RunRecipe& r)
{
    const auto blendFile = besideRecipe(r.blend, r.source), materialFile = besideRecipe(r.material, r.source);
    const gran::SieveTable table = blendFile ? gran::loadBlendFile(*blendFile) : gran::loadBlendByName(r.blend);
    gran::MaterialSet m = materialFile ? gran::loadMaterialFile(*materialFile) : gran::loadMaterialByName(r.material);
    if (r.youngModulus) m.young_modulus_pa = *r.youngModulus;
    if (r.rollingFriction) m.rolling_resistance = *r.rollingFriction;
    if (r.adhesion == "capillary") {
        // The bridges' water is the moisture's free share: a material without moisture has none.
        if (!m.moisture)
            throw RunRecipeError(fmt::format("{}: dem.adhesion = \"capillary\": material '{}' declares no moisture "
                                             "(material.moisture_percent and free_water_fraction), which the "
                                             "bridges' water comes from",
                                             r.source, m.name));
        if (!std::holds_alternative<gran::CapillaryBridge>(m.adhesion))
            m.adhesion = gran::CapillaryBridge{gran::kWaterSurfaceTension_n_m, 0.0, 0.0};
        if (r.forceFraction || r.adhesionRange)
            throw RunRecipeError(fmt::format("{}: dem.force_fraction / dem.adhesion_range_mm are for a force-fraction "
                                             "adhesion, not with dem.adhesion = \"capillary\"",
                                             r.source));
    } else if (r.adhesion == "none") {
        if (r.forceFraction || r.adhesionRange)
            throw RunRecipeError(fmt::format("{}: dem.force_fraction / dem.adhesion_range_mm are for a force-fraction "
                                             "adhesion, not with dem.adhesion = \"none\"",
                                             r.source));
        m.adhesion = gran::NoAdhesion{};
    } else if (r.adhesion == "force-fraction" && !std::holds_alternative<gran::ConstantForceFraction>(m.adhesion)) {
        if (!r.forceFraction || !r.adhesionRange)
            throw RunRecipeError(fmt::format("{}: dem.adhesion = \"force-fraction\": material '{}' has '{}', so "
                                             "dem.force_fraction and dem.adhesion_range_mm must give the law's values",
                                             r.source, m.name, gran::adhesionLawName(m.adhesion)));
        m.adhesion = gran::ConstantForceFraction{*r.forceFraction, *r.adhesionRange};
    }
    if (r.forceFraction || r.adhesionRange) {
        auto* ff = std::get_if<gran::ConstantForceFraction>(&m.adhesion);
        if (!ff)
            throw RunRecipeError(fmt::format("{}: dem.force_fraction / dem.adhesion_range_mm need a material with the "
                                             "constant_force_fraction adhesion law; material '{}' has '{}'",
                                             r.source, m.name, gran::adhesionLawName(m.adhesion)));
        if (r.forceFraction) ff->force_fraction = *r.forceFraction;
        if (r.adhesionRange) ff->range_m = *r.adhesionRange;
    }

    const gran::SizeDistribution full = gran::SizeDistribution::fromSieveTable(table);
    // A cut that is not a sieve aperture (the study's 0.5 mm is one) falls inside a class and
    // splits its mass; the split must follow the law the DEM then samples the class with, or the
    // kept part holds a different mass than the particles the DEM draws for it.
    std::unique_ptr<gran::WithinClassSizeLaw> law;
    if (r.withinClass == "number-log-uniform")
        law = std::make_unique<gran::NumberLogUniformLaw>();
    else if (r.withinClass == "mass-log-uniform")
        law = std::make_unique<gran::LogUniformLaw>();
    else
        throw RunRecipeError(fmt::format("{}: granulation.within_class = \"{}\": allowed \"number-log-uniform\", "
                                         "\"mass-log-uniform\"",
                                         r.source, r.withinClass));
    gran::SizeDistribution used = full;
    if (r.cutSize > 0) {
        if (r.cutSize <= full.bottomSize_m() || r.cutSize >= full.topSize_m())
            throw RunRecipeError(fmt::format("{}: granulation.cut_mm = {:g}: allowed 0 (no cut) or {:g} .. {:g} mm (inside "
                                             "the blend's sizes)",
                                             r.source, r.cutSize / kMm, full.bottomSize_m() / kMm, full.topSize_m() / kMm));
        used = gran::truncateBelow(full, r.cutSize, *law);
    }
    if (r.coarseGraining != 1.0) {
        used = gran::coarseGrain(used, r.coarseGraining);
        m = gran::coarseGrain(m, r.coarseGraining);
    }
    const double dmax = used.topSize_m();
    if (dmax >= r.potDiameter)
        throw RunRecipeError(fmt::format("{}: the largest particle ({:g} mm) does not fit the pot (pot.diameter_mm = {:g})",
                                         r.source, dmax / kMm, r.potDiameter / kMm));
    if (dmax >= r.bedHeight)
        throw RunRecipeError(fmt::format("{}: pot.bed_height_mm = {:g} is below the largest particle ({:g} mm)", r.source,
                                         r.bedHeight / kMm, dmax / kMm));
    PreparedGranules out{m, used, 0, 0};
    out.sauterFull = gran::sauterMeanByClassMeans(full).diameter_m;
    out.sauterUsed = gran::sauterMeanByClassMeans(used).diameter_m;
    return out;
}

}  // namespace sinterbed::app
