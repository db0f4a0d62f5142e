#pragma once
// Internal: the field tables of the blend and material files (file_fields.cpp).

#include <optional>

#include "sinterbed/config/field_table.hpp"
#include "sinterbed/granulation/adhesion_law.hpp"
#include "sinterbed/granulation/material_set.hpp"
#include "sinterbed/granulation/sieve_table.hpp"

namespace sinterbed::granulation::detail {

// [material] as the file writes it: the set, and its moisture, whose two fields come together.
struct MaterialFields : MaterialSet {
  std::optional<double> moisture_percent, free_water_fraction;
};

const config::FieldTable<SieveTable>& blendTable();
const config::FieldTable<MaterialFields>& materialTable();
const config::FieldTable<ConstantForceFraction>& forceFractionTable();
const config::FieldTable<LinearCohesion>& linearCohesionTable();
const config::FieldTable<JkrCohesion>& jkrCohesionTable();
const config::FieldTable<CapillaryBridge>& capillaryBridgeTable();

}  // namespace sinterbed::granulation::detail
