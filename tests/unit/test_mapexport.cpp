// Every export of the semantic map read back with GDAL/OGR: layers, CRS, counts, attributes, validity.
#include <gtest/gtest.h>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <cstring>
#include <filesystem>
#include <memory>

#include "cube/labelraster.h"
#include "errors.h"
#include "export/mapexport.h"
#include "export/mapimport.h"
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
    f.corners = {{kE0 + cx - 10, kN0 + 10},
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
    EXPECT_EQ(ds->GetLayerCount(), 2);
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

TEST(Export, ReadingAFileThatIsNoMapNamesIt) {
    test::TempDir dir;
    const auto path = dir.path() / "other.gpkg";
    EXPECT_THROW(readMapGeoPackage(path), Error);
    writeMapGeoJson(sampleMap(), dir.path() / "map.geojson");
    // A GeoJSON is no map GeoPackage: the error names the file.
    EXPECT_TRUE(
        test::contains(test::errorOf([&] { readMapGeoPackage(dir.path() / "map.geojson"); }), "map.geojson"));
}
