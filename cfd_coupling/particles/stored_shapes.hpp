// The DEM's stored granule bodies as the CFD side holds them (plain arrays), for the bed file's
// reader and the live bed alike.
#pragma once
#include "sinterbed/cfd/particle_bed.hpp"
#include "sinterbed/dem/io/bed_file.hpp"

namespace sinterbed::coupling {

std::vector<BodyShape> bodyShapes(const std::vector<dem::StoredShape>& stored);

} // namespace sinterbed::coupling
