#pragma once
// The blend and material files' tables, each field declared once (file_fields.cpp): what reads
// the files and what `sinterbed reference` lists of them.

#include <string>
#include <utility>
#include <vector>

#include "sinterbed/config/field.hpp"

namespace sinterbed::granulation {

/// One table of a file as the reference lists it: a heading and its fields.
struct FileTableDoc {
  std::string heading;  // "[material]", "[adhesion] law = \"capillary_bridge\""
  std::vector<config::FieldDoc> fields;
};

std::vector<FileTableDoc> blendFileDocs();
std::vector<FileTableDoc> materialFileDocs();

}  // namespace sinterbed::granulation
