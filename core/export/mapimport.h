#pragma once
// Reads a semantic map back from the GeoPackage writeMapGeoPackage wrote (layers "features" and
// "footprints"): the workstation's crash recovery, and any later session that goes on from a saved map.
#include <filesystem>

#include "map/semanticmap.h"

namespace spectramap {

// Throws Error naming the file when it is no Spectramap map GeoPackage (missing layers or fields, a CRS
// other than UTM, geometry that is not polygonal).
SemanticMap readMapGeoPackage(const std::filesystem::path& path);

}  // namespace spectramap
