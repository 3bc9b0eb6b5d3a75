#include "storepublish.h"

#include <cstdio>
#include <filesystem>

#include "store/mapstore.h"
#include "util/timing.h"

namespace spectramap::cli {

std::unique_ptr<MapStore> openStoreForPublish(const std::string& store) {
    std::unique_ptr<MapStore> opened = MapStore::open(store);
    // A GeoPackage store is created by its first publish; a file that exists must be a store already (a
    // database was reached and checked for PostGIS by open; its first publish makes the tables).
    if (opened->kind() == StoreKind::GeoPackage && std::filesystem::exists(store)) opened->listFlights();
    return opened;
}

void publishAndReport(MapStore& target, const FlightRecord& record, const SemanticMap& map) {
    Stopwatch watch;
    target.publishFlight(record, map);
    std::printf("published flight %s (%zu features, %d frames) to %s in %.0f ms\n", record.flightId.c_str(),
                map.features().size(), record.frameCount, target.displayName().c_str(), watch.elapsedMs());
}

}  // namespace spectramap::cli
