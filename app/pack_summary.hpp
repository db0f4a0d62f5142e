// The summary both pack engines print when a bed is packed (this engine's and the LAMMPS
// pack's): the bed's size, porosity, contacts and time, in one layout.
#pragma once

#include "sinterbed/dem/bed_analysis.hpp"
#include "sinterbed/dem/recipe.hpp"
#include "sinterbed/dem/system.hpp"

#include <string>

namespace sinterbed::app {

struct PackSummary {
    const dem::DemSystem& sys;
    const dem::Recipe& recipe;
    const dem::BedReport& report;
    const dem::ContactStats& contacts;
    bool settled = true;
    /// The "wall time" line after its label, e.g. "1.25 s (2 thread(s))".
    std::string wallTime;
    double particleStepsPerSecond = 0;
    /// The distance of the radial porosity's first minimum from the wall; the LAMMPS pack's
    /// summary leaves it out.
    bool wallMinimum = true;
};

/// Prints the summary to stdout. Embedded fines and granule shapes get their lines only in a
/// bed that has them.
void printPackSummary(const PackSummary& s);

}  // namespace sinterbed::app
