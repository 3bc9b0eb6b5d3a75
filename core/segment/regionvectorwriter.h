#pragma once
// Writes region polygons as a GeoPackage layer (atomically: a failed write leaves any old file untouched).
// Like gdal_polygonize: with a georeference the coordinates are the raster's (pixel corners through its
// geotransform) and the layer has its CRS; without one they are pixel-corner coordinates (x = column, y =
// row, y down) in GeoPackage's undefined Cartesian system.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cube/labelraster.h"
#include "geo/rastergeoreference.h"
#include "segment/regionextraction.h"

namespace spectramap {

struct RegionVectorOptions {
    std::string layerName = "regions";
    std::vector<LabelCategory> categories;           // for the class_name field (empty: names left empty)
    double pixelAreaM2 = 0.0;                        // > 0 adds area_m2 = pixel_area * pixelAreaM2
    std::optional<RasterGeoreference> georeference;  // the raster's geotransform and CRS, when it has them
};

// One feature per region: region_id, class_id, class_name, pixel_area, area_m2, parent_id, vertices, and the
// polygon (outer ring and holes).
void writeRegionsGeoPackage(const std::filesystem::path& path, const std::vector<Region>& regions,
                            const RegionVectorOptions& options = {});

}  // namespace spectramap
