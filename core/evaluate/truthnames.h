#pragma once
// Class names for a truth raster that has none (label rasters from other tools often carry bare ids): a CSV
// of `id,name` lines, an optional header line (`id,name`) first, blank lines skipped, a name optionally in
// double quotes. With them the truth's classes are matched to the classifier's by name, not by id.
#include <filesystem>
#include <map>
#include <string>

#include "cube/labelraster.h"

namespace spectramap {

// Truth id -> name (a line for id 0, unlabelled, is skipped). Error naming the file and line for a line that
// is not `id,name` with id a whole number from 0 to 65535 and a name, or an id given twice.
std::map<int, std::string> readTruthNames(const std::filesystem::path& path);

// Names the truth's categories (an existing name is replaced; an id without a category gets one).
void applyTruthNames(LabelRaster& truth, const std::map<int, std::string>& names);

}  // namespace spectramap
