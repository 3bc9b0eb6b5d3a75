#include "export/mapexportformat.h"

#include "export/mapexport.h"
#include "export/ontologyexport.h"
#include "util/error.h"

namespace spectramap {

const std::vector<MapExportFormatInfo>& mapExportFormats() {
    static const std::vector<MapExportFormatInfo> formats = {
        {MapExportFormat::GeoPackage, "gpkg", "GeoPackage", ".gpkg", false},
        {MapExportFormat::Shapefile, "shp", "ESRI Shapefile (folder)", "", true},
        {MapExportFormat::GeoJson, "geojson", "GeoJSON (WGS 84)", ".geojson", false},
        {MapExportFormat::Kml, "kml", "KML (WGS 84)", ".kml", false},
        {MapExportFormat::ClassMosaic, "mosaic", "Class mosaic GeoTIFF", ".tif", false},
        {MapExportFormat::Turtle, "ttl", "RDF Turtle (GeoSPARQL)", ".ttl", false},
    };
    return formats;
}

const MapExportFormatInfo& mapExportFormatInfo(MapExportFormat format) {
    for (const MapExportFormatInfo& info : mapExportFormats())
        if (info.format == format) return info;
    throw Error("unknown map export format");
}

void exportMap(const SemanticMap& map, MapExportFormat format, const std::filesystem::path& path,
               const MapExportOptions& options) {
    if (path.empty()) throw Error("no output path for the " + mapExportFormatInfo(format).displayName);
    switch (format) {
        case MapExportFormat::GeoPackage:
            return writeMapGeoPackage(map, path);
        case MapExportFormat::Shapefile:
            return writeMapShapefile(map, path);
        case MapExportFormat::GeoJson:
            return writeMapGeoJson(map, path);
        case MapExportFormat::Kml:
            return writeMapKml(map, path);
        case MapExportFormat::ClassMosaic:
            if (!(options.mosaicCellM > 0))
                throw Error(path.string() + ": the mosaic cell size must be positive");
            return writeClassMosaic(map, path, options.mosaicCellM);
        case MapExportFormat::Turtle:
            return writeMapTurtle(map, path);
    }
}

}  // namespace spectramap
