#pragma once
// Where a raster's pixels lie, from its geotransform and CRS (what gdal_polygonize uses): pixel-corner
// coordinates (column, row) to CRS coordinates, and the ground area of one pixel for area filters and
// area attributes.
//
// Pixel area: |det| of the geotransform's 2 x 2 part in CRS units squared, in m^2 through the CRS's linear
// unit for a projected CRS (and for one with no CRS at all, whose units are taken as metres). A geographic
// CRS has no constant pixel area: it is taken at the raster's centre on the CRS's ellipsoid (meridional times
// prime-vertical radius of curvature times cos(latitude)), exact there and off by the change of cos(latitude)
// elsewhere (1e-4 over 1 km at 30 degrees).
#include <array>
#include <optional>
#include <string>

#include "cube/cubemetadata.h"

namespace spectramap {

enum class RasterCrsKind { None, Projected, Geographic, Other };

struct RasterGeoreference {
    std::array<double, 6> geoTransform{0, 1, 0, 0, 0, 1};  // GDAL's: x = t0 + col t1 + row t2, y = t3 + ...
    std::string projectionWkt;                             // empty: no CRS
    RasterCrsKind crs = RasterCrsKind::None;
    double pixelAreaM2 = 0;

    double xOf(double colPx, double rowPx) const {
        return geoTransform[0] + colPx * geoTransform[1] + rowPx * geoTransform[2];
    }
    double yOf(double colPx, double rowPx) const {
        return geoTransform[3] + colPx * geoTransform[4] + rowPx * geoTransform[5];
    }
};

// nullopt for a raster without a geotransform. Throws Error for a geotransform whose pixels have no area,
// a CRS that GDAL cannot read, or a geographic raster whose centre is not on the globe.
std::optional<RasterGeoreference> rasterGeoreference(const GeoReference& geo, int widthPx, int heightPx);

// A short name of the CRS for messages: "EPSG:32614", else its name, else "no CRS".
std::string crsLabel(const std::string& projectionWkt);

}  // namespace spectramap
