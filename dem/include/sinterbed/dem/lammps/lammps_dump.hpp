// Reading the bed back from the LAMMPS deck's final `write_dump ... custom` file.
#pragma once
#include "sinterbed/dem/types.hpp"

#include <cstdint>
#include <filesystem>
#include <vector>

namespace sinterbed::dem::lammps {

struct DumpAtom {
    std::uint64_t id = 0;
    double radius = 0, mass = 0;
    Vec3 x = Vec3::Zero(), v = Vec3::Zero(), omega = Vec3::Zero();
};

struct Dump {
    std::uint64_t timestep = 0;
    std::vector<DumpAtom> atoms; ///< in the file's order
};

/// Reads one snapshot with the columns id, radius, mass, x, y, z, vx, vy, vz, omegax, omegay,
/// omegaz (in any order, others ignored). Throws DemError naming the file, the line and what is
/// wrong: a missing column, a short or non-numeric line, or fewer atoms than announced.
Dump readDump(const std::filesystem::path& path);

} // namespace sinterbed::dem::lammps
