// `sinterbed pack` of a recipe with engine.kind = "lammps": the recipe becomes a LAMMPS deck in
// OUTDIR/lammps/, LAMMPS runs it (on engine.ranks MPI ranks), and its final bed is read back
// into the same bed.h5, bed.vtp and summary as this engine's pack writes.
#pragma once

#include "sinterbed/dem/recipe.hpp"

#include <filesystem>
#include <string>

namespace sinterbed::app {

struct LammpsPackOptions {
    std::string recipePath;
    std::filesystem::path output;
    bool quiet = false;
    bool fresh = false;  ///< discard an earlier LAMMPS pack in OUTDIR/lammps/
    /// An earlier LAMMPS pack of the same recipe in OUTDIR/lammps/: a finished one is read back
    /// without running again; an unfinished one is packed again from the start.
    bool resume = false;
    /// Write the deck and stop: it is run by hand or in a cluster job, and read back with resume.
    bool deckOnly = false;
};

void runLammpsPack(const dem::Recipe& recipe, const LammpsPackOptions& o);

}  // namespace sinterbed::app
