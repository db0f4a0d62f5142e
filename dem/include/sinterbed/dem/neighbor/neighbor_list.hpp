// Half neighbour list with Verlet skin, stored row-wise (CSR) per particle:
// row i holds partners j > i only, so Newton's third law halves the work,
// plus everything that lives per pair slot (interaction, contact history).
// Particles are sorted so that each z layer of coarse cells is one index
// range ("block"); a pair never spans more than two adjacent blocks, so the
// force pass can update both partners directly (a partner in the block above
// through a second buffer), race-free and in an order that does not depend on
// threads.
#pragma once
#include "sinterbed/dem/types.hpp"

#include <vector>

namespace sinterbed::dem {

struct NeighborList {
    std::vector<std::uint32_t> offset;   ///< n+1 row starts
    std::vector<std::uint32_t> partner;  ///< j of each slot (j > i in the half list sense)
    std::vector<std::uint16_t> inter;    ///< interaction of each slot
    std::vector<double> history;         ///< stride doubles per slot
    std::vector<std::uint8_t> active;    ///< 1 if the slot was a contact in the last force pass
    std::vector<std::uint32_t> blockStart; ///< first row of each block, then n
    int stride = 0;

    std::size_t rows() const { return offset.empty() ? 0 : offset.size() - 1; }
    std::size_t slots() const { return partner.size(); }
    std::size_t memoryBytes() const;
};

} // namespace sinterbed::dem
