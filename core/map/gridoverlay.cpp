#include "map/gridoverlay.h"

#include <geos_c.h>

#include <memory>
#include <string>

#include "map/semanticmap.h"
#include "util/error.h"

namespace spectramap {

namespace {

// A GEOS geometry owned together with the context that made it.
class GeosGeometry {
  public:
    GeosGeometry(GEOSContextHandle_t context, GEOSGeometry* geometry) : context_(context), g_(geometry) {}
    ~GeosGeometry() {
        if (g_) GEOSGeom_destroy_r(context_, g_);
    }
    GeosGeometry(const GeosGeometry&) = delete;
    GeosGeometry& operator=(const GeosGeometry&) = delete;
    GEOSGeometry* get() const { return g_; }

  private:
    GEOSContextHandle_t context_;
    GEOSGeometry* g_;
};

GeosGeometry toGeos(GEOSContextHandle_t context, const OGRGeometry& geometry) {
    GEOSGeometry* g = geometry.exportToGEOS(context);
    if (!g) throw Error("map grid: OGR could not hand a geometry to GEOS");
    return {context, g};
}

OGRMultiPolygon polygonsOf(GEOSContextHandle_t context, GEOSGeometry* result, double minAreaM2,
                           const char* operation) {
    if (!result) throw Error(std::string("map grid: GEOS failed in the ") + operation);
    const GeosGeometry owned(context, result);
    const std::unique_ptr<OGRGeometry> back(OGRGeometryFactory::createFromGEOS(context, result));
    if (!back) throw Error(std::string("map grid: GEOS gave back no geometry from the ") + operation);
    return polygonParts(back.get(), minAreaM2);
}

}  // namespace

GridOverlay::GridOverlay(double gridM) : gridM_(gridM) {
    if (!(gridM > 0)) throw Error("map grid: the grid step must be positive");
    context_ = OGRGeometry::createGEOSContext();
    if (!context_) throw Error("map grid: GDAL was built without GEOS");
}

GridOverlay::~GridOverlay() {
    OGRGeometry::freeGEOSContext(context_);
}

OGRMultiPolygon GridOverlay::snap(const OGRGeometry& geometry, double minAreaM2) const {
    const GeosGeometry g = toGeos(context_, geometry);
    // Flags 0: snap-round the noded arrangement, so the result is valid (pointwise rounding could fold it).
    return polygonsOf(context_, GEOSGeom_setPrecision_r(context_, g.get(), gridM_, 0), minAreaM2, "snap");
}

OGRMultiPolygon GridOverlay::intersection(const OGRGeometry& a, const OGRGeometry& b,
                                          double minAreaM2) const {
    const GeosGeometry ga = toGeos(context_, a), gb = toGeos(context_, b);
    return polygonsOf(context_, GEOSIntersectionPrec_r(context_, ga.get(), gb.get(), gridM_), minAreaM2,
                      "intersection");
}

OGRMultiPolygon GridOverlay::difference(const OGRGeometry& a, const OGRGeometry& b, double minAreaM2) const {
    const GeosGeometry ga = toGeos(context_, a), gb = toGeos(context_, b);
    return polygonsOf(context_, GEOSDifferencePrec_r(context_, ga.get(), gb.get(), gridM_), minAreaM2,
                      "difference");
}

OGRMultiPolygon GridOverlay::unionOf(const OGRGeometry& polygons, double minAreaM2) const {
    const GeosGeometry g = toGeos(context_, polygons);
    return polygonsOf(context_, GEOSUnaryUnionPrec_r(context_, g.get(), gridM_), minAreaM2, "union");
}

OGRMultiPolygon GridOverlay::unionClosingGaps(const OGRGeometry& polygons, double gapM) const {
    const GeosGeometry g = toGeos(context_, polygons);
    const GeosGeometry joined(context_, GEOSUnaryUnionPrec_r(context_, g.get(), gridM_));
    if (!joined.get()) throw Error("map grid: GEOS failed in the union");
    // Mitred both ways, a corner comes back where it was; only a spike sharper than the limit is bevelled.
    const double mitreLimit = 10;
    const GeosGeometry grownBy(
        context_, GEOSBufferWithStyle_r(context_, joined.get(), gapM, 8, GEOSBUF_CAP_FLAT, GEOSBUF_JOIN_MITRE,
                                        mitreLimit));
    if (!grownBy.get()) throw Error("map grid: GEOS failed to grow a union");
    const GeosGeometry shrunk(context_,
                              GEOSBufferWithStyle_r(context_, grownBy.get(), -gapM, 8, GEOSBUF_CAP_FLAT,
                                                    GEOSBUF_JOIN_MITRE, mitreLimit));
    if (!shrunk.get()) throw Error("map grid: GEOS failed to shrink a union");
    return polygonsOf(context_, GEOSGeom_setPrecision_r(context_, shrunk.get(), gridM_, 0), 1e-6, "closing");
}

double GridOverlay::sharedBoundaryM(const OGRGeometry& a, const OGRGeometry& b) const {
    const GeosGeometry ga = toGeos(context_, a), gb = toGeos(context_, b);
    const GeosGeometry ba(context_, GEOSBoundary_r(context_, ga.get()));
    const GeosGeometry bb(context_, GEOSBoundary_r(context_, gb.get()));
    if (!ba.get() || !bb.get()) throw Error("map grid: GEOS failed to take a boundary");
    // Only b's lines near a: a feature's whole outline need not be noded against a small piece.
    OGREnvelope e;
    a.getEnvelope(&e);
    const double marginM = 2 * gridM_;
    const GeosGeometry bNearA(
        context_, GEOSClipByRect_r(context_, bb.get(), e.MinX - marginM, e.MinY - marginM, e.MaxX + marginM,
                                   e.MaxY + marginM));
    if (!bNearA.get()) throw Error("map grid: GEOS failed to clip a boundary");
    if (GEOSisEmpty_r(context_, bNearA.get())) return 0;
    // Within a grid step and a half: separate overlays round a line both sides share apart by up to that.
    const GeosGeometry band(context_, GEOSBuffer_r(context_, bNearA.get(), 1.5 * gridM_, 2));
    if (!band.get()) throw Error("map grid: GEOS failed to widen a boundary");
    const GeosGeometry common(context_, GEOSIntersection_r(context_, ba.get(), band.get()));
    double lengthM = 0;
    if (!common.get() || !GEOSLength_r(context_, common.get(), &lengthM))
        throw Error("map grid: GEOS failed to measure a shared boundary");
    return lengthM;
}

GridShapes::GridShapes(const GridOverlay& grid, const std::vector<const OGRGeometry*>& shapes)
    : context_(grid.context_), gridM_(grid.gridM_), prepared_(shapes.size(), nullptr) {
    geometries_.reserve(shapes.size());
    for (const OGRGeometry* shape : shapes) {
        geometries_.push_back(shape->exportToGEOS(context_));
        if (!geometries_.back()) {
            geometries_.pop_back();
            release();
            throw Error("map grid: OGR could not hand a geometry to GEOS");
        }
    }
}

GridShapes::~GridShapes() {
    release();
}

void GridShapes::release() {
    for (const GEOSPreparedGeometry* p : prepared_)
        if (p) GEOSPreparedGeom_destroy_r(context_, p);
    for (GEOSGeom g : geometries_) GEOSGeom_destroy_r(context_, g);
    prepared_.clear();
    geometries_.clear();
}

bool GridShapes::near(std::size_t i, std::size_t k) const {
    if (!prepared_[i]) prepared_[i] = GEOSPrepare_r(context_, geometries_[i]);
    if (!prepared_[i]) throw Error("map grid: GEOS failed to index a geometry");
    const char within = GEOSPreparedDistanceWithin_r(context_, prepared_[i], geometries_[k], gridM_);
    if (within == 2) throw Error("map grid: GEOS failed to measure a distance");
    return within == 1;
}

}  // namespace spectramap
