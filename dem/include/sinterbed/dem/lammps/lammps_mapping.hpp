// How a pack recipe's contact laws become LAMMPS `pair_style granular` and `fix wall/gran
// granular` coefficients, and what LAMMPS cannot run the same way. Only laws that LAMMPS has
// in the same form are mapped; everything else is refused by name, never replaced by a
// neighbouring law (docs/user-guide/lammps-engine.md gives the table).
#pragma once
#include "sinterbed/dem/recipe.hpp"

#include <string>
#include <vector>

namespace sinterbed::dem::lammps {

/// Tsuji's polynomial alpha(c) that LAMMPS' `damping tsuji` applies to the coefficient c it is
/// given: eta_n = alpha(c) sqrt(m* k_n a).
double tsujiAlpha(double c);

/// The coefficient c to give `damping tsuji` so that LAMMPS' normal dashpot equals the Hertz
/// law's restitution-derived one (hertz_mindlin.cpp): alpha(c) = sqrt(5) |beta|,
/// beta = ln e / sqrt(ln^2 e + pi^2). Solved on c in [-0.5, 1], where alpha falls monotonically.
double tsujiCoefficientFor(double restitution);

/// One pair's coefficients, as LAMMPS reads them (SI units).
struct GranularCoefficients {
    double normalStiffness = 0;     ///< hertz k_n = 4/3 E* (Pa): F = k_n a delta, a = sqrt(R* delta)
    double tsujiCoefficient = 0;    ///< c of damping tsuji
    double tangentialStiffness = 0; ///< mindlin k_t = 8 G* (Pa): k_t a
    double tangentialDampingRatio = 0; ///< x_gamma,t = sqrt(4 G*/E*), of the normal dashpot
    double friction = 0;            ///< Coulomb mu
    double restitution = 0;         ///< the recipe's, for the deck's comments
    /// "hertz k_n c tangential mindlin k_t x mu damping tsuji", as pair_coeff and wall/gran take it.
    std::string lammpsArgs() const;
};

/// Every reason the recipe cannot run on LAMMPS as written: one line each, naming the field,
/// its value and what this engine allows. Empty when it can.
std::vector<std::string> unsupportedOnLammps(const Recipe& r);

/// Throws RecipeError listing unsupportedOnLammps(r) when it is not empty.
void requireLammpsSupport(const Recipe& r);

/// The coefficients of interaction entry k of the recipe (requireLammpsSupport must hold).
GranularCoefficients coefficientsOf(const Recipe::InteractionEntry& e);

/// The recipe's interaction of the poured material with material m of kind `kind`.
const Recipe::InteractionEntry& interactionWith(const Recipe& r, std::size_t m, PairKind kind);

} // namespace sinterbed::dem::lammps
