#pragma once
// Geometries burned onto a north-up grid with GDAL's rasterizer: a cell takes the value of the (last)
// geometry covering its centre, 0 where none does. Shared by the class mosaic and the map evaluation.
#include <ogr_geometry.h>

#include <array>
#include <cstdint>
#include <vector>

namespace spectramap {

// values[i] is burned for geometries[i]; geoTransform as GDAL's, in the geometries' CRS.
std::vector<std::uint16_t> rasterizeGeometries(const std::vector<const OGRGeometry*>& geometries,
                                               const std::vector<double>& values, int width, int height,
                                               const std::array<double, 6>& geoTransform);

}  // namespace spectramap
