#pragma once
// The map across flights: which flight is the latest at each point, and what changed between two flights.
// Pure geometry (OGR/GEOS in C++), so every back end stores the same result.
//
// Latest rule: a flight's coverage is the union of its frame footprints. Flights are taken newest first (by
// the end of their time range; ties by flight id); each keeps its features inside its coverage minus the
// coverage of every newer flight. Inside one flight the features already follow the nearest-centre rule
// (map/semanticmap.h), so at every point the newest flight that saw it speaks, through its nearest frame.
//
// Changes: on the overlap of two flights' coverages, the area where the older one mapped class a and the
// newer one class b, for every pair of different class names (same-class ground is not a change).
#include <ogr_geometry.h>

#include <cstdint>
#include <string>
#include <vector>

namespace spectramap {

struct ClassPolygons {
    int classId = 0;
    std::string className;
    std::string colour;  // "#rrggbb"
    OGRMultiPolygon geometry;
};

struct FlightGeometry {
    std::string flightId;
    std::int64_t endUtcMs = 0;
    OGRMultiPolygon coverage;
    std::vector<ClassPolygons> features;
};

struct LatestPart {
    std::string flightId;
    ClassPolygons part;
    double areaM2 = 0;
};

struct ClassChange {
    std::string fromFlight, toFlight;
    std::string fromClass, toClass;
    int fromClassId = 0, toClassId = 0;
    OGRMultiPolygon geometry;
    double areaM2 = 0;
};

std::vector<LatestPart> latestParts(const std::vector<FlightGeometry>& flights);
// older -> newer, on their overlap; empty when they do not overlap.
std::vector<ClassChange> classChanges(const FlightGeometry& older, const FlightGeometry& newer);
// classChanges of each flight and the next newer one (the order of latestParts, reversed).
std::vector<ClassChange> consecutiveChanges(const std::vector<FlightGeometry>& flights);

// The union of polygons as one multipolygon (parts under 1e-6 m^2 dropped).
OGRMultiPolygon unionOf(const std::vector<const OGRGeometry*>& geometries);

}  // namespace spectramap
