#pragma once
// The team map: many flights in one store, a GeoPackage file or a PostGIS database, both through OGR.
//
// Layers (tables), the same names and fields in both back ends (docs/team-map.md):
//   flights:    flight_id (unique), name, start_utc, end_utc, n_frames, library, library_sha256,
//               classifier, threshold, version, processed_by, processed_at; geometry: the coverage
//   features:   flight_id + the fields of a map GeoPackage's features (mapexport.h)
//   footprints: flight_id + the fields of its footprints
//   latest:     flight_id, class_id, class_name, colour, area_m2: the newest flight at each point
//   changes:    flight_id (the newer flight), from_flight, to_flight, from_id, from_class, to_id,
//               to_class, area_m2: class transitions between each flight and the next newer one
// (acrossflights.h has the rule for the last two.)
//
// Every write is one transaction over all layers: a reader sees a flight whole or not at all, and a
// process killed mid-write leaves the store as it was. Writers queue: PostGIS through a transaction-level
// advisory lock (released with the transaction, also when the client dies), GeoPackage through an exclusive
// lock (flock) on the sidecar file "<store>.lock", which the kernel drops with the process. Readers never
// wait for the lock (PostgreSQL's snapshots; SQLite waits up to kBusyTimeoutMs for a commit to finish).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "map/semanticmap.h"
#include "store/acrossflights.h"
#include "store/flightrecord.h"
#include "store/storeconnection.h"
#include "store/storecontents.h"

namespace spectramap {

inline constexpr const char* kStoreFlightsLayer = "flights";
inline constexpr const char* kStoreLatestLayer = "latest";
inline constexpr const char* kStoreChangesLayer = "changes";

class MapStore {
  public:
    static constexpr int kBusyTimeoutMs = 60000;

    // Opens a store string (storeconnection.h). A GeoPackage that does not exist is created by the first
    // publish; reading one that does not exist, a folder that does not exist, a file that is no GeoPackage,
    // a single flight's map (no flight_id), a server that cannot be reached or a database without PostGIS
    // throw Error naming the store (its password redacted).
    static std::unique_ptr<MapStore> open(const std::string& store);
    virtual ~MapStore() = default;

    StoreKind kind() const { return kind_; }
    // The store string as it may be printed (redactPassword).
    const std::string& displayName() const { return displayName_; }

    // Whether a publish can go ahead, before the work that makes the map: the server reached, a GeoPackage
    // that exists being a store (not a single flight's map). Throws Error.
    virtual void checkCanPublish();

    // Adds the flight, or replaces every row of a flight of that id, and refreshes latest and changes, in
    // one transaction. Throws Error for a map in another CRS than the store's, or an empty map.
    void publishFlight(const FlightRecord& record, const SemanticMap& map);
    // Removes a flight's rows and refreshes latest and changes. Throws Error when there is no such flight.
    void removeFlight(const std::string& flightId);

    // The flights, oldest first (by end time), with their areas per class.
    std::vector<FlightSummary> listFlights();
    // The latest layer's area per class name (m^2).
    std::map<std::string, double> latestClassAreasM2();
    // Class transitions from flight `older` to `newer` (any two flights of the store).
    std::vector<ClassChange> changesBetween(const std::string& older, const std::string& newer);
    // Every layer, read in one session (one snapshot on PostGIS): what a viewer draws.
    StoreContents readContents();

  protected:
    MapStore(StoreKind kind, std::string store);
    class Session;
    // Opens the dataset: for update (the store created when missing, the writers' lock held, a transaction
    // begun) or for reading.
    virtual std::unique_ptr<Session> begin(bool write) = 0;

    StoreKind kind_;
    std::string store_;
    std::string displayName_;
};

}  // namespace spectramap
