#pragma once
// Cube reading through GDAL (ENVI, GeoTIFF and every other raster GDAL opens). Use readCube() instead.
#include <filesystem>

#include "cube/cubereader.h"

namespace spectramap {

// recycled: a cube whose buffer is reused when it has the file's size and type (moved from then).
Cube readCubeWithGdal(const std::filesystem::path& path, Cube* recycled = nullptr);
CubeInfo readCubeInfoWithGdal(const std::filesystem::path& path);

}  // namespace spectramap
