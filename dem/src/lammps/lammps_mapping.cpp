#include "sinterbed/dem/lammps/lammps_mapping.hpp"

#include "sinterbed/dem/contact/restitution.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sinterbed::dem::lammps {
namespace {

const char* kindName(PairKind k) { return k == PairKind::ParticleWall ? "particle-wall" : "particle-particle"; }

// What LAMMPS 2022's granular styles have, and why each other law has no counterpart there.
std::string normalRefusal(const std::string& law)
{
    if (law == "linear-size")
        return "LAMMPS' hooke spring has one stiffness per type pair, not one proportional to the pair's size "
               "(k = E d)";
    if (law == "linear-hysteretic") return "LAMMPS has no elastic-plastic (Walton-Braun) normal law";
    if (law == "linear")
        return "LAMMPS' hooke dashpot cannot be given the restitution-derived damping of this law exactly";
    return "LAMMPS has no such law";
}

std::string rollingRefusal(const std::string& law)
{
    if (law == "elastic-plastic" || law == "constant-torque")
        return "LAMMPS' only rolling model, sds, is a spring of constant stiffness, not one that follows the "
               "normal stiffness (elastic-plastic) or a constant torque";
    return "LAMMPS has no such law";
}

} // namespace

double tsujiAlpha(double c)
{
    return 1.2728 - 4.2783 * c + 11.087 * c * c - 22.348 * std::pow(c, 3) + 27.467 * std::pow(c, 4) -
           18.022 * std::pow(c, 5) + 4.8218 * std::pow(c, 6);
}

double tsujiCoefficientFor(double restitution)
{
    const double beta = dampingRatioFromRestitution(restitution);
    const double target = std::sqrt(5.0) * std::abs(beta);
    double lo = -0.5, hi = 1.0; // alpha falls from 11.3 to 0 over this interval
    for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (tsujiAlpha(mid) > target ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

std::string GranularCoefficients::lammpsArgs() const
{
    return fmt::format("hertz {:.12g} {:.12g} tangential mindlin {:.12g} {:.12g} {:.12g} damping tsuji",
                       normalStiffness, tsujiCoefficient, tangentialStiffness, tangentialDampingRatio, friction);
}

std::vector<std::string> unsupportedOnLammps(const Recipe& r)
{
    std::vector<std::string> why;
    const std::string onLammps = "allowed with engine.kind = \"lammps\"";
    for (std::size_t k = 0; k < r.interactions.size(); ++k) {
        const auto& s = r.interactions[k].spec;
        const std::string at = fmt::format("interactions[{}] ({})", k, kindName(s.kind));
        if (s.normal.name != "hertz")
            why.push_back(fmt::format("{} normal = \"{}\": {}; {}: \"hertz\"", at, s.normal.name,
                                      normalRefusal(s.normal.name), onLammps));
        if (s.tangential.name != "history")
            why.push_back(fmt::format("{} tangential = \"{}\": {}: \"history\" (LAMMPS' mindlin)", at, s.tangential.name,
                                      onLammps));
        if (s.rolling.name != "none")
            why.push_back(fmt::format("{} rolling = \"{}\": {}; {}: \"none\"", at, s.rolling.name,
                                      rollingRefusal(s.rolling.name), onLammps));
        if (s.adhesion.name != "none")
            why.push_back(fmt::format("{} adhesion = \"{}\": LAMMPS' adhesive models (DMT, JKR) are normal laws of "
                                      "their own, not this adhesion added to Hertz; {}: \"none\"",
                                      at, s.adhesion.name, onLammps));
    }
    if (!r.meshWalls.empty())
        why.push_back(fmt::format("[[walls]] ({} STL wall(s)): LAMMPS 2022 has no STL wall for granular contact; {}: "
                                  "the pot's grid, cylinder and top plane only",
                                  r.meshWalls.size(), onLammps));
    if (r.embedding.enabled)
        why.push_back(fmt::format("embedding.enabled = true: joining engulfed fines to their hosts is this engine's "
                                  "own; {}: false", onLammps));
    for (const auto& m : r.materials)
        if (m.liquidFraction > 0)
            why.push_back(fmt::format("materials \"{}\" liquid_fraction = {:g}: LAMMPS carries no liquid on granules; "
                                      "{}: 0", m.name, m.liquidFraction, onLammps));
    for (std::size_t k = 0; k < r.shapes.size(); ++k)
        if (r.shapes[k].kind != ShapeKind::Sphere)
            why.push_back(fmt::format("{}.kind = \"{}\": the deck packs spheres (LAMMPS' rounded-polyhedron bodies take "
                                      "other contact laws than these); {}: \"sphere\" (or no shape table)",
                                      r.shapes[k].path, shapeKindName(r.shapes[k].kind), onLammps));
    if (r.settle.fastMassFraction > 0)
        why.push_back(fmt::format("settle.fast_mass_fraction = {:g}: the LAMMPS settle checks every particle's speed; "
                                  "{}: 0", r.settle.fastMassFraction, onLammps));
    if (r.snapshotInterval > 0)
        why.push_back(fmt::format("output.snapshot_interval = {:g}: pour snapshots are written by this engine only; "
                                  "{}: 0 (LAMMPS' own dump command can be added to the written deck by hand)",
                                  r.snapshotInterval, onLammps));
    return why;
}

void requireLammpsSupport(const Recipe& r)
{
    const auto why = unsupportedOnLammps(r);
    if (why.empty()) return;
    std::string msg = fmt::format("{}: engine.kind = \"lammps\" cannot run this recipe as written ({} reason(s)); "
                                  "nothing is substituted:", r.source, why.size());
    for (const auto& w : why) msg += "\n  - " + w;
    throw RecipeError(msg);
}

GranularCoefficients coefficientsOf(const Recipe::InteractionEntry& e)
{
    const PairProperties& p = e.spec.props;
    GranularCoefficients c;
    c.normalStiffness = 4.0 / 3.0 * p.youngsEff;
    c.tsujiCoefficient = tsujiCoefficientFor(p.restitution);
    c.tangentialStiffness = 8.0 * p.shearEff;
    c.tangentialDampingRatio = std::sqrt(4.0 * p.shearEff / p.youngsEff);
    c.friction = p.friction;
    c.restitution = p.restitution;
    return c;
}

const Recipe::InteractionEntry& interactionWith(const Recipe& r, std::size_t m, PairKind kind)
{
    const std::size_t pm = r.particleMaterial;
    for (const auto& e : r.interactions)
        if (e.spec.kind == kind && ((e.a == pm && e.b == m) || (e.a == m && e.b == pm))) return e;
    throw RecipeError(fmt::format("{}: no {} interaction between \"{}\" and \"{}\"", r.source, kindName(kind),
                                  r.materials[pm].name, r.materials[m].name));
}

} // namespace sinterbed::dem::lammps
