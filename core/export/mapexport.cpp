#include "export/mapexport.h"

#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <memory>

#include "export/layerstyle.h"
#include "map/rasterize.h"
#include "util/atomicfile.h"
#include "util/error.h"
#include "util/gdalsupport.h"
#include "util/rastersize.h"
#include "util/utctime.h"

namespace spectramap {

namespace {

namespace fs = std::filesystem;

// Transactions make GeoPackage inserts fast; drivers without them refuse politely, which is not an error.
bool beginTransaction(OGRLayer* layer) {
    return layer->StartTransaction() == OGRERR_NONE;
}
void commitTransaction(OGRLayer* layer, bool started, const fs::path& path) {
    if (started && layer->CommitTransaction() != OGRERR_NONE)
        throwFileError(path, gdal::lastError("writing the features failed (disk full?)"));
}

void addField(OGRLayer* layer, const char* name, OGRFieldType type, const fs::path& path) {
    OGRFieldDefn field(name, type);
    if (layer->CreateField(&field) != OGRERR_NONE)
        throwFileError(path, gdal::lastError(std::string("cannot create the field ") + name));
}

OGRSpatialReference srsFor(int epsg) {
    OGRSpatialReference srs;
    if (srs.importFromEPSG(epsg) != OGRERR_NONE) throw Error("unknown CRS EPSG:" + std::to_string(epsg));
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);  // x = easting / longitude
    return srs;
}

struct TransformDeleter {
    void operator()(OGRCoordinateTransformation* ct) const { OGRCoordinateTransformation::DestroyCT(ct); }
};
using TransformPtr = std::unique_ptr<OGRCoordinateTransformation, TransformDeleter>;

// Writes one or both layers into an open dataset; toWgs84 reprojects geometries (GeoJSON, KML).
void writeLayers(GDALDataset* ds, const SemanticMap& map, const fs::path& path, bool features,
                 bool footprints, bool toWgs84, bool styles,
                 const std::vector<std::string>& layerOptions = {}) {
    const OGRSpatialReference mapSrs = srsFor(map.zone().epsg());
    const OGRSpatialReference wgs84 = srsFor(4326);
    TransformPtr transform;
    if (toWgs84) {
        transform.reset(OGRCreateCoordinateTransformation(&mapSrs, &wgs84));
        if (!transform) throwFileError(path, gdal::lastError("cannot transform to WGS 84"));
    }
    std::vector<const char*> options;
    for (const std::string& o : layerOptions) options.push_back(o.c_str());
    options.push_back(nullptr);
    // A map across the antimeridian (its UTM zone reaches past 180 degrees) is split there in longitudes, as
    // RFC 7946 asks: a polygon from 179.9 to -179.9 would otherwise span the whole globe the other way.
    const char* const wrapOptions[] = {"WRAPDATELINE=YES", nullptr};
    auto place = [&](OGRFeature& feature, const OGRGeometry& geometry) {
        if (!transform) {
            feature.SetGeometry(&geometry);
            return;
        }
        CPLErrorReset();
        OGRGeometry* g = OGRGeometryFactory::transformWithOptions(&geometry, transform.get(),
                                                                  const_cast<char**>(wrapOptions));
        if (!g) throwFileError(path, gdal::lastError("cannot reproject a geometry to WGS 84"));
        feature.SetGeometryDirectly(g);
    };
    auto commit = [&](OGRLayer* layer, OGRFeature& feature, const std::string& what) {
        if (layer->CreateFeature(&feature) != OGRERR_NONE)
            throwFileError(path, gdal::lastError("cannot write " + what));
    };
    const OGRSpatialReference* srs = toWgs84 ? &wgs84 : &mapSrs;
    if (features) {
        OGRLayer* layer = ds->CreateLayer(kMapFeaturesLayer, const_cast<OGRSpatialReference*>(srs),
                                          wkbMultiPolygon, const_cast<char**>(options.data()));
        if (!layer) throwFileError(path, gdal::lastError("cannot create the features layer"));
        for (const MapFieldSpec& field : mapFeatureFields()) addField(layer, field.name, field.type, path);
        const bool transaction = beginTransaction(layer);
        for (const auto& [id, f] : map.features()) {
            OGRFeature feature(layer->GetLayerDefn());
            setMapFeatureFields(feature, f);
            if (styles)
                feature.SetStyleString(
                    ("BRUSH(fc:" + hexColour(f.colour) + "c0);PEN(c:" + hexColour(f.colour) + ")").c_str());
            place(feature, f.geometry);
            commit(layer, feature, "feature " + std::to_string(f.id));
        }
        commitTransaction(layer, transaction, path);
    }
    if (footprints) {
        OGRLayer* layer = ds->CreateLayer(kMapFootprintsLayer, const_cast<OGRSpatialReference*>(srs),
                                          wkbPolygon, const_cast<char**>(options.data()));
        if (!layer) throwFileError(path, gdal::lastError("cannot create the footprints layer"));
        for (const MapFieldSpec& field : mapFootprintFields()) addField(layer, field.name, field.type, path);
        const bool transaction = beginTransaction(layer);
        for (const MapFootprint& fp : map.footprints()) {
            OGRFeature feature(layer->GetLayerDefn());
            const OGRPolygon polygon = fp.polygon();
            setMapFootprintFields(feature, fp, polygon);
            place(feature, polygon);
            commit(layer, feature, "footprint of frame " + std::to_string(fp.frameId));
        }
        commitTransaction(layer, transaction, path);
    }
}

// Runs after the layers are written, before the dataset is closed; sidecars it writes under the temporary
// stem are renamed with the main file.
using AfterLayers = std::function<void(GDALDataset* ds, const fs::path& tempPath)>;

void writeVector(const std::string& driver, const SemanticMap& map, const fs::path& path, bool features,
                 bool footprints, bool toWgs84, bool styles,
                 const std::vector<std::string>& layerOptions = {}, const AfterLayers& afterLayers = {}) {
    gdal::ensureInitialised();
    StagedOutput staged(path);
    {
        gdal::DatasetPtr ds = gdal::create(driver, staged.tempPath(), 0, 0, 0, GDT_Unknown);
        writeLayers(ds.get(), map, path, features, footprints, toWgs84, styles, layerOptions);
        if (afterLayers) afterLayers(ds.get(), staged.tempPath());
        gdal::closeWritten(ds, path);
    }
    staged.commit();
}

// The footprints are drawn as outlines, so the classes beneath stay visible.
constexpr Rgb8 kFootprintOutline{90, 90, 90};

std::string layerQml(const SemanticMap& map, const char* layerName) {
    return std::strcmp(layerName, kMapFeaturesLayer) == 0
               ? categorizedStyleQml(mapStyleCategories(map), "class_id")
               : outlineStyleQml(kFootprintOutline);
}

// The layer_styles table QGIS reads (and writes) in a GeoPackage: one default style per layer.
void writeGeoPackageStyles(GDALDataset* ds, const SemanticMap& map, const fs::path& path) {
    const char* options[] = {"FID=id", nullptr};
    OGRLayer* styles = ds->CreateLayer(kLayerStylesTable, nullptr, wkbNone, const_cast<char**>(options));
    if (!styles) throwFileError(path, gdal::lastError("cannot create the layer_styles table"));
    // The columns as QGIS creates them.
    struct Column {
        const char* name;
        OGRFieldType type;
        int width = 0;
        OGRFieldSubType subType = OFSTNone;
        const char* defaultValue = nullptr;
    };
    const Column columns[] = {{"f_table_catalog", OFTString, 256},
                              {"f_table_schema", OFTString, 256},
                              {"f_table_name", OFTString, 256},
                              {"f_geometry_column", OFTString, 256},
                              {"styleName", OFTString, 30},
                              {"styleQML", OFTString},
                              {"styleSLD", OFTString},
                              {"useAsDefault", OFTInteger, 0, OFSTBoolean},
                              {"description", OFTString},
                              {"owner", OFTString, 30},
                              {"ui", OFTString, 30},
                              {"update_time", OFTDateTime, 0, OFSTNone, "CURRENT_TIMESTAMP"}};
    for (const Column& column : columns) {
        OGRFieldDefn field(column.name, column.type);
        field.SetWidth(column.width);
        field.SetSubType(column.subType);
        if (column.defaultValue) field.SetDefault(column.defaultValue);
        if (styles->CreateField(&field) != OGRERR_NONE)
            throwFileError(path, gdal::lastError(std::string("cannot create the field ") + column.name));
    }
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    for (const char* layerName : {kMapFeaturesLayer, kMapFootprintsLayer}) {
        OGRLayer* layer = ds->GetLayerByName(layerName);
        if (!layer) continue;
        OGRFeature row(styles->GetLayerDefn());
        row.SetField("f_table_catalog", "");
        row.SetField("f_table_schema", "");
        row.SetField("f_table_name", layerName);
        row.SetField("f_geometry_column", layer->GetGeometryColumn());
        row.SetField("styleName", layerName);
        row.SetField("styleQML", layerQml(map, layerName).c_str());
        row.SetField("styleSLD", "");
        row.SetField("useAsDefault", 1);
        row.SetField("description", "Spectramap class colours");
        row.SetField("owner", "");
        row.SetField("ui", "");
        // GDAL's own switch for reproducible files (it stamps gpkg_contents with it too): two exports of
        // one map are then byte-equal.
        if (const char* fixedDate = CPLGetConfigOption("OGR_CURRENT_DATE", nullptr))
            row.SetField(row.GetFieldIndex("update_time"), fixedDate);
        else
            row.SetField(row.GetFieldIndex("update_time"), utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday,
                         utc.tm_hour, utc.tm_min, static_cast<float>(utc.tm_sec), 100);
        if (styles->CreateFeature(&row) != OGRERR_NONE)
            throwFileError(path, gdal::lastError(std::string("cannot write the style of ") + layerName));
    }
}

// A Shapefile's style is a sidecar "<name>.qml", staged and renamed with the .shp.
AfterLayers shapefileStyle(const SemanticMap& map, const char* layerName) {
    return [&map, layerName](GDALDataset*, const fs::path& tempPath) {
        fs::path qml = tempPath;
        qml.replace_extension(".qml");
        writeFileAtomically(qml, layerQml(map, layerName));
    };
}

}  // namespace

std::string hexColour(const Rgb8& c) {
    char text[8];
    std::snprintf(text, sizeof text, "#%02x%02x%02x", c.r, c.g, c.b);
    return text;
}

const std::vector<MapFieldSpec>& mapFeatureFields() {
    static const std::vector<MapFieldSpec> fields{
        {"feat_id", OFTInteger},   {"class_id", OFTInteger}, {"class_name", OFTString},
        {"inst_label", OFTString}, {"colour", OFTString},    {"area_m2", OFTReal},
        {"frames", OFTString},     {"n_frames", OFTInteger}, {"mean_score", OFTReal}};
    return fields;
}

const std::vector<MapFieldSpec>& mapFootprintFields() {
    static const std::vector<MapFieldSpec> fields{
        {"frame_id", OFTInteger}, {"time_utc", OFTString}, {"gsd_m", OFTReal}, {"area_m2", OFTReal}};
    return fields;
}

void setMapFeatureFields(OGRFeature& row, const MapFeature& f) {
    row.SetField("feat_id", f.id);
    row.SetField("class_id", f.classId);
    row.SetField("class_name", f.className.c_str());
    row.SetField("inst_label", f.instanceLabel.c_str());
    row.SetField("colour", hexColour(f.colour).c_str());
    row.SetField("area_m2", f.areaM2);
    std::string frames;
    for (int frame : f.frameIds) frames += (frames.empty() ? "" : ",") + std::to_string(frame);
    row.SetField("frames", frames.c_str());
    row.SetField("n_frames", static_cast<int>(f.frameIds.size()));
    if (std::isfinite(f.meanScore))
        row.SetField("mean_score", f.meanScore);
    else
        row.SetFieldNull(row.GetFieldIndex("mean_score"));
}

void setMapFootprintFields(OGRFeature& row, const MapFootprint& fp, const OGRPolygon& polygon) {
    row.SetField("frame_id", fp.frameId);
    row.SetField("time_utc", formatUtcTime(fp.timeUtcMs).c_str());
    row.SetField("gsd_m", fp.gsdM);
    row.SetField("area_m2", polygon.get_Area());
}

std::string wktForEpsg(int epsg) {
    OGRSpatialReference srs = srsFor(epsg);
    char* wkt = nullptr;
    srs.exportToWkt(&wkt);
    std::string out = wkt ? wkt : "";
    CPLFree(wkt);
    return out;
}

void writeMapGeoPackage(const SemanticMap& map, const fs::path& path) {
    writeVector("GPKG", map, path, true, true, false, false, {},
                [&](GDALDataset* ds, const fs::path&) { writeGeoPackageStyles(ds, map, path); });
}

void writeMapShapefile(const SemanticMap& map, const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throwFileError(dir, "cannot create the folder: " + ec.message());
    // One single-layer Shapefile per layer, each staged under a temporary stem and renamed with its sidecars.
    writeVector("ESRI Shapefile", map, dir / "features.shp", true, false, false, false, {"ENCODING=UTF-8"},
                shapefileStyle(map, kMapFeaturesLayer));
    writeVector("ESRI Shapefile", map, dir / "footprints.shp", false, true, false, false, {"ENCODING=UTF-8"},
                shapefileStyle(map, kMapFootprintsLayer));
}

void writeMapGeoJson(const SemanticMap& map, const fs::path& path) {
    writeVector("GeoJSON", map, path, true, false, true, false, {"RFC7946=YES", "WRITE_NAME=NO"});
}

void writeMapKml(const SemanticMap& map, const fs::path& path) {
    writeVector("KML", map, path, true, true, true, true);
}

std::vector<std::uint16_t> rasterizeFeatures(const SemanticMap& map, int width, int height,
                                             const std::array<double, 6>& geoTransform) {
    std::vector<const OGRGeometry*> geometries;
    std::vector<double> classIds;
    for (const auto& [id, f] : map.features()) {
        geometries.push_back(&f.geometry);
        classIds.push_back(f.classId);
    }
    return rasterizeGeometries(geometries, classIds, width, height, geoTransform);
}

LabelRaster classMosaic(const SemanticMap& map, double cellM) {
    if (!(cellM > 0)) throw Error("mosaic: the cell size must be positive");
    if (map.footprints().empty()) throw Error("mosaic: the map has no frames");
    OGREnvelope e;
    for (const MapFootprint& fp : map.footprints()) {
        OGREnvelope fe;
        fp.polygon().getEnvelope(&fe);
        e.Merge(fe);
    }
    const double west = std::floor(e.MinX / cellM) * cellM, north = std::ceil(e.MaxY / cellM) * cellM;
    const double widthCells = std::ceil((e.MaxX - west) / cellM),
                 heightCells = std::ceil((north - e.MinY) / cellM);
    char cell[64];
    std::snprintf(cell, sizeof cell, "%g", cellM);
    checkRasterCells(widthCells, heightCells, std::string("mosaic of ") + cell + " m cells (a larger cell?)");
    LabelRaster raster;
    raster.width = static_cast<int>(widthCells);
    raster.height = static_cast<int>(heightCells);
    raster.geo.geoTransform = {west, cellM, 0, north, 0, -cellM};
    raster.geo.hasGeoTransform = true;
    raster.geo.projectionWkt = wktForEpsg(map.zone().epsg());
    raster.labels = rasterizeFeatures(map, raster.width, raster.height, {west, cellM, 0, north, 0, -cellM});
    raster.categories.push_back({0, "unknown", Rgb8{0, 0, 0}});
    for (const MapClass& c : map.classes()) raster.categories.push_back({c.classId, c.name, c.colour});
    return raster;
}

void writeClassMosaic(const SemanticMap& map, const fs::path& path, double cellM) {
    writeLabelRaster(classMosaic(map, cellM), path);
}

}  // namespace spectramap
