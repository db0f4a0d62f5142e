// The case recipe's tables, each field declared once (case_fields.cpp): what reads a case
// recipe, sets the defaults of a CaseSpec, checks one built in code, and generates the
// reference.
#pragma once

#include "sinterbed/config/field_table.hpp"
#include "sinterbed/foamcase/pot_grate_case.hpp"

#include <vector>

namespace sinterbed::foamcase {

const config::FieldTable<PotGeometry>& potTable();
const config::FieldTable<MeshSpec>& meshTable();
const config::FieldTable<FlowSpec>& flowTable();
const config::FieldTable<BedSpec>& bedTable();
const config::FieldTable<SolverSpec>& solverTable();

/// The tables' fields in the order a recipe writes them: [pot], [mesh], [flow], [bed], [solver].
std::vector<std::vector<config::FieldDoc>> caseRecipeDocs();

/// A key an older recipe wrote, and the name it has now.
struct RenamedKey {
    const char* table;
    const char* old;
    const char* now;
};
const std::vector<RenamedKey>& caseRecipeRenamedKeys();

}  // namespace sinterbed::foamcase
