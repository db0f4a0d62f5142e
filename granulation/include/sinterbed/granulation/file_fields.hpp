#pragma once
// The blend and material files' tables, each field declared once (file_fields.cpp): what reads
// the files and what `sinterbed reference` lists of them.

#include <vector>

#include "sinterbed/config/field.hpp"

namespace sinterbed::granulation {

using FileTableDoc = config::TableDoc;

std::vector<FileTableDoc> blendFileDocs();
std::vector<FileTableDoc> materialFileDocs();

}  // namespace sinterbed::granulation
