#pragma once
// Opens a vector file a user named (a map GeoPackage to go on from or to evaluate) so that it reads that
// file and nothing else: the path passes the user-file gate (inputfile.h: a regular local file, no /vsi
// path, no FIFO or folder), and OGR may only use the drivers named. An OGR VRT is refused by name: it can
// make OGR read any other file (or a database, or a URL).
#include <filesystem>
#include <string>
#include <vector>

#include "util/gdalsupport.h"

namespace spectramap {

// The vector formats Spectramap writes: what a refusal names when a file is one of them but not one the
// reader takes.
inline const std::vector<std::string> kWrittenVectorDrivers{"GPKG", "ESRI Shapefile", "GeoJSON", "KML"};

// Opens path read-only with only `drivers`; expected says what is wanted, for the messages ("a map
// GeoPackage written by process"). Throws Error naming the file otherwise.
gdal::DatasetPtr openUserVector(const std::filesystem::path& path, const std::vector<std::string>& drivers,
                                const std::string& expected);

}  // namespace spectramap
