#pragma once
// Every format the semantic map exports to, by name, for the workstation's export dialog.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "map/semanticmap.h"

namespace spectramap {

enum class MapExportFormat { GeoPackage, Shapefile, GeoJson, Kml, ClassMosaic, Turtle };

struct MapExportFormatInfo {
    MapExportFormat format;
    std::string id;           // "gpkg", "shp", "geojson", "kml", "mosaic", "ttl"
    std::string displayName;  // "GeoPackage", ...
    std::string extension;    // ".gpkg"; empty for the Shapefile folder
    bool isFolder = false;    // Shapefile: a folder of features.shp and footprints.shp
};

const std::vector<MapExportFormatInfo>& mapExportFormats();
const MapExportFormatInfo& mapExportFormatInfo(MapExportFormat format);

struct MapExportOptions {
    double mosaicCellM = 0.1;  // class mosaic cell size on the ground
};

// Writes the map in that format (atomically, as each writer does). Throws Error naming the path.
void exportMap(const SemanticMap& map, MapExportFormat format, const std::filesystem::path& path,
               const MapExportOptions& options = {});

}  // namespace spectramap
