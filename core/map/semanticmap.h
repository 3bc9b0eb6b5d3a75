#pragma once
// The stitched semantic map (the paper's Section III-C): class features in the map CRS (UTM metres), built
// one frame at a time.
//
// Ownership rule: where footprints overlap, a ground point takes its class from the frame whose centre is
// nearest to it (among the frames that see it). Adding frame n therefore computes its cell: its footprint
// minus, for every earlier overlapping frame j, the part of j's footprint that is nearer to j's centre than
// to n's (a half-plane clip: by hand for a convex outline, flat ground's quadrilateral; by GEOS for the
// non-convex outline a frame can have over a terrain, whose image edges are curves on the ground). The new
// frame's polygons are clipped to that cell, the cell is cut out of the existing features, and same-class
// polygons that touch or overlap are unioned into one feature.
//
// Seams: every overlay runs on a fixed 1 mm grid (GridOverlay; floating overlays left cuts 1e-10 m apart:
// unmerged neighbours or zero-width inlets, drawn as lines through uniform ground). The grid alone does not
// make the two sides of a cell boundary share its edge: the features are cut along it by one overlay and the
// new polygons clipped to it by another, and each rounds the crossings it makes to the grid its own way,
// bending the edge through them by up to half a step (a new polygon's own edge along the footprint's, a
// different segment a fraction of a step off, does the same). So the same-class union closes gaps narrower
// than 2 kSeamGapGridSteps grid steps, and a sliver's neighbours are those within that of it. Cell boundaries
// do not follow pixel edges, and two frames place a class edge up to a pixel or two apart, so a cut near a
// class edge that runs along the seam leaves strips a fraction of a pixel wide; and a pixel straddling two
// classes often reads as a third, so a long straight class edge gives a line of it one pixel wide ("bare
// soil" 60 m x 2.5 cm along the road) that passes the area filter. Parts narrower than kSliverWidthPx
// pixels, or left by the clip under the area filter, go to the neighbour they share the longest edge with
// (their own class when it is about as long), so no sliver stays in the map.
//
// Cost per frame: a uniform grid index over feature and footprint envelopes finds what lies near the new
// footprint, so only those features are read or changed (a feature that spans the whole map still has to
// be clipped and unioned as a whole when a frame touches it).
//
// Memory follows the work, not the input's numbers: the index cell grows (doubling, index rebuilt) so that
// no footprint spans more than kFootprintCellsAcross cells, an envelope that would still cover more than
// kMaxCellsPerEnvelope cells is kept in a short list searched every time instead, and a footprint wider
// than kMaxFootprintM is an error naming the frame (a height of 1e9 m or a FOV of 179.9 degrees).
#include <ogr_geometry.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "geo/utmzone.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

class GridOverlay;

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
    UtmPoint centre;  // the frame's ground centre (the Voronoi site)
    // The ground the frame sees: its image border on the ground, a simple ring in order (not closed). The 4
    // corners on flat ground; over a terrain the densified ground path of the image edges
    // (FrameGeoreferencer::groundOutline), which may be non-convex.
    std::vector<UtmPoint> outline;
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
    int sliversAbsorbed = 0;   // parts the clip left too thin or small, given to a neighbour
    int sliversDropped = 0;    // such parts with no neighbour along a line (unknown ground around them)
};

// A footprint SemanticMap::checkedFootprint passed: addFrame takes it without checking it again (a frame's
// footprint is checked before the frame's work is done, then added).
class CheckedFootprint {
  public:
    const MapFootprint& footprint() const { return footprint_; }

  private:
    friend class SemanticMap;
    explicit CheckedFootprint(MapFootprint footprint) : footprint_(std::move(footprint)) {}
    MapFootprint footprint_;
};

class SemanticMap {
  public:
    // classes: names, labels and colours by class id (polygons of an unknown id get "class <id>").
    explicit SemanticMap(UtmZone zone, std::vector<MapClass> classes = {}, double indexCellM = 20.0);

    const UtmZone& zone() const { return zone_; }
    // Vertices lie on this grid (metres): far finer than any GSD, coarse enough that overlays meet exactly.
    static constexpr double kGridM = 1e-3;
    // Parts narrower than this many pixels (2 area / perimeter, the width of a strip) are not kept: a line
    // one pixel wide (2A/P just under 1 px) is a mixed pixel on a class edge or a crumb of clipping; a band
    // two pixels wide (just under 2 px) is kept.
    static constexpr double kSliverWidthPx = 1.5;
    // A same-class union closes gaps narrower than twice this many grid steps: separate overlays round a
    // shared cut to the grid each their own way, so its two sides can lie up to a step and a half apart.
    static constexpr double kSeamGapGridSteps = 1.5;
    // The widest ground footprint a frame may have (its envelope's longer side, metres): beyond the flat
    // ground this camera model assumes (the Earth drops 8 m at 10 km from nadir).
    static constexpr double kMaxFootprintM = 20000.0;
    static constexpr double kFootprintCellsAcross = 16;
    static constexpr std::int64_t kMaxCellsPerEnvelope = 4096;

    // Throws Error("frame <id>: ...") for a footprint outline with non-finite or fewer than 3 vertices, one
    // that crosses itself, or one wider than kMaxFootprintM.
    static void checkFootprint(const MapFootprint& footprint);
    // The same check, the footprint kept as checked for addFrame.
    static CheckedFootprint checkedFootprint(MapFootprint footprint);

    // Adds one frame (footprint.outline: a simple ring, convex or not). A part narrower than
    // kSliverWidthPx pixels of footprint.gsdM, or one the clip to the frame's cell leaves under minAreaM2
    // (the area filter), goes to the neighbour it shares the longest boundary with. Throws Error for a frame
    // id already in the map.
    AddFrameStats addFrame(const CheckedFootprint& footprint, const std::vector<FramePolygon>& polygons,
                           double minAreaM2 = 0);
    AddFrameStats addFrame(const MapFootprint& footprint, const std::vector<FramePolygon>& polygons,
                           double minAreaM2 = 0) {
        return addFrame(checkedFootprint(footprint), polygons, minAreaM2);
    }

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
    // The index's cell (metres; grows with the footprints) and how many cells it holds.
    double indexCellM() const { return indexCellM_; }
    std::size_t indexCellCount() const { return featureIndex_.size() + footprintIndex_.size(); }

  private:
    using CellKey = std::int64_t;
    struct Piece {
        OGRPolygon polygon;
        double score;
    };
    struct Sliver {
        OGRPolygon polygon;
        int classId;
    };
    static bool isSliver(const OGRPolygon& part, double widthM, double minAreaM2);
    // The class a sliver takes (-1: none, drop it).
    int neighbourClass(const GridOverlay& grid, const Sliver& sliver,
                       const std::map<int, std::vector<Piece>>& pieces) const;
    void mergeClass(const GridOverlay& grid, int frameId, int classId, std::vector<Piece>& classPieces,
                    AddFrameStats& stats);
    // The cells an envelope covers; nullopt when they are more than kMaxCellsPerEnvelope.
    std::optional<std::vector<CellKey>> cellsOf(const OGREnvelope& envelope) const;
    // Grows the index cell for a footprint that many cells wide and rebuilds the index.
    void fitIndexTo(const OGREnvelope& footprintEnvelope);
    void indexFootprint(int index);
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
    std::set<int> wideFeatures_;                                    // too many cells: searched always
    std::vector<int> wideFootprints_;
    int nextId_ = 1;
};

// Polygon parts of any OGR geometry (polygon, multipolygon, collection), parts and holes below minAreaM2
// dropped: the clean-up after every overlay.
OGRMultiPolygon polygonParts(const OGRGeometry* geometry, double minAreaM2 = 1e-6);

// A convex polygon clipped to the half-plane a*x + b*y <= c (Sutherland-Hodgman).
std::vector<UtmPoint> clipConvex(const std::vector<UtmPoint>& polygon, double a, double b, double c);
// Whether a ring (in order, not closed) turns one way only: what clipConvex may clip exactly.
bool isConvex(const std::vector<UtmPoint>& ring);
// The part of a simple ring, convex or not, in the half-plane a*x + b*y <= c: clipConvex's exact result for
// a convex ring; otherwise the intersection with the half-plane on the grid (one polygon per piece), whose
// edges along the ring are the ring's edges on the grid, as the features cut from it have them.
OGRMultiPolygon clipToHalfPlane(const std::vector<UtmPoint>& ring, double a, double b, double c,
                                const GridOverlay& grid);

}  // namespace spectramap
