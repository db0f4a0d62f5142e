// `sinterbed granulate`: a blend's sieve table, its Sauter means (full and truncated), number
// fractions, and seeded particle diameters for the packer.
//
//   sinterbed granulate BLEND [--cut-mm 0.5] [--alpha 1] [--count N | --mass KG] [--seed S]
//                             [-o diameters.csv] [--material NAME|FILE] [--law log-uniform]
//                             [--class-mean arithmetic] [--similarity bulk-stress]
//
// BLEND is a blend file path or a name in granulation/blends/, and --material a material file
// path or a name in granulation/materials/. Millimetres here, metres inside.
// Bad input throws sinterbed::granulation::InputError (a std::invalid_argument) naming the field;
// main() reports it.

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "commands.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sinterbed/granulation/blend_file.hpp"
#include "sinterbed/granulation/class_mean.hpp"
#include "sinterbed/granulation/coarse_graining.hpp"
#include "sinterbed/granulation/diameter_sampler.hpp"
#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/granulation/material_file.hpp"
#include "sinterbed/config/message_text.hpp"
#include "sinterbed/granulation/number_fractions.hpp"
#include "sinterbed/granulation/sauter_mean.hpp"
#include "sinterbed/granulation/size_distribution.hpp"
#include "sinterbed/granulation/size_law_selection.hpp"
#include "sinterbed/granulation/truncation.hpp"

namespace {

namespace gran = sinterbed::granulation;

constexpr double kMm = 1e-3;
constexpr double kPi = 3.14159265358979323846;

struct GranulateOptions {
  std::string blend;
  double cut_mm = 0.5;
  double alpha = 1.0;
  std::optional<std::size_t> count;
  std::optional<double> mass_kg;
  std::uint64_t seed = 1;
  std::string output = "diameters.csv";
  std::string material = "base_case_sinter";
  std::string law = std::string(gran::kDefaultWithinClassLaw);
  std::string class_mean = std::string(gran::conventionName(gran::kPublishedClassMeanConvention));
  std::string similarity = "bulk-stress";
};

// Text with a '/' or naming an existing file is a path and read as a file, anything else is a
// name in the data folder: a mistyped path is then "cannot open", not "unknown name".
bool isPath(const std::string& text) {
  return text.find('/') != std::string::npos || std::filesystem::is_regular_file(text);
}

gran::SieveTable loadBlend(const std::string& blend) {
  return isPath(blend) ? gran::loadBlendFile(blend) : gran::loadBlendByName(blend);
}

gran::MaterialSet loadMaterial(const std::string& material) {
  return isPath(material) ? gran::loadMaterialFile(material) : gran::loadMaterialByName(material);
}

gran::CohesionSimilarity parseSimilarity(const std::string& name) {
  if (name == "bulk-stress") return gran::CohesionSimilarity::BulkStress;
  if (name == "bond-number") return gran::CohesionSimilarity::BondNumber;
  throw gran::InputError(
      fmt::format("--similarity '{}': allowed bulk-stress (default), bond-number",
                  sinterbed::config::messageText(name)));
}

std::string classLabel(const gran::SizeClass& c) {
  return c.is_pan ? fmt::format("pan {:.3g}-{:.3g}", c.lower_m / kMm, c.upper_m / kMm)
                  : fmt::format("+{:.3g} (-{:.3g})", c.lower_m / kMm, c.upper_m / kMm);
}

// Both distributions share the class list, except where a cut inside a class split it.
void printTable(const gran::SizeDistribution& full, const gran::SizeDistribution& truncated,
                const gran::WithinClassSizeLaw& law) {
  const std::vector<double> number_full = gran::numberFractions(full, law);
  const std::vector<double> number_truncated = gran::numberFractions(truncated, law);
  fmt::print("{:<20} {:>10} {:>10} {:>12} {:>12}\n", "class (mm)", "mass %", "trunc. %",
             "number %", "trunc. num %");
  const auto& tc = truncated.classes();
  std::size_t j = 0;
  for (std::size_t i = 0; i < full.classes().size(); ++i) {
    const gran::SizeClass& c = full.classes()[i];
    // Sum the truncated classes that make up this full class (two where the cut split it).
    double mass = 0.0, number = 0.0;
    while (j < tc.size() && tc[j].lower_m >= c.lower_m) {
      mass += tc[j].mass_percent;
      number += number_truncated[j];
      ++j;
    }
    fmt::print("{:<20} {:>10.2f} {:>10.2f} {:>12.4f} {:>12.4f}\n", classLabel(c), c.mass_percent,
               mass, 100.0 * number_full[i], 100.0 * number);
  }
  fmt::print("{:<20} {:>10.2f} {:>10.2f}\n", "total", full.totalMassPercent(),
             truncated.totalMassPercent());
}

void printMaterial(const gran::MaterialSet& m) {
  fmt::print("material {} (coarse-graining factor {}): density {} kg/m3, E {:.4g} Pa, nu {}, "
             "friction {}, rolling {}, restitution {}, adhesion {}",
             m.name, m.coarse_graining_factor, m.density_kg_m3, m.young_modulus_pa,
             m.poisson_ratio, m.static_friction, m.rolling_resistance, m.restitution,
             gran::adhesionLawName(m.adhesion));
  if (const auto* a = std::get_if<gran::ConstantForceFraction>(&m.adhesion)) {
    fmt::print(" (f_adh {:.4g}, range {:.4g} mm)", a->force_fraction, a->range_m / kMm);
  } else if (const auto* l = std::get_if<gran::LinearCohesion>(&m.adhesion)) {
    fmt::print(" (F0 {:.4g} N, D0 {:.4g} mm)", l->pull_off_force_n, l->pull_off_distance_m / kMm);
  } else if (const auto* j = std::get_if<gran::JkrCohesion>(&m.adhesion)) {
    fmt::print(" (Omega {:.4g} J/m3)", j->cohesion_energy_density_j_m3);
  } else if (const auto* b = std::get_if<gran::CapillaryBridge>(&m.adhesion)) {
    if (b->bridge_volume_m3 > 0) {
      fmt::print(" (sigma {:.4g} N/m, V {:.4g} mm3, theta {:.4g} rad)", b->surface_tension_n_m,
                 b->bridge_volume_m3 / (kMm * kMm * kMm), b->contact_angle_rad);
    } else {
      fmt::print(" (sigma {:.4g} N/m, bridges of {:.3g} of each granule's free water, theta {:.4g} rad)",
                 b->surface_tension_n_m, b->bridge_fraction, b->contact_angle_rad);
    }
  }
  if (m.moisture) {
    fmt::print(", moisture {:g} % ({:.3g} free: {:.4g} of the granule volume)", m.moisture->moisture_percent,
               m.moisture->free_water_fraction, gran::freeLiquidFraction(m));
  }
  fmt::print("\n");
}

void writeDiameters(const std::string& path, const std::vector<double>& diameters_m) {
  std::ofstream out(path);
  if (!out) throw gran::InputError(fmt::format("-o {}: cannot open for writing", path));
  out << "diameter_m\n";
  for (double d : diameters_m) out << fmt::format("{:.9e}\n", d);
  if (!out) throw gran::InputError(fmt::format("-o {}: write failed", path));
}

void runGranulate(const GranulateOptions& options) {
  const gran::SieveTable table = loadBlend(options.blend);
  const gran::MaterialSet material = loadMaterial(options.material);  // fail early
  const gran::SizeDistribution full = gran::SizeDistribution::fromSieveTable(table);
  const auto law = gran::makeWithinClassLaw(options.law, full);
  const gran::ClassMeanConvention convention = gran::parseClassMeanConvention(options.class_mean);
  const bool truncate = options.cut_mm > 0.0;
  const gran::SizeDistribution truncated =
      truncate ? gran::truncateBelow(full, options.cut_mm * kMm, *law) : full;

  fmt::print("blend {} ({}), within-class law: {}\n", table.name, options.blend, law->describe());
  printTable(full, truncated, *law);

  const gran::SauterMean sauter_full = gran::sauterMeanByClassMeans(full, convention);
  const gran::SauterMean sauter_truncated = gran::sauterMeanByClassMeans(truncated, convention);
  fmt::print("Sauter mean, d = sum(x_i) / sum(x_i / d_i), {}:\n", sauter_full.describe());
  fmt::print("  full       {:.4f} mm\n", sauter_full.diameter_m / kMm);
  fmt::print("  truncated  {:.4f} mm ({})\n", sauter_truncated.diameter_m / kMm,
             truncate ? fmt::format("below {} mm removed", options.cut_mm) : "no cut");
  fmt::print("Sauter mean of the {} law (what the sampler draws): full {:.4f} mm, truncated "
             "{:.4f} mm\n",
             law->name(), gran::sauterMeanOfLaw(full, *law) / kMm,
             gran::sauterMeanOfLaw(truncated, *law) / kMm);

  const gran::SizeDistribution sampled_from = gran::coarseGrain(truncated, options.alpha);
  // The law of the sizes sampled: a law fitted to the real sizes (Rosin-Rammler's d63) would
  // shape the coarse-grained classes by the real curve; fitted to the coarse-grained table it is
  // the same curve with its sizes x alpha.
  const auto sampled_law = gran::makeWithinClassLaw(options.law, gran::coarseGrain(full, options.alpha));
  if (options.alpha != 1.0) {
    const gran::CohesionSimilarity similarity = parseSimilarity(options.similarity);
    fmt::print("coarse graining alpha = {} ({}): sizes x {}, particle count / {:.4g}\n",
               options.alpha, options.similarity, options.alpha, std::pow(options.alpha, 3.0));
    printMaterial(gran::coarseGrain(material, options.alpha, similarity));
  } else {
    printMaterial(material);
  }
  fmt::print("particles per kg (truncated{}): {:.6g}\n", options.alpha != 1.0 ? ", coarse-grained" : "",
             gran::particlesPerKilogram(sampled_from, *sampled_law, material.density_kg_m3));

  if (!options.count && !options.mass_kg) return;
  const std::vector<double> diameters =
      options.count ? gran::sampleDiametersByCount(sampled_from, *sampled_law, *options.count, options.seed)
                    : gran::sampleDiametersByMass(sampled_from, *sampled_law, *options.mass_kg,
                                                  material.density_kg_m3, options.seed);
  double mass = 0.0;
  for (double d : diameters) mass += material.density_kg_m3 * kPi / 6.0 * d * d * d;
  writeDiameters(options.output, diameters);
  fmt::print("sampled {} diameters (seed {}), {:.6g} kg, Sauter mean {:.4f} mm -> {}\n",
             diameters.size(), options.seed, mass, gran::sauterMeanOfSample(diameters) / kMm,
             options.output);
}

}  // namespace

void addGranulateCommand(CLI::App& app) {
  auto options = std::make_shared<GranulateOptions>();
  CLI::App* command = app.add_subcommand(
      "granulate", "Sieve table, Sauter means, number fractions and sampled diameters of a blend");
  command->add_option("blend", options->blend, "Blend file (TOML) or a name in granulation/blends")
      ->required();
  command->add_option("--cut-mm", options->cut_mm, "Truncate below this size, mm (0: none)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  // 1 to 100 as a run recipe's granulation.coarse_graining: coarse graining enlarges, and at
  // 1e300 (or 1e-300) the sizes leave the range in which number densities are finite.
  command->add_option("--alpha", options->alpha, "Coarse-graining factor for the sampled sizes")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 100.0));
  auto* count = command->add_option("--count", options->count, "Sample this many diameters");
  auto* mass = command->add_option("--mass", options->mass_kg, "Sample diameters for this mass, kg")
                   ->check(CLI::PositiveNumber);
  count->excludes(mass);
  mass->excludes(count);
  command->add_option("--seed", options->seed, "Random seed")->capture_default_str();
  command->add_option("-o,--output", options->output, "Diameters CSV (column diameter_m)")
      ->capture_default_str();
  command->add_option("--material", options->material, "Material file (TOML) or a name in granulation/materials")
      ->capture_default_str();
  command->add_option("--law", options->law, "Within-class law: log-uniform, number-log-uniform, rosin-rammler")
      ->capture_default_str();
  command->add_option("--class-mean", options->class_mean,
                      "Class mean for the Sauter mean: arithmetic, geometric, logarithmic")
      ->capture_default_str();
  command->add_option("--similarity", options->similarity,
                      "Coarse-graining similarity: bulk-stress, bond-number")
      ->capture_default_str();
  command->callback([options] { runGranulate(*options); });
}
