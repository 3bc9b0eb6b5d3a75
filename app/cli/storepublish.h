#pragma once
// Publishing a map into a team map store, as `publish` and `process --publish` do it.
#include <string>

#include <memory>

#include "map/semanticmap.h"
#include "store/flightrecord.h"
#include "store/mapstore.h"

namespace spectramap::cli {

// Opens the store before the work (a bad store string or an unreachable server is an error at once, not
// after the processing), then publishes and prints one line ("published flight ID ... to STORE in T ms",
// the store's password hidden). Throw Error.
std::unique_ptr<MapStore> openStoreForPublish(const std::string& store);
void publishAndReport(MapStore& store, const FlightRecord& record, const SemanticMap& map);

}  // namespace spectramap::cli
