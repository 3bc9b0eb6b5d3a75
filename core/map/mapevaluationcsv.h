#pragma once
// A map evaluation as CSV (the workstation's Map accuracy export): metric,value rows (accuracy, evaluated
// area, edge errors, cell size, then `extra`), a blank line, then one row per class.
#include <string>
#include <utility>
#include <vector>

#include "map/mapevaluation.h"

namespace spectramap {

std::string mapEvaluationCsv(const MapEvaluation& evaluation,
                             const std::vector<std::pair<std::string, std::string>>& extra = {});

}  // namespace spectramap
