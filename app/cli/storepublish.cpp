#include "storepublish.h"

#include <cstdio>

#include "store/mapstore.h"
#include "util/timing.h"

namespace spectramap::cli {

void publishAndReport(const std::string& store, const FlightRecord& record, const SemanticMap& map) {
    Stopwatch watch;
    const std::unique_ptr<MapStore> target = MapStore::open(store);
    target->publishFlight(record, map);
    std::printf("published flight %s (%zu features, %d frames) to %s in %.0f ms\n", record.flightId.c_str(),
                map.features().size(), record.frameCount, target->displayName().c_str(), watch.elapsedMs());
}

}  // namespace spectramap::cli
