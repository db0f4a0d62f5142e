// A granule shape table, as the pack recipe's [materials.shape] declares it, for any recipe
// that carries one (a run recipe's [shape]): read and checked, listed for the reference, and
// written back as TOML.
#pragma once
#include "sinterbed/config/field.hpp"
#include "sinterbed/dem/shape/shape_spec.hpp"

#include <toml++/toml.h>

#include <string>
#include <vector>

namespace sinterbed::dem {

/// The shape `table` describes, checked and its hull built (null: spheres); a RecipeError names
/// `path` ("materials[0].shape", "shape") with the field, the value and what is allowed.
ShapeSpec readShapeTable(const toml::table* table, const std::string& path);
/// The table's fields as the reference lists them, under the table name `table`.
std::vector<config::FieldDoc> shapeTableDocs(const std::string& table);
/// The TOML lines (key = value) of a table that readShapeTable reads back as `spec`: the keys
/// its kind takes.
std::string shapeTableToml(const ShapeSpec& spec);

} // namespace sinterbed::dem
