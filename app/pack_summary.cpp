#include "pack_summary.hpp"

#include "sinterbed/dem/shape/rounded_solid.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <numeric>

namespace sinterbed::app {
namespace {

using namespace sinterbed::dem;

void printEmbeddedFines(const DemSystem& sys)
{
    if (!sys.embedding.enabled) return;
    fmt::print("embedded fines         {} ({:.4g} g, {:.3f} % of the bed's mass), joined to larger granules\n",
               sys.embeddedCount, 1e3 * sys.embeddedMass,
               100 * sys.embeddedMass / std::max(1e-300, std::accumulate(sys.p.mass.begin(), sys.p.mass.end(), 0.0)));
}

void printShapes(const DemSystem& sys, const Recipe& recipe)
{
    for (std::size_t m = 0; m < sys.materials.size(); ++m)
        if (const RoundedSolid* s = sys.shape->solid(static_cast<std::uint16_t>(m)); s && s->kind != ShapeKind::Sphere)
            fmt::print("shape                  {}: {}, {} corners, rounding {:.3g} of the equal-volume radius, sphericity "
                       "{:.4f}, widths {:.3f} x {:.3f} x {:.3f} of the equal-volume diameter\n",
                       sys.materials[m].name, recipe.shapes[m].kind == ShapeKind::Platonic ? recipe.shapes[m].platonic
                                                                                          : shapeKindName(s->kind),
                       s->corners, 2.0 * s->rounding, s->sphericity, s->extents[0], s->extents[1], s->extents[2]);
}

}  // namespace

void printPackSummary(const PackSummary& s)
{
    const DemSystem& sys = s.sys;
    const BedReport& rep = s.report;
    const ContactStats& cs = s.contacts;
    const double d = rep.meanDiameter;
    fmt::print("particles              {}\n", sys.p.size());
    printEmbeddedFines(sys);
    fmt::print("bed height             {:.2f} mm\n", 1e3 * rep.bedHeight);
    fmt::print("porosity (whole bed)   {:.4f}\n", rep.porosityOverall);
    fmt::print("porosity (core)        {:.4f}\n", rep.porosityCore);
    if (s.wallMinimum)
        fmt::print("radial first minimum   {:.3f} d32 from the wall\n",
                   rep.sauterDiameter > 0 ? rep.firstMinimumFromWall / rep.sauterDiameter : 0.0);
    printShapes(sys, s.recipe);
    fmt::print("coordination number    {:.3f}\n", cs.coordination);
    fmt::print("overlap mean / max     {:.4f} / {:.4f} % of the number-mean d\n", d > 0 ? 100 * cs.meanOverlap / d : 0.0,
               d > 0 ? 100 * cs.maxOverlap / d : 0.0);
    fmt::print("kinetic energy         {:.4g} J\n", sys.kineticEnergy());
    fmt::print("simulated time         {:.6g} s in {} steps of {:.5g} s\n", sys.time, sys.stepCount, sys.dt);
    fmt::print("wall time              {}\n", s.wallTime);
    fmt::print("settled                {}\n",
               s.settled ? "yes (below the settle thresholds)" : "NO (stopped at settle.max_time)");
    fmt::print("particle-steps/s       {:.4g}\n", s.particleStepsPerSecond);
}

}  // namespace sinterbed::app
