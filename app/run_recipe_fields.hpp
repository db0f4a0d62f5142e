// The run recipe's tables, each field declared once (run_recipe_fields.cpp): what parses a run
// recipe, sets its defaults and generates its reference.
#pragma once

#include "run_recipe.hpp"
#include "sinterbed/config/field_table.hpp"

#include <vector>

namespace sinterbed::app {

using RunRecipeTable = config::FieldTable<RunRecipe>;

const RunRecipeTable& granulationTable();
const RunRecipeTable& potTable();
const RunRecipeTable& demTable();
const RunRecipeTable& flowTable();

/// The four tables in the order a recipe writes them.
std::vector<const RunRecipeTable*> runRecipeTables();

}  // namespace sinterbed::app
