// A pack recipe as a LAMMPS input deck: the same materials, contact coefficients, pot, time
// step, pour and settle, written into a folder that `lmp -in in.pack` (or `mpirun -np N lmp
// -in in.pack`) runs by hand as well as from `sinterbed pack`.
#pragma once
#include "sinterbed/dem/recipe.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace sinterbed::dem::lammps {

/// What the deck does, for the pack's log and its checks of the result.
struct DeckSummary {
    std::filesystem::path input;     ///< in.pack
    std::size_t batches = 0;         ///< data files batches/batch_K.data, K = 1..batches
    std::size_t particlesPrepared = 0;
    double massPrepared = 0;         ///< kg over all batches
    double batchInterval = 0;        ///< s between batches, in whole steps
    std::uint64_t stepsPerBatch = 0;
    /// Batches per block: the zone follows the bed only between blocks, which last at least the
    /// fall through the zone, so that a batch is placed clear of the earlier ones still falling.
    std::uint64_t blockBatches = 1;
    double timeStep = 0;             ///< s
};

/// Where a deck starts: from scratch, or from a checkpoint's restart file, at the batch or the
/// settle chunk after the one the checkpoint was written at, with the zone's offset then.
struct DeckStart {
    bool resume = false;
    std::string restartFile;         ///< in the deck's folder
    bool settling = false;           ///< the pour had ended
    std::uint64_t nextBatch = 1, nextChunk = 1;
    double dz = 0;                   ///< the zone's offset (m)
};

/// The time a particle released at the top of the pour zone at the recipe's initial velocity
/// takes to fall through it (s).
double zoneFallTime(const PourSpec& p, double gravity);

/// Writes DIR/in.pack and DIR/batches/. timeStep is the step the engine chose for the recipe
/// (buildSystem), so that both engines integrate with the same one. The sizes are drawn by
/// the recipe's own sampler and seed, in the order this engine draws them.
/// requireLammpsSupport(r) must hold.
DeckSummary writeLammpsDeck(const Recipe& r, double timeStep, const std::filesystem::path& dir);

/// The checkpoint the deck in DIR last wrote (DIR/checkpoint.txt and its restart file), if any.
std::optional<DeckStart> readCheckpoint(const std::filesystem::path& dir);

/// Writes DIR/in.resume: the deck of writeLammpsDeck continued from START, on the batches
/// already in DIR/batches/.
DeckSummary writeLammpsResumeDeck(const Recipe& r, double timeStep, const std::filesystem::path& dir,
                                  const DeckStart& start);

} // namespace sinterbed::dem::lammps
