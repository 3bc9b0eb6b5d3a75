// Every export of the semantic map read back with GDAL/OGR: layers, CRS, counts, attributes, validity.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <QFile>
#include <QXmlStreamReader>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "cube/labelraster.h"
#include "errors.h"
#include "export/mapexport.h"
#include "export/mapimport.h"
#include "map/mapevaluation.h"
#include "map/semanticmap.h"
#include "testdata.h"
#include "util/error.h"

using namespace spectramap;

namespace {

constexpr double kE0 = 750000, kN0 = 3390000;  // zone 14N, near the demo site

OGRPolygon rect(double x0, double y0, double x1, double y1) {
    OGRPolygon p;
    auto* r = new OGRLinearRing();
    r->addPoint(kE0 + x0, kN0 + y0);
    r->addPoint(kE0 + x1, kN0 + y0);
    r->addPoint(kE0 + x1, kN0 + y1);
    r->addPoint(kE0 + x0, kN0 + y1);
    r->addPoint(kE0 + x0, kN0 + y0);
    p.addRingDirectly(r);
    return p;
}

MapFootprint frame(int id, double cx) {
    MapFootprint f;
    f.frameId = id;
    f.timeUtcMs = 1713457800000 + id * 1000;
    f.gsdM = 0.125;
    f.centre = {kE0 + cx, kN0};
    f.outline = {{kE0 + cx - 10, kN0 + 10},
                 {kE0 + cx + 10, kN0 + 10},
                 {kE0 + cx + 10, kN0 - 10},
                 {kE0 + cx - 10, kN0 - 10}};
    return f;
}

// Two frames: grass everywhere but a pond across the seam and a tarp in frame 0.
OGRPolygon minus(const OGRPolygon& a, const std::vector<OGRPolygon>& holes) {
    std::unique_ptr<OGRGeometry> g(a.clone());
    for (const OGRPolygon& h : holes) g.reset(g->Difference(&h));
    return *g->toPolygon();
}

SemanticMap sampleMap() {
    SemanticMap map(UtmZone{14, true}, {{1, "grass", "things/vegetation/grass", {0, 160, 0}},
                                        {2, "water", "things/water", {0, 0, 255}},
                                        {3, "tarp", "", {30, 60, 250}}});
    map.addFrame(frame(0, 0),
                 {{1, minus(rect(-10, -10, 10, 10), {rect(2, -2, 10, 2), rect(-8, 4, -6, 6)}), 0.2},
                  {2, rect(2, -2, 10, 2), 0.1},
                  {3, rect(-8, 4, -6, 6)}});
    map.addFrame(frame(1, 12),
                 {{1, minus(rect(2, -10, 22, 10), {rect(2, -2, 9, 2)}), 0.3}, {2, rect(2, -2, 9, 2), 0.1}});
    return map;
}

struct DatasetCloser {
    void operator()(GDALDataset* d) const { GDALClose(d); }
};
std::unique_ptr<GDALDataset, DatasetCloser> openVector(const std::filesystem::path& path) {
    GDALAllRegister();
    return std::unique_ptr<GDALDataset, DatasetCloser>(
        GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
}

int epsgOf(OGRLayer* layer) {
    const OGRSpatialReference* srs = layer->GetSpatialRef();
    if (!srs) return 0;
    OGRSpatialReference copy(*srs);
    copy.AutoIdentifyEPSG();
    const char* code = copy.GetAuthorityCode(nullptr);
    return code ? std::atoi(code) : 0;
}

void expectValidFeatures(OGRLayer* layer) {
    layer->ResetReading();
    while (OGRFeature* f = layer->GetNextFeature()) {
        EXPECT_TRUE(f->GetGeometryRef() && f->GetGeometryRef()->IsValid());
        OGRFeature::DestroyFeature(f);
    }
}

// What a QGIS QML style says: its renderer, and per category value the label and the symbol's fill colour.
struct QmlStyle {
    std::string renderer, attribute;
    std::map<std::string, std::pair<std::string, std::string>> categories;  // value -> (label, "r,g,b,a")
    std::string error;
};

QmlStyle parseQml(const QByteArray& text) {
    QmlStyle style;
    QXmlStreamReader xml(text);
    std::map<std::string, std::string> symbolOfValue, labelOfValue, colourOfSymbol;
    std::string symbol;
    while (!xml.atEnd()) {
        if (xml.readNext() != QXmlStreamReader::StartElement) continue;
        const auto a = xml.attributes();
        const QStringView name = xml.name();
        if (name == u"renderer-v2") {
            style.renderer = a.value("type").toString().toStdString();
            style.attribute = a.value("attr").toString().toStdString();
        } else if (name == u"category") {
            const std::string value = a.value("value").toString().toStdString();
            symbolOfValue[value] = a.value("symbol").toString().toStdString();
            labelOfValue[value] = a.value("label").toString().toStdString();
        } else if (name == u"symbol") {
            symbol = a.value("name").toString().toStdString();
        } else if (name == u"Option" && a.value("name") == u"color") {
            colourOfSymbol[symbol] = a.value("value").toString().toStdString();
        }
    }
    if (xml.hasError()) style.error = xml.errorString().toStdString();
    for (const auto& [value, sym] : symbolOfValue)
        style.categories[value] = {labelOfValue[value], colourOfSymbol[sym]};
    return style;
}

// The sample map's three classes, each in its library colour.
void expectClassCategories(const QmlStyle& style) {
    EXPECT_EQ(style.error, "");
    EXPECT_EQ(style.renderer, "categorizedSymbol");
    EXPECT_EQ(style.attribute, "class_id");
    ASSERT_EQ(style.categories.size(), 3u);
    EXPECT_EQ(style.categories.at("1"), std::make_pair(std::string("grass"), std::string("0,160,0,255")));
    EXPECT_EQ(style.categories.at("2"), std::make_pair(std::string("water"), std::string("0,0,255,255")));
    EXPECT_EQ(style.categories.at("3"), std::make_pair(std::string("tarp"), std::string("30,60,250,255")));
}

QByteArray readAll(const std::filesystem::path& path) {
    QFile file(QString::fromStdString(path.string()));
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

}  // namespace

TEST(Export, SampleMapIsWhatTheTestsExpect) {
    const SemanticMap map = sampleMap();
    EXPECT_EQ(map.features().size(), 3u);  // grass (with holes), one pond merged across the seam, tarp
    // The pond: x 2..6 from frame 0, 6..9 from frame 1 (the seam is at x = 6), one feature.
    EXPECT_NEAR(map.classAreasM2().at(2), 7 * 4, 1e-6);
    EXPECT_NEAR(map.classAreasM2().at(1), 32 * 20 - 28 - 4, 1e-6);
}

TEST(Export, GeoPackageHasBothLayersInUtm) {
    test::TempDir dir;
    const SemanticMap map = sampleMap();
    writeMapGeoPackage(map, dir / "map.gpkg");
    auto ds = openVector(dir / "map.gpkg");
    ASSERT_TRUE(ds);
    EXPECT_EQ(ds->GetLayerCount(), 3);  // + layer_styles
    OGRLayer* features = ds->GetLayerByName("features");
    OGRLayer* footprints = ds->GetLayerByName("footprints");
    ASSERT_TRUE(features && footprints);
    EXPECT_EQ(epsgOf(features), 32614);
    EXPECT_EQ(epsgOf(footprints), 32614);
    EXPECT_EQ(features->GetFeatureCount(), 3);
    EXPECT_EQ(footprints->GetFeatureCount(), 2);
    expectValidFeatures(features);
    features->SetAttributeFilter("class_name = 'water'");
    OGRFeature* pond = features->GetNextFeature();
    ASSERT_TRUE(pond);
    EXPECT_STREQ(pond->GetFieldAsString("colour"), "#0000ff");
    EXPECT_STREQ(pond->GetFieldAsString("frames"), "0,1");
    EXPECT_EQ(pond->GetFieldAsInteger("n_frames"), 2);
    EXPECT_NEAR(pond->GetFieldAsDouble("area_m2"), pond->GetGeometryRef()->toMultiPolygon()->get_Area(),
                1e-6);
    EXPECT_STREQ(pond->GetFieldAsString("inst_label"), "things/water");
    OGRFeature::DestroyFeature(pond);
    features->SetAttributeFilter("class_name = 'tarp'");
    OGRFeature* tarp = features->GetNextFeature();
    ASSERT_TRUE(tarp);
    EXPECT_TRUE(tarp->IsFieldNull(tarp->GetFieldIndex("mean_score")));  // no score given
    EXPECT_STREQ(tarp->GetFieldAsString("inst_label"), "things/tarp");
    OGRFeature::DestroyFeature(tarp);
    OGRFeature* fp = footprints->GetNextFeature();
    ASSERT_TRUE(fp);
    EXPECT_STREQ(fp->GetFieldAsString("time_utc"), "2024-04-18T16:30:00.000Z");
    EXPECT_DOUBLE_EQ(fp->GetFieldAsDouble("gsd_m"), 0.125);
    EXPECT_NEAR(fp->GetFieldAsDouble("area_m2"), 400, 1e-6);
    OGRFeature::DestroyFeature(fp);
}

TEST(Export, ShapefileWithPrjCpgAndShortNames) {
    test::TempDir dir;
    writeMapShapefile(sampleMap(), dir / "shp");
    for (const char* name : {"features.shp", "features.shx", "features.dbf", "features.prj", "features.cpg",
                             "footprints.shp", "footprints.prj", "footprints.cpg"})
        EXPECT_TRUE(std::filesystem::exists(dir / "shp" / name)) << name;
    int leftovers = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir / "shp"))
        leftovers += e.path().filename().string().find("partial") != std::string::npos;
    EXPECT_EQ(leftovers, 0);
    auto ds = openVector(dir / "shp" / "features.shp");
    ASSERT_TRUE(ds);
    OGRLayer* layer = ds->GetLayer(0);
    EXPECT_EQ(epsgOf(layer), 32614);
    EXPECT_EQ(layer->GetFeatureCount(), 3);
    OGRFeatureDefn* defn = layer->GetLayerDefn();
    for (int i = 0; i < defn->GetFieldCount(); ++i)
        EXPECT_LE(std::strlen(defn->GetFieldDefn(i)->GetNameRef()), 10u);
    EXPECT_GE(defn->GetFieldIndex("inst_label"), 0);
    EXPECT_GE(defn->GetFieldIndex("mean_score"), 0);
    expectValidFeatures(layer);
}

TEST(Export, GeoPackageCarriesTheClassColoursAsQgisLayerStyles) {
    test::TempDir dir;
    writeMapGeoPackage(sampleMap(), dir / "map.gpkg");
    auto ds = openVector(dir / "map.gpkg");
    ASSERT_TRUE(ds);
    OGRLayer* styles = ds->GetLayerByName("layer_styles");
    ASSERT_TRUE(styles);
    EXPECT_EQ(styles->GetGeomType(), wkbNone);
    OGRFeatureDefn* defn = styles->GetLayerDefn();
    for (const char* column :
         {"f_table_catalog", "f_table_schema", "f_table_name", "f_geometry_column", "styleName", "styleQML",
          "styleSLD", "useAsDefault", "description", "owner", "ui", "update_time"})
        EXPECT_GE(defn->GetFieldIndex(column), 0) << column;
    EXPECT_EQ(defn->GetFieldDefn(defn->GetFieldIndex("useAsDefault"))->GetSubType(), OFSTBoolean);
    EXPECT_EQ(styles->GetFeatureCount(), 2);  // one style per layer
    std::map<std::string, std::string> qmlOfTable;
    styles->ResetReading();
    while (OGRFeature* row = styles->GetNextFeature()) {
        const std::string table = row->GetFieldAsString("f_table_name");
        EXPECT_EQ(qmlOfTable.count(table), 0u) << table;
        qmlOfTable[table] = row->GetFieldAsString("styleQML");
        EXPECT_EQ(row->GetFieldAsInteger("useAsDefault"), 1) << table;
        EXPECT_STREQ(row->GetFieldAsString("f_table_schema"), "");
        OGRLayer* styled = ds->GetLayerByName(table.c_str());
        ASSERT_TRUE(styled) << table;
        // QGIS finds a layer's style by table and geometry column.
        EXPECT_STREQ(row->GetFieldAsString("f_geometry_column"), styled->GetGeometryColumn());
        EXPECT_STRNE(row->GetFieldAsString("styleName"), "");
        EXPECT_TRUE(row->IsFieldSetAndNotNull(row->GetFieldIndex("update_time")));
        OGRFeature::DestroyFeature(row);
    }
    ASSERT_EQ(qmlOfTable.count("features"), 1u);
    ASSERT_EQ(qmlOfTable.count("footprints"), 1u);
    expectClassCategories(parseQml(QByteArray::fromStdString(qmlOfTable["features"])));
    const QmlStyle footprints = parseQml(QByteArray::fromStdString(qmlOfTable["footprints"]));
    EXPECT_EQ(footprints.error, "");
    EXPECT_EQ(footprints.renderer, "singleSymbol");
}

TEST(Export, ShapefileHasAQgisStyleBesideEachLayer) {
    test::TempDir dir;
    writeMapShapefile(sampleMap(), dir / "shp");
    ASSERT_TRUE(std::filesystem::exists(dir / "shp" / "features.qml"));
    ASSERT_TRUE(std::filesystem::exists(dir / "shp" / "footprints.qml"));
    expectClassCategories(parseQml(readAll(dir / "shp" / "features.qml")));
    EXPECT_EQ(parseQml(readAll(dir / "shp" / "footprints.qml")).renderer, "singleSymbol");
    // A class the library lacks still gets a category, in its feature's colour.
    SemanticMap map(UtmZone{14, true}, {{1, "grass", "", {0, 160, 0}}});
    map.addFrame(frame(0, 0), {{1, rect(-10, -10, 0, 10)}, {7, rect(0, -10, 10, 10)}});
    writeMapShapefile(map, dir / "shp2");
    const QmlStyle style = parseQml(readAll(dir / "shp2" / "features.qml"));
    ASSERT_EQ(style.categories.size(), 2u);
    EXPECT_EQ(style.categories.at("7").first, map.findClass(7) ? map.findClass(7)->name : "class 7");
}

TEST(Export, GeoJsonIsWgs84LonLat) {
    test::TempDir dir;
    writeMapGeoJson(sampleMap(), dir / "map.geojson");
    auto ds = openVector(dir / "map.geojson");
    ASSERT_TRUE(ds);
    OGRLayer* layer = ds->GetLayer(0);
    EXPECT_EQ(layer->GetFeatureCount(), 3);
    OGREnvelope e;
    ASSERT_EQ(layer->GetExtent(&e), OGRERR_NONE);
    // 750 km east in zone 14 (central meridian -99) at 3390 km north: about -96.4 E, 30.6 N.
    EXPECT_GT(e.MinX, -97.0);
    EXPECT_LT(e.MaxX, -96.0);
    EXPECT_GT(e.MinY, 30.0);
    EXPECT_LT(e.MaxY, 31.0);
    expectValidFeatures(layer);
}

TEST(Export, KmlHasFeaturesAndFootprints) {
    test::TempDir dir;
    writeMapKml(sampleMap(), dir / "map.kml");
    auto ds = openVector(dir / "map.kml");
    ASSERT_TRUE(ds);
    OGRLayer* features = ds->GetLayerByName("features");
    OGRLayer* footprints = ds->GetLayerByName("footprints");
    ASSERT_TRUE(features && footprints);
    EXPECT_EQ(features->GetFeatureCount(), 3);
    EXPECT_EQ(footprints->GetFeatureCount(), 2);
    OGREnvelope e;
    ASSERT_EQ(features->GetExtent(&e), OGRERR_NONE);
    EXPECT_GT(e.MinX, -97.0);
    EXPECT_LT(e.MaxY, 31.0);
}

TEST(Export, ClassMosaicRasterisesTheFeatures) {
    test::TempDir dir;
    const SemanticMap map = sampleMap();
    writeClassMosaic(map, dir / "mosaic.tif", 0.5);
    const LabelRaster r = readLabelRaster(dir / "mosaic.tif");
    EXPECT_EQ(r.width, 64);  // -10..22 m
    EXPECT_EQ(r.height, 40);
    EXPECT_NE(r.geo.projectionWkt.find("32614"), std::string::npos);
    auto at = [&](double x, double y) {
        return r.at(static_cast<int>((kE0 + x - r.geo.geoTransform[0]) / 0.5),
                    static_cast<int>((kN0 + y - r.geo.geoTransform[3]) / -0.5));
    };
    EXPECT_EQ(at(0.1, 0.1), 1);
    EXPECT_EQ(at(5.1, 0.1), 2);
    EXPECT_EQ(at(-6.9, 5.1), 3);
    ASSERT_NE(r.category(2), nullptr);
    EXPECT_EQ(r.category(2)->name, "water");
}

TEST(Export, GeoPackageReadsBackAsTheSameMap) {
    test::TempDir dir;
    const SemanticMap map = sampleMap();
    const auto path = dir.path() / "map.gpkg";
    writeMapGeoPackage(map, path);
    SemanticMap back = readMapGeoPackage(path);
    EXPECT_EQ(back.zone().epsg(), map.zone().epsg());
    ASSERT_EQ(back.features().size(), map.features().size());
    for (const auto& [id, f] : map.features()) {
        const MapFeature& g = back.features().at(id);
        EXPECT_EQ(g.classId, f.classId);
        EXPECT_EQ(g.className, f.className);
        EXPECT_EQ(g.instanceLabel, f.instanceLabel);
        EXPECT_EQ(g.colour, f.colour);
        EXPECT_EQ(g.frameIds, f.frameIds);
        EXPECT_NEAR(g.areaM2, f.areaM2, 1e-9);
        EXPECT_TRUE(g.geometry.Equals(&f.geometry)) << "feature " << id;
    }
    ASSERT_EQ(back.footprints().size(), map.footprints().size());
    for (std::size_t i = 0; i < map.footprints().size(); ++i) {
        EXPECT_EQ(back.footprints()[i].frameId, map.footprints()[i].frameId);
        EXPECT_EQ(back.footprints()[i].timeUtcMs, map.footprints()[i].timeUtcMs);
        EXPECT_NEAR(back.footprints()[i].centre.eastingM, map.footprints()[i].centre.eastingM, 1e-6);
    }
    // The restored map takes further frames like the original.
    SemanticMap original = sampleMap();
    const MapFootprint next = frame(99, 60.0);
    const std::vector<FramePolygon> polygons{{1, rect(50, -10, 70, 10)}};
    original.addFrame(next, polygons);
    back.addFrame(next, polygons);
    EXPECT_EQ(back.features().size(), original.features().size());
    EXPECT_NEAR(back.classAreasM2().at(1), original.classAreasM2().at(1), 1e-6);
}

// Over a terrain a footprint is the frame border's ground path (many vertices where the ground bends): it
// reads back vertex for vertex, and its centre (not stored) from its area, not from where vertices crowd.
TEST(Export, TerrainFootprintReadsBackWithItsOutlineAndCentre) {
    test::TempDir dir;
    SemanticMap map(UtmZone{14, true}, {{1, "grass", "", {0, 160, 0}}});
    MapFootprint bowed = frame(0, 0);
    // The south edge bends 1 m north at its middle, 20 vertices along it (east to west, the ring clockwise).
    std::vector<UtmPoint> outline(bowed.outline.begin(), bowed.outline.begin() + 3);
    for (int k = 1; k <= 20; ++k) {
        const double t = k / 21.0;
        outline.push_back({kE0 + 10 - 20 * t, kN0 - 10 + std::sin(M_PI * t)});
    }
    outline.push_back(bowed.outline[3]);
    bowed.outline = outline;
    OGRPolygon whole = bowed.polygon();
    map.addFrame(bowed, {{1, whole, 0.2}});
    const auto path = dir.path() / "map.gpkg";
    writeMapGeoPackage(map, path);
    const SemanticMap back = readMapGeoPackage(path);
    ASSERT_EQ(back.footprints().size(), 1u);
    const MapFootprint& read = back.footprints()[0];
    ASSERT_EQ(read.outline.size(), outline.size());
    for (std::size_t i = 0; i < outline.size(); ++i) {
        EXPECT_NEAR(read.outline[i].eastingM, outline[i].eastingM, 1e-9) << i;
        EXPECT_NEAR(read.outline[i].northingM, outline[i].northingM, 1e-9) << i;
    }
    // The vertices' mean lies 7.8 m south, by the bent edge; the centroid 0.3 m north of the frame centre.
    EXPECT_NEAR(read.centre.eastingM, kE0, 1e-6);
    EXPECT_NEAR(read.centre.northingM, kN0, 0.5);
    // Flat ground's 4 corners: their mean, as always.
    SemanticMap flat(UtmZone{14, true}, {{1, "grass", "", {0, 160, 0}}});
    MapFootprint tilted = frame(1, 0);
    tilted.outline[0].eastingM -= 4;  // a trapezoid: wider in the north
    tilted.outline[1].eastingM += 4;
    flat.addFrame(tilted, {});
    writeMapGeoPackage(flat, dir.path() / "flat.gpkg");
    const MapFootprint readFlat = readMapGeoPackage(dir.path() / "flat.gpkg").footprints().at(0);
    EXPECT_NEAR(readFlat.centre.eastingM, kE0, 1e-6);
    EXPECT_NEAR(readFlat.centre.northingM, kN0, 1e-6);
}

TEST(Export, ReadingAFileThatIsNoMapNamesIt) {
    test::TempDir dir;
    const auto path = dir.path() / "other.gpkg";
    EXPECT_THROW(readMapGeoPackage(path), Error);
    writeMapGeoJson(sampleMap(), dir.path() / "map.geojson");
    // A GeoJSON is no map GeoPackage: the error names the file.
    EXPECT_TRUE(
        test::contains(test::errorOf([&] { readMapGeoPackage(dir.path() / "map.geojson"); }), "map.geojson"));
}

// A map is read only from a regular GeoPackage: an OGR VRT (which can read any file), a FIFO (which would
// block the open), a folder and another vector format are refused by name, by the map reader and by the
// map evaluation alike.
TEST(Export, MapReadersOpenOnlyARegularGeoPackage) {
    test::TempDir dir;
    const SemanticMap map = sampleMap();
    writeMapGeoPackage(map, dir.path() / "map.gpkg");
    namespace fs = std::filesystem;
    const fs::path vrt = dir.path() / "map.vrt";
    std::ofstream(vrt) << ("<OGRVRTDataSource><OGRVRTLayer name=\"features\"><SrcDataSource>" +
                           (dir.path() / "map.gpkg").string() +
                           "</SrcDataSource></OGRVRTLayer></OGRVRTDataSource>\n");
    const fs::path fifo = dir.path() / "fifo.gpkg";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    fs::create_directory(dir.path() / "folder.gpkg");
    writeMapGeoJson(map, dir.path() / "map.geojson");
    LabelRaster truth;
    truth.width = truth.height = 2;
    truth.labels.assign(4, 0);
    truth.geo.hasGeoTransform = true;
    truth.geo.geoTransform = {0, 1, 0, 2, 0, -1};
    const std::vector<std::pair<fs::path, std::string>> cases{
        {vrt, "is an OGR virtual vector file (VRT), which is not accepted"},
        {fifo, "is a FIFO (named pipe), not a regular file"},
        {dir.path() / "folder.gpkg", "is a folder, not a regular file"},
        {dir.path() / "map.geojson", "is a GeoJSON file, not a map GeoPackage"}};
    for (const auto& item : cases) {  // no structured binding: clang 14 cannot capture one in a lambda
        const fs::path& path = item.first;
        const std::string& expected = item.second;
        const std::string read = test::errorOf([&] { readMapGeoPackage(path); });
        EXPECT_TRUE(test::contains(read, path.string() + ": " + expected)) << read;
        const std::string evaluated = test::errorOf([&] { evaluateMap(path, truth); });
        EXPECT_TRUE(test::contains(evaluated, path.string() + ": " + expected)) << evaluated;
    }
    EXPECT_EQ(readMapGeoPackage(dir.path() / "map.gpkg").features().size(), map.features().size());
}
