#pragma once
// Cube reading through GDAL (ENVI, GeoTIFF and every other raster GDAL opens). Use readCube() instead.
#include <filesystem>

#include "cube/cubereader.h"

namespace spectramap {

Cube readCubeWithGdal(const std::filesystem::path& path);
CubeInfo readCubeInfoWithGdal(const std::filesystem::path& path);

}  // namespace spectramap
