#pragma once
// Publishing a map into a team map store, as `publish` and `process --publish` do it.
#include <string>

#include "map/semanticmap.h"
#include "store/flightrecord.h"

namespace spectramap::cli {

// Publishes and prints one line ("published flight ID ... to STORE in T ms", the store's password hidden).
// Throws Error.
void publishAndReport(const std::string& store, const FlightRecord& record, const SemanticMap& map);

}  // namespace spectramap::cli
