#pragma once
// A class label image (0 = unknown/unlabelled) with its categories, as written for classification results and
// ground truth: GeoTIFF with a colour table and category names, or an ENVI classification file.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cube/cubemetadata.h"
#include "util/colour.h"

namespace spectramap {

struct LabelCategory {
    int value = 0;  // the label value in the raster
    std::string name;
    Rgb8 colour;
};

struct LabelRaster {
    int width = 0;
    int height = 0;
    std::vector<std::uint16_t> labels;  // row-major, width * height
    std::vector<LabelCategory> categories;
    GeoReference geo;

    std::uint16_t at(int x, int y) const { return labels[static_cast<std::size_t>(y) * width + x]; }
    std::uint16_t& at(int x, int y) { return labels[static_cast<std::size_t>(y) * width + x]; }
    const LabelCategory* category(int value) const;
};

// GeoTIFF for .tif/.tiff (uint8 when every label fits, else uint16), ENVI classification otherwise. Atomic.
void writeLabelRaster(const LabelRaster& raster, const std::filesystem::path& path);
// Reads any single-band integer raster GDAL opens, with categories from the GDAL category names/colour table
// (GeoTIFF) or the ENVI "class names"/"class lookup" header fields; where those give no names, from the names
// writeLabelRaster embeds in a GeoTIFF (for a file without its .aux.xml) or a raster attribute table.
LabelRaster readLabelRaster(const std::filesystem::path& path);

}  // namespace spectramap
