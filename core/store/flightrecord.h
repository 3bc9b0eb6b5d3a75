#pragma once
// One flight as a map store lists it: the row of the "flights" table.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

#include "map/semanticmap.h"

namespace spectramap {

struct FlightRecord {
    std::string flightId;  // checkFlightId's form; the key in every layer (column flight_id)
    std::string name;      // free text
    std::int64_t startUtcMs = 0, endUtcMs = 0;  // first and last frame
    int frameCount = 0;
    std::string libraryName;    // empty when not known (a map published without its run)
    std::string librarySha256;  // hex SHA-256 of the library file's bytes
    std::string classifier;     // plugin id
    double threshold = 0;       // in the classifier's unit
    std::string spectramapVersion;
    std::string processedBy;  // user@host
    std::int64_t processedAtUtcMs = 0;
};

// A flight of a store with its mapped area per class name (m^2).
struct FlightSummary {
    FlightRecord record;
    int featureCount = 0;
    std::map<std::string, double> classAreasM2;
};

// "user@host" of this process, and now in UTC milliseconds: who and when processed.
std::string currentUserAtHost();
std::int64_t currentUtcMs();

// What a map tells of its flight: the time range and frame count of its footprints; processed by this user,
// now, with this Spectramap. The run's library and classifier are the caller's to add.
FlightRecord recordForMap(const SemanticMap& map, const std::string& flightId, const std::string& name);
// Hex SHA-256 of a file's bytes; throws Error naming the file when it cannot be read.
std::string sha256OfFile(const std::filesystem::path& path);

}  // namespace spectramap
