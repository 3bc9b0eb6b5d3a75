#pragma once
// GridPolygon -> OGRPolygon (private to core: GDAL is not part of core's public interface).
#include <ogr_geometry.h>

#include <memory>

#include "geo/rastergeoreference.h"
#include "segment/gridgeometry.h"

namespace spectramap {

// Closed rings in pixel-corner coordinates, outer ring first.
std::unique_ptr<OGRPolygon> toOgrPolygon(const GridPolygon& polygon);
// The same in the raster's CRS (each vertex through the geotransform).
std::unique_ptr<OGRPolygon> toOgrPolygon(const GridPolygon& polygon, const RasterGeoreference& georeference);

}  // namespace spectramap
