// `sinterbed analyse BED.h5 [--pot-diameter-mm D] [--update]`: the bed analysis
// (bed top, porosity of the whole bed and of its core, radial and axial profiles;
// for shaped granules their sphericity and the order of their axes) of a bed that
// `sinterbed pack` wrote, taken again by this version's
// definitions, beside the report stored in the file. A bed packed before a
// definition changed (the core's margins went from the number mean to d32 on
// 2026-12-21) is thus measured again without packing it again; --update writes
// the new analysis into the file's /report.
#include "sinterbed/dem/bed_analysis.hpp"
#include "sinterbed/dem/io/bed_file.hpp"
#include "sinterbed/dem/recipe.hpp"
#include "sinterbed/dem/shape/shape_statistics.hpp"

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace {

using namespace sinterbed::dem;

struct AnalyseOptions {
    std::string bed;
    double potDiameterMm = 0.0; // 0: the recipe's
    bool update = false;
};

// The pot's diameter from the recipe the bed was packed with (its [pot] table;
// the floor is the plane z = 0 and the axis the z axis in every recipe). readBedFile has
// already refused a stored diameter outside a pack recipe's range (an infinite or 1e300 m
// pot would hold any bed); here it is only absent, or the recipe is.
double recipePotDiameter(const StoredBed& stored, const std::string& bed)
{
    if (stored.potDiameter) return *stored.potDiameter;
    if (stored.recipeText.empty())
        throw std::runtime_error(fmt::format("{}: it stores no recipe (/metadata/recipe) to take the pot's diameter "
                                             "from; give it with --pot-diameter-mm",
                                             bed));
    try {
        (void)toml::parse(stored.recipeText);
    } catch (const toml::parse_error& e) {
        throw std::runtime_error(fmt::format("{}: its stored recipe does not parse ({}); give the pot's diameter with "
                                             "--pot-diameter-mm",
                                             bed, e.description()));
    }
    throw std::runtime_error(fmt::format("{}: its stored recipe gives no pot.diameter; give the pot's diameter with "
                                         "--pot-diameter-mm",
                                         bed));
}

// A shaped bed's sphericity and the order of its granules' axes.
void printShapes(const StoredBed& stored)
{
    const ShapeStatistics s = shapeStatistics(stored);
    fmt::print("shaped granules: sphericity {:.4f} by number, {:.4f} by volume ({:.4f} to {:.4f})\n",
               s.sphericityByNumber, s.sphericityByVolume, s.sphericityMin, s.sphericityMax);
    fmt::print("axis order (S: 0 random, 1 all parallel; P2 to the vertical: 1 all vertical, -0.5 all horizontal):\n");
    auto axis = [&](const char* name, const char* moments, const AxisOrder& a) {
        if (!a.defined) {
            fmt::print("  {:<11} none: no granule's {} two moments of inertia differ\n", name, moments);
            return;
        }
        fmt::print("  {:<11} S {:.3f}, director {:.1f} deg from the vertical, P2 {:+.3f} ({} granules)\n", name,
                   a.nematicOrder, a.directorTiltDeg, a.verticalP2, a.granules);
    };
    axis("long axes", "smallest", s.longAxis);
    axis("short axes", "largest", s.shortAxis);
}

std::string number(double v, double scale, int decimals)
{
    return std::isfinite(v) ? fmt::format("{:.{}f}", v * scale, decimals) : std::string("--");
}

void runAnalyse(const AnalyseOptions& o)
{
    const StoredBed stored = readBedFile(o.bed);
    const double D = o.potDiameterMm > 0.0 ? 1e-3 * o.potDiameterMm : recipePotDiameter(stored, o.bed);
    const double R = 0.5 * D;
    // Centres outside the pot are refused; the bed's reach from the axis is for the
    // warning below about a pot far wider than the bed.
    std::size_t outside = 0;
    double reach = 0.0;
    for (std::size_t i = 0; i < stored.particles.size(); ++i) {
        const double rho = std::hypot(stored.particles.x[i].x(), stored.particles.x[i].y());
        outside += rho > R;
        reach = std::max(reach, rho + stored.particles.radius[i]);
    }
    if (outside > 0)
        throw std::runtime_error(fmt::format("{}: {} of {} particle centres lie outside a pot of diameter {:g} mm "
                                             "(--pot-diameter-mm must be the pot's inner diameter)",
                                             o.bed, outside, stored.particles.size(), 1e3 * D));
    // The bed was checked against its recipe's pot on reading; a diameter given here must hold it too.
    if (o.potDiameterMm > 0.0) checkBedFitsPot(stored.particles, D, stored.potHeight, o.bed);
    const BedReport now = analyseBed(stored.particles, 0.0, 0.0, R, 0.0);
    const BedReport& old = stored.report;
    // A diameter far wider than the bed gives a porosity of mostly empty pot, without any error.
    if (reach < R - now.sauterDiameter)
        fmt::print(stderr,
                   "warning: no particle comes within one d32 ({:.3g} mm) of the wall of a {:g} mm pot (the bed "
                   "reaches {:.4g} mm from the axis): is {:g} mm the pot's inner diameter?\n",
                   1e3 * now.sauterDiameter, 1e3 * D, 1e3 * reach, 1e3 * D);
    fmt::print("sinterbed analyse: {} ({} particles, packed by sinterbed {}), pot diameter {:g} mm{}\n", o.bed,
               now.particles, stored.codeVersion, 1e3 * D, o.potDiameterMm > 0.0 ? "" : " (its recipe's)");
    fmt::print("{:<40} {:>10} {:>10}\n", "", "stored", "now");
    auto row = [](const char* what, double a, double b, double scale, int dec) {
        fmt::print("{:<40} {:>10} {:>10}\n", what, number(a, scale, dec), number(b, scale, dec));
    };
    row("bed height (mm)", old.bedHeight, now.bedHeight, 1e3, 2);
    row("number-mean diameter (mm)", old.meanDiameter, now.meanDiameter, 1e3, 3);
    row("Sauter mean d32 (mm)", old.sauterDiameter, now.sauterDiameter, 1e3, 3);
    row("porosity (whole bed)", old.porosityOverall, now.porosityOverall, 1.0, 4);
    row("porosity (core)", old.porosityCore, now.porosityCore, 1.0, 4);
    // 0: the profile has no local minimum
    auto minimum = [](double v) { return v > 0.0 ? v : NAN; };
    row("radial first minimum from the wall (mm)", minimum(old.firstMinimumFromWall),
        minimum(now.firstMinimumFromWall), 1e3, 2);
    if (std::isnan(old.porosityOverall))
        fmt::print("(the file's stored report is missing or unreadable: --update writes a new one)\n");
    else if (std::isnan(old.sauterDiameter))
        fmt::print("(the stored report predates d32: its core margins and profile lengths were number-mean "
                   "diameters)\n");
    if (std::isnan(now.porosityCore))
        fmt::print("(a pot at most 2 d32 wide has no core: its core porosity is NaN)\n");
    if (!stored.orientation.empty()) printShapes(stored);
    fmt::print("radial porosity profile now (distance from wall / d32, porosity):\n");
    for (std::size_t k = 0; k < now.radial.size(); k += 5)
        fmt::print("  {:.2f} {:.4f}\n", now.radial[k].position / now.sauterDiameter, now.radial[k].porosity);
    if (o.update) {
        updateBedReport(o.bed, now);
        fmt::print("{}: /report now holds this analysis (reanalysed_by = this version)\n", o.bed);
    } else {
        fmt::print("{} unchanged (--update writes this analysis into its /report)\n", o.bed);
    }
}

} // namespace

void addAnalyseCommand(CLI::App& app)
{
    auto o = std::make_shared<AnalyseOptions>();
    CLI::App* cmd =
        app.add_subcommand("analyse", "porosities, bed top and profiles of a packed bed (bed.h5), taken again");
    cmd->alias("analyze");
    cmd->add_option("BED", o->bed, "bed file written by sinterbed pack (OUT/bed.h5)")->required()->check(CLI::ExistingFile);
    cmd->add_option("--pot-diameter-mm", o->potDiameterMm,
                    "the pot's inner diameter (default: the [pot] diameter of the recipe stored in the bed file)")
        ->check(CLI::Validator(
            [](std::string& v) {
                double d = 0.0;
                try {
                    d = std::stod(v);
                } catch (const std::exception&) {
                    d = NAN;
                }
                // the range of a pack recipe's [pot] diameter, in mm
                const double lo = 1e3 * kMinPotDiameter, hi = 1e3 * kMaxPotDiameter;
                return std::isfinite(d) && d >= lo && d <= hi
                           ? std::string()
                           : fmt::format("--pot-diameter-mm = {}: must be a positive, finite diameter in [{:g}, {:g}] "
                                         "mm",
                                         v, lo, hi);
            },
            "MM in [1, 10000]"));
    cmd->add_flag("--update", o->update, "write the new analysis into the bed file's /report");
    cmd->callback([o] { runAnalyse(*o); });
}
