#pragma once
// Exports of the semantic map through GDAL/OGR, each written atomically (temporary name, then rename).
//
// Attribute names are the same in every format and fit the Shapefile limit of 10 characters:
//   features:   feat_id, class_id, class_name, inst_label (hierarchy path), colour ("#rrggbb"), area_m2,
//               frames (ids, comma-separated), n_frames, mean_score (NaN -> null)
//   footprints: frame_id, time_utc (ISO-8601), gsd_m, area_m2
// GeoPackage and Shapefile are in the map CRS (UTM, EPSG 326zz/327zz); GeoJSON (RFC 7946) and KML in WGS 84
// longitude/latitude. KML features carry an OGR style (fill in the class colour).
#include <ogr_feature.h>

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "cube/labelraster.h"
#include "map/semanticmap.h"

namespace spectramap {

inline constexpr const char* kMapFeaturesLayer = "features";
inline constexpr const char* kMapFootprintsLayer = "footprints";
// The QGIS style table in a GeoPackage (see layerstyle.h).
inline constexpr const char* kLayerStylesTable = "layer_styles";

// The fields of the two layers in order, and one row's values (the geometry is the caller's): every vector
// export writes them, and the team map store (store/mapstore.h) after its flight_id.
struct MapFieldSpec {
    const char* name;
    OGRFieldType type;
};
const std::vector<MapFieldSpec>& mapFeatureFields();
const std::vector<MapFieldSpec>& mapFootprintFields();
void setMapFeatureFields(OGRFeature& row, const MapFeature& feature);
void setMapFootprintFields(OGRFeature& row, const MapFootprint& footprint, const OGRPolygon& polygon);
std::string hexColour(const Rgb8& colour);  // "#rrggbb"

// Layers "features" and "footprints", and their QGIS styles (class colours) in the table "layer_styles".
void writeMapGeoPackage(const SemanticMap& map, const std::filesystem::path& path);
// dir/features.shp and dir/footprints.shp (+ .shx, .dbf, .prj, .cpg UTF-8, and a QGIS style .qml with the
// class colours); dir is created when missing.
void writeMapShapefile(const SemanticMap& map, const std::filesystem::path& dir);
// The features only (GeoJSON holds one layer).
void writeMapGeoJson(const SemanticMap& map, const std::filesystem::path& path);
// Folders "features" and "footprints".
void writeMapKml(const SemanticMap& map, const std::filesystem::path& path);

// The class labels of the features on a north-up grid (geoTransform as GDAL's, in the map CRS): a cell takes
// the class of the feature covering its centre, 0 where none does.
std::vector<std::uint16_t> rasterizeFeatures(const SemanticMap& map, int width, int height,
                                             const std::array<double, 6>& geoTransform);
// The class mosaic over every footprint, cellM cells, with the classes as categories, in the map CRS.
LabelRaster classMosaic(const SemanticMap& map, double cellM);
void writeClassMosaic(const SemanticMap& map, const std::filesystem::path& path, double cellM);

// Well-known text of an EPSG code's CRS.
std::string wktForEpsg(int epsg);

}  // namespace spectramap
