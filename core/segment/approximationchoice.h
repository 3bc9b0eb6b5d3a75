#pragma once
// The polygon approximation a user chooses, by one name everywhere (the CLI's --approx, the workstation's
// list, the session file): "thickness" (the paper's), "dp" (Douglas-Peucker) or "none" (exact pixel
// boundaries, nullopt).
#include <optional>
#include <string>
#include <vector>

#include "segment/boundaryapproximation.h"

namespace spectramap {

using ApproximationChoice = std::optional<ApproximationMethod>;  // nullopt: exact boundaries

std::string approximationChoiceName(const ApproximationChoice& choice);
// The choice of that name (case-insensitive); nullopt when it names none.
std::optional<ApproximationChoice> approximationChoiceFromName(const std::string& name);
// Every choice, in the order a user is offered them (thickness, dp, none).
std::vector<ApproximationChoice> approximationChoices();

}  // namespace spectramap
