#pragma once
// Opens a raster a user named (a cube or a label raster) so that it reads that file and nothing else: the
// path must be a regular local file (inputfile.h), an ENVI header beside it is checked against the ENVI
// format before GDAL reads it (enviheader.h), and GDAL may only use its ENVI and GTiff drivers. A VRT is
// refused by name: it can make GDAL read any other file, or fetch one over the network.
//
// A VRT on purpose (setUserVrtAllowed, the CLI's --allow-vrt, SPECTRAMAP_ALLOW_VRT=1): every file it names
// (SourceFilename, SourceDataset) must itself pass as a user raster (a regular local file, ENVI or GeoTIFF
// or such a VRT, no /vsi path); GDAL's network access stays off.
#include <filesystem>
#include <optional>

#include "cube/enviheader.h"
#include "util/gdalsupport.h"

namespace spectramap {

struct UserRaster {
    gdal::DatasetPtr dataset;
    std::filesystem::path header;    // the ENVI header, empty for a GeoTIFF
    std::optional<EnviLayout> envi;  // the checked header fields of an ENVI file
};

// The drivers a user raster may be opened with, in the words of error messages.
inline constexpr const char* kUserRasterFormats = "ENVI data with its .hdr header, or GeoTIFF";

// Whether user rasters may be VRTs: off unless set here or SPECTRAMAP_ALLOW_VRT=1 is in the environment.
void setUserVrtAllowed(bool allowed);
bool userVrtAllowed();

// Users pick "scene.hdr" as often as the data file: for an ENVI header the data file beside it (scene.img,
// .dat, .raw, .bsq, .bil, .bip, .sli or no extension), else path itself. Error when there is none.
std::filesystem::path userRasterDataFile(const std::filesystem::path& path);
// Throws Error naming the file (the data file, or the header for header problems).
UserRaster openUserRaster(const std::filesystem::path& dataPath);

}  // namespace spectramap
