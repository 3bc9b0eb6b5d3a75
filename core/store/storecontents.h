#pragma once
// Everything a map store holds, read at once for a viewer (the workstation's team map): the flights with
// their areas, every flight's features and footprints, and the latest and changes layers as stored.
#include <ogr_geometry.h>

#include <string>
#include <vector>

#include "store/acrossflights.h"
#include "store/flightrecord.h"

namespace spectramap {

struct StoredFeature {
    std::string flightId;
    int classId = 0;
    std::string className;
    std::string colour;  // "#rrggbb"
    double areaM2 = 0;
    OGRMultiPolygon geometry;
};

struct StoredFootprint {
    std::string flightId;
    int frameId = 0;
    OGRMultiPolygon geometry;
};

struct StoreContents {
    int epsg = 0;                        // the store's map CRS (0: no layer yet)
    std::vector<FlightSummary> flights;  // oldest first, as MapStore::listFlights
    std::vector<StoredFeature> features;
    std::vector<StoredFootprint> footprints;
    std::vector<LatestPart> latest;
    std::vector<ClassChange> changes;  // the stored changes layer: each flight and the next newer one
};

}  // namespace spectramap
