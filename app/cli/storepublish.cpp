#include "storepublish.h"

#include <cstdio>

#include "store/mapstore.h"
#include "util/timing.h"

namespace spectramap::cli {

std::unique_ptr<MapStore> openStoreForPublish(const std::string& store) {
    std::unique_ptr<MapStore> opened = MapStore::open(store);
    opened->checkCanPublish();
    return opened;
}

void publishAndReport(MapStore& target, const FlightRecord& record, const SemanticMap& map) {
    Stopwatch watch;
    target.publishFlight(record, map);
    std::printf("published flight %s (%zu features, %d frames) to %s in %.0f ms\n", record.flightId.c_str(),
                map.features().size(), record.frameCount, target.displayName().c_str(), watch.elapsedMs());
}

}  // namespace spectramap::cli
