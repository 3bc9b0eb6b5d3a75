#pragma once
// Polygon overlays on a fixed grid: GEOS's OverlayNG with a fixed precision model (snap-rounding), reached
// through OGR's GEOS bridge. Every result vertex lies on the grid, so two results cut along the same line
// share that edge exactly: they touch (not almost), a union dissolves the edge, and no crack or sliver of
// floating-point width is left between them. Floating overlays (OGR's Difference/Intersection) put the new
// vertices a few 1e-10 m off the cutting line, on either side, which is what left seams in the map.
//
// One instance holds one GEOS context: use it from one thread at a time.
#include <ogr_geometry.h>

#include <vector>

typedef struct GEOSPrepGeom_t GEOSPreparedGeometry;

namespace spectramap {

class GridOverlay {
  public:
    // gridM: the grid step in map units (metres), well below the ground sampling distance.
    explicit GridOverlay(double gridM);
    ~GridOverlay();
    GridOverlay(const GridOverlay&) = delete;
    GridOverlay& operator=(const GridOverlay&) = delete;

    double gridM() const { return gridM_; }
    // The polygon parts of each result; parts and holes under minAreaM2 dropped. Throw Error when GEOS fails.
    OGRMultiPolygon snap(const OGRGeometry& geometry, double minAreaM2 = 1e-6) const;
    OGRMultiPolygon intersection(const OGRGeometry& a, const OGRGeometry& b, double minAreaM2 = 1e-6) const;
    OGRMultiPolygon difference(const OGRGeometry& a, const OGRGeometry& b, double minAreaM2 = 1e-6) const;
    // The union of polygons that may overlap (a collection, a multipolygon or one polygon).
    OGRMultiPolygon unionOf(const OGRGeometry& polygons, double minAreaM2 = 1e-6) const;
    // unionOf with gaps narrower than 2 gapM closed (grown by gapM, shrunk back, mitred: corners stay put):
    // the parts of one feature cut by different overlays meet along lines that each overlay rounded its
    // own way, up to a grid step apart, which a plain union keeps as a crack or a thin hole.
    OGRMultiPolygon unionClosingGaps(const OGRGeometry& polygons, double gapM) const;
    // Length of the boundary that two polygonal geometries have in common: a's boundary within a grid step
    // and a half of b's (0 when they only meet at points). Only b's part near a is looked at, so b may be a
    // large feature.
    double sharedBoundaryM(const OGRGeometry& a, const OGRGeometry& b) const;

  private:
    friend class GridShapes;
    GEOSContextHandle_t context_ = nullptr;
    double gridM_;
};

// Shapes handed to GEOS once, for many tests of which lie within one grid step of each other ("touch", for
// results of different overlays: each rounds its own cut points, so a shared cut line can be half a step
// apart between them until a union snaps them together). Indexed (prepared) per shape on first use.
class GridShapes {
  public:
    GridShapes(const GridOverlay& grid, const std::vector<const OGRGeometry*>& shapes);
    ~GridShapes();
    GridShapes(const GridShapes&) = delete;
    GridShapes& operator=(const GridShapes&) = delete;

    bool near(std::size_t i, std::size_t k) const;

  private:
    void release();
    GEOSContextHandle_t context_;
    double gridM_;
    std::vector<GEOSGeom> geometries_;
    mutable std::vector<const GEOSPreparedGeometry*> prepared_;
};

}  // namespace spectramap
