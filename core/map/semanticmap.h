#pragma once
// The stitched semantic map (the paper's Section III-C): class features in the map CRS (UTM metres), built
// one frame at a time.
//
// Ownership rule: where footprints overlap, a ground point takes its class from the frame whose centre is
// nearest to it (among the frames that see it). Adding frame n therefore computes its cell: its footprint
// minus, for every earlier overlapping frame j, the part of j's footprint that is nearer to j's centre than
// to n's (a half-plane clip of a convex quadrilateral, done exactly by hand). The new frame's polygons are
// clipped to that cell, the cell is cut out of the existing features, and same-class polygons that touch
// or overlap are unioned into one feature. Cell and cut use the same geometry, so seams get neither gaps
// nor double cover; floating-point crumbs of GEOS overlays (parts and holes under 1e-6 m^2) are dropped.
//
// Cost per frame: a uniform grid index over feature and footprint envelopes finds what lies near the new
// footprint, so only those features are read or changed (a feature that spans the whole map still has to
// be clipped and unioned as a whole when a frame touches it).
#include <ogr_geometry.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "geo/utmzone.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

struct MapClass {
    int classId = 0;
    std::string name;
    std::string instanceLabel;  // hierarchy path; "things/<name>" when the library gives none
    Rgb8 colour;
};

struct MapFeature {
    int id = 0;
    int classId = 0;
    std::string className;
    std::string instanceLabel;
    Rgb8 colour;
    OGRMultiPolygon geometry;  // map CRS, valid
    double areaM2 = 0;
    std::set<int> frameIds;                                       // the frames it came from
    double meanScore = std::numeric_limits<double>::quiet_NaN();  // area-weighted, classifier units
};

struct MapFootprint {
    int frameId = 0;
    std::int64_t timeUtcMs = 0;
    double gsdM = 0;
    UtmPoint centre;                // the frame's ground centre (the Voronoi site)
    std::vector<UtmPoint> corners;  // convex, 4 corners in order
    OGRPolygon polygon() const;
};

// One polygon of a frame, already in map coordinates.
struct FramePolygon {
    int classId = 0;
    OGRPolygon polygon;
    double meanScore = std::numeric_limits<double>::quiet_NaN();
};

struct AddFrameStats {
    int neighbourFrames = 0;   // earlier footprints overlapping the new one
    int featuresExamined = 0;  // features the index returned near the footprint
    int featuresClipped = 0;   // features that lost ground to the new frame
    int featuresMerged = 0;    // existing features unioned with new polygons
};

class SemanticMap {
  public:
    // classes: names, labels and colours by class id (polygons of an unknown id get "class <id>").
    explicit SemanticMap(UtmZone zone, std::vector<MapClass> classes = {}, double indexCellM = 20.0);

    const UtmZone& zone() const { return zone_; }
    // Adds one frame. footprint.corners must be convex (a frame's ground quadrilateral). Throws Error for a
    // frame id already in the map.
    AddFrameStats addFrame(const MapFootprint& footprint, const std::vector<FramePolygon>& polygons);

    // A map as it was stored (read back from a GeoPackage): its footprints and features taken as they are
    // (already clipped and merged), indexed for further frames. Throws Error for repeated ids.
    static SemanticMap restore(UtmZone zone, std::vector<MapClass> classes,
                               std::vector<MapFootprint> footprints, std::vector<MapFeature> features,
                               double indexCellM = 20.0);

    const std::map<int, MapFeature>& features() const { return features_; }
    const std::vector<MapFootprint>& footprints() const { return footprints_; }
    const std::vector<MapClass>& classes() const { return classes_; }
    // New names, labels and colours for the frames still to come (a class added during a live run).
    void setClasses(std::vector<MapClass> classes) { classes_ = std::move(classes); }
    const MapClass* findClass(int classId) const;
    // Total area per class id (m^2).
    std::map<int, double> classAreasM2() const;

  private:
    using CellKey = std::int64_t;
    std::vector<CellKey> cellsOf(const OGREnvelope& envelope) const;
    void indexFeature(const MapFeature& feature);
    void unindexFeature(const MapFeature& feature);
    std::set<int> featuresNear(const OGREnvelope& envelope) const;
    std::vector<int> footprintsNear(const OGREnvelope& envelope) const;
    MapClass classFor(int classId) const;

    UtmZone zone_;
    std::vector<MapClass> classes_;
    double indexCellM_;
    std::map<int, MapFeature> features_;
    std::vector<MapFootprint> footprints_;
    std::unordered_map<CellKey, std::set<int>> featureIndex_;       // cell -> feature ids
    std::unordered_map<CellKey, std::vector<int>> footprintIndex_;  // cell -> footprint indices
    std::unordered_map<int, std::vector<CellKey>> featureCells_;    // feature id -> its cells
    int nextId_ = 1;
};

// Polygon parts of any OGR geometry (polygon, multipolygon, collection), parts and holes below minAreaM2
// dropped: the clean-up after every overlay.
OGRMultiPolygon polygonParts(const OGRGeometry* geometry, double minAreaM2 = 1e-6);

// A convex polygon clipped to the half-plane a*x + b*y <= c (Sutherland-Hodgman).
std::vector<UtmPoint> clipConvex(const std::vector<UtmPoint>& polygon, double a, double b, double c);

}  // namespace spectramap
