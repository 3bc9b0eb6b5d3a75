#pragma once
// Reads any cube into BIP: ENVI (BSQ/BIL/BIP), GeoTIFF with wavelength metadata and any raster GDAL opens,
// plus MATLAB v5 .mat files. Throws Error naming the file and the problem.
#include <filesystem>
#include <string>

#include "cube/cube.h"

namespace spectramap {

struct CubeReadOptions {
    std::string matVariable;  // .mat only: the variable to read (default: the largest numeric array)
};

Cube readCube(const std::filesystem::path& path, const CubeReadOptions& options = {});

// Reads only the header/metadata (dimensions in the returned cube's metadata fields, no samples): for `info`.
struct CubeInfo {
    int height = 0, width = 0, bands = 0;
    SampleType sampleType = SampleType::UInt8;
    CubeMetadata metadata;
};
CubeInfo readCubeInfo(const std::filesystem::path& path, const CubeReadOptions& options = {});

}  // namespace spectramap
