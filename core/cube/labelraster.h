#pragma once
// A class label image (0 = unknown/unlabelled) with its categories, as written for classification results and
// ground truth: GeoTIFF with a colour table and category names, or an ENVI classification file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cube/cubemetadata.h"
#include "cube/labelimage.h"
#include "util/colour.h"

namespace spectramap {

struct LabelCategory {
    int value = 0;  // the label value in the raster
    std::string name;
    Rgb8 colour;
};

// The label image with what its file says about it: category names and colours, and where it lies.
struct LabelRaster : LabelImage {
    std::vector<LabelCategory> categories;
    GeoReference geo;
    std::size_t noDataPixels = 0;  // pixels read as 0 (unlabelled) because they held NaN or the no-data value

    LabelRaster() = default;
    explicit LabelRaster(LabelImage image) : LabelImage(std::move(image)) {}
    const LabelCategory* category(int value) const;
};

// GeoTIFF for .tif/.tiff (uint8 when every label fits, else uint16), ENVI classification otherwise. Atomic.
void writeLabelRaster(const LabelRaster& raster, const std::filesystem::path& path);
// Reads any single-band integer raster GDAL opens, and Float32/Float64 rasters holding whole numbers (as many
// tools write labels). Every value must be a whole number in 0-65535, else an Error naming the file, a pixel
// and its value; NaN and the raster's no-data value read as 0 (unlabelled, counted in noDataPixels).
// Categories come from the GDAL category names/colour table (GeoTIFF) or the ENVI "class names"/"class
// lookup" header fields; where those give no names, from the names writeLabelRaster embeds in a GeoTIFF (for
// a file without its .aux.xml) or a raster attribute table.
LabelRaster readLabelRaster(const std::filesystem::path& path);

}  // namespace spectramap
