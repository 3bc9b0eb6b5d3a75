// The whole pipeline on the synthetic demo flight: outputs read back with OGR, agreement with the truth
// raster, and bad frames named (or skipped with keepGoing).
#include <gtest/gtest.h>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "demo/demoflight.h"
#include "export/mapexport.h"
#include "geo/rastergeoreference.h"
#include "map/mapevaluation.h"
#include "pipeline/flightprocessor.h"
#include "plugin/pluginregistry.h"
#include "segment/areafilter.h"
#include "segment/regionvectorwriter.h"
#include "testdata.h"
#include "util/error.h"

using namespace spectramap;

namespace {

// The default demo flight (6 frames of 200 x 200 px, 164 bands), generated once for the suite.
class ProcessDemo : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new test::TempDir();
        demo_ = new DemoFlightResult(generateDemoFlight(DemoFlightOptions{}, dir_->path() / "demo"));
    }
    static void TearDownTestSuite() {
        delete demo_;
        delete dir_;
    }
    static PipelineOptions gridOptions() {
        PipelineOptions options;
        options.headingReference = HeadingReference::GridNorth;  // misreads the demo's true-north headings
        return options;
    }
    static test::TempDir* dir_;
    static DemoFlightResult* demo_;
};
test::TempDir* ProcessDemo::dir_ = nullptr;
DemoFlightResult* ProcessDemo::demo_ = nullptr;

}  // namespace

TEST_F(ProcessDemo, StitchedMapAgreesWithTruth) {
    const PluginRegistry registry;
    PipelineOptions options;
    options.segment.minAreaM2 = 0.1;  // as the README's and quickstart's run
    const ProcessResult result = processFlight(demo_->flight, demo_->library, registry, options);
    EXPECT_EQ(result.failedFrames(), 0);
    ASSERT_EQ(result.map.footprints().size(), 6u);
    EXPECT_EQ(result.map.zone().epsg(), 32614);
    for (const auto& [id, f] : result.map.features()) {
        EXPECT_TRUE(f.geometry.IsValid()) << id;
        EXPECT_FALSE(f.frameIds.empty());
        EXPECT_TRUE(std::isfinite(f.meanScore)) << id;
    }
    const std::filesystem::path gpkg = dir_->path() / "map.gpkg";
    writeMapGeoPackage(result.map, gpkg);

    const LabelRaster truth = readLabelRaster(demo_->truthFile);
    const MapEvaluation e = evaluateMap(gpkg, truth);
    // The workstation compares the map in memory: the same figures as from the file.
    const MapEvaluation inMemory = evaluateMap(result.map, truth);
    EXPECT_DOUBLE_EQ(inMemory.accuracy, e.accuracy);
    EXPECT_DOUBLE_EQ(inMemory.evaluatedAreaM2, e.evaluatedAreaM2);
    EXPECT_DOUBLE_EQ(inMemory.edgeErrorMeanM, e.edgeErrorMeanM);
    EXPECT_DOUBLE_EQ(inMemory.edgeErrorP90M, e.edgeErrorP90M);
    ASSERT_EQ(inMemory.classes.size(), e.classes.size());
    for (std::size_t i = 0; i < e.classes.size(); ++i) {
        EXPECT_EQ(inMemory.classes[i].name, e.classes[i].name);
        EXPECT_DOUBLE_EQ(inMemory.classes[i].iou, e.classes[i].iou);
        EXPECT_DOUBLE_EQ(inMemory.classes[i].mapAreaM2, e.classes[i].mapAreaM2);
    }
    std::map<std::string, double> iou;
    for (const ClassAgreement& c : e.classes) iou[c.name] = c.iou;
    // The bar: IoU >= 0.9 for the large classes (measured: grass 0.968, concrete 0.986, water 0.991,
    // crop 0.912, bare soil 0.920; the small tarp 0.934 and wood pile 0.966 are not held to it).
    for (const char* large : {"grass", "concrete", "water", "crop", "bare soil"})
        EXPECT_GE(iou[large], 0.9) << large;
    EXPECT_GT(e.accuracy, 0.95);
    const double gsdM = result.map.footprints().front().gsdM;
    EXPECT_NEAR(gsdM, 2 * 40 * std::tan(17.5 * M_PI / 180) / 200, 1e-9);
    EXPECT_LT(e.edgeErrorMeanM, 2 * gsdM);
    EXPECT_LT(e.edgeErrorP90M, 2 * gsdM);

    // Read back with OGR: the layers, the counts, the CRS.
    GDALAllRegister();
    GDALDataset* ds = GDALDataset::Open(gpkg.c_str(), GDAL_OF_VECTOR);
    ASSERT_TRUE(ds);
    OGRLayer* features = ds->GetLayerByName("features");
    ASSERT_TRUE(features);
    EXPECT_EQ(features->GetFeatureCount(), static_cast<GIntBig>(result.map.features().size()));
    EXPECT_EQ(ds->GetLayerByName("footprints")->GetFeatureCount(), 6);
    EXPECT_STREQ(features->GetSpatialRef()->GetAuthorityCode(nullptr), "32614");
    GDALClose(ds);
}

TEST_F(ProcessDemo, MapEvaluationRefusesTruthsItCannotMatch) {
    const PluginRegistry registry;
    const ProcessResult result = processFlight(demo_->flight, demo_->library, registry, PipelineOptions{});
    const LabelRaster truth = readLabelRaster(demo_->truthFile);
    const auto message = [&](const LabelRaster& t) {
        try {
            evaluateMap(result.map, t);
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    // Another CRS: the grids would not line up.
    LabelRaster otherZone = truth;
    otherZone.geo.projectionWkt = wktForEpsg(32615);
    EXPECT_NE(message(otherZone).find("UTM zone 15N but the map is in WGS 84 / UTM zone 14N"),
              std::string::npos)
        << message(otherZone);
    // Truth names that miss a map class: refused with both lists, never silently left unmapped.
    LabelRaster renamed = truth;
    for (LabelCategory& c : renamed.categories)
        if (c.name == "grass") c.name = "lawn";
    const std::string unmatched = message(renamed);
    EXPECT_NE(unmatched.find("\"grass\" not among the truth classes"), std::string::npos) << unmatched;
    EXPECT_NE(unmatched.find("\"lawn\""), std::string::npos) << unmatched;
    // No names at all: which value is which class cannot be told.
    LabelRaster unnamed = truth;
    unnamed.categories.clear();
    EXPECT_NE(message(unnamed).find("has no class names"), std::string::npos) << message(unnamed);
}

TEST_F(ProcessDemo, GridNorthReadingTurnsTheFramesByTheConvergence) {
    // The demo flight records true-north headings like real telemetry; read as grid headings the frames turn
    // by the meridian convergence (~1.28 deg here). Checks that the option is honoured.
    const PluginRegistry registry;
    PipelineOptions options;
    options.headingReference = HeadingReference::TrueNorth;
    const ProcessResult trueNorth = processFlight(demo_->flight, demo_->library, registry, options);
    const ProcessResult grid = processFlight(demo_->flight, demo_->library, registry, gridOptions());
    const UtmPoint a = trueNorth.map.footprints()[0].outline[0], b = grid.map.footprints()[0].outline[0];
    const double shiftM = std::hypot(a.eastingM - b.eastingM, a.northingM - b.northingM);
    // Corner 17.8 m from the centre, turned by ~1.28 deg: ~0.4 m.
    EXPECT_NEAR(shiftM, 17.84 * 1.28 * M_PI / 180, 0.05);
}

TEST_F(ProcessDemo, BadFrameIsNamedOrSkipped) {
    test::TempDir dir;
    std::filesystem::copy(dir_->path() / "demo", dir.path() / "demo",
                          std::filesystem::copy_options::recursive);
    Flight flight = loadFlight(dir.path() / "demo");
    // Frame 2's data file cut short.
    const std::filesystem::path cube = flight.cubePath(flight.frames[2]);
    std::filesystem::resize_file(cube, 100);
    const PluginRegistry registry;
    try {
        processFlight(flight, demo_->library, registry, PipelineOptions{});
        FAIL() << "a truncated cube went through";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("frame 2 ("), std::string::npos) << e.what();
    }
    PipelineOptions options;
    options.keepGoing = true;
    const ProcessResult result = processFlight(flight, demo_->library, registry, options);
    EXPECT_EQ(result.failedFrames(), 1);
    EXPECT_EQ(result.map.footprints().size(), 5u);
    EXPECT_FALSE(result.frames[2].ok);
    EXPECT_NE(result.frames[2].error.find("frame_002"), std::string::npos);

    // Telemetry that puts the camera underground.
    flight.frames[1].pose.heightAglM = 0;
    EXPECT_THROW(processFlight(flight, demo_->library, registry, PipelineOptions{}), Error);
}

TEST_F(ProcessDemo, VectorizedMosaicKeepsTheMosaicsCrsAndPixelAreas) {
    // What `vectorize --labels MOSAIC.tif` does with the class mosaic of a processed flight: polygons in
    // the mosaic's CRS, where its pixels are, with areas from its geotransform.
    const PluginRegistry registry;
    PipelineOptions options;
    options.segment.minAreaM2 = 0.1;
    const ProcessResult result = processFlight(demo_->flight, demo_->library, registry, options);
    test::TempDir dir;
    writeClassMosaic(result.map, dir / "mosaic.tif", 0.1);
    const LabelRaster raster = readLabelRaster(dir / "mosaic.tif");
    const std::optional<RasterGeoreference> georeference =
        rasterGeoreference(raster.geo, raster.width, raster.height);
    ASSERT_TRUE(georeference);
    EXPECT_NEAR(georeference->pixelAreaM2, 0.01, 1e-12);
    const std::vector<Region> regions = extractFilteredRegions(raster.image(), 0).map.toRegions();
    RegionVectorOptions vectorOptions;
    vectorOptions.categories = raster.categories;
    vectorOptions.pixelAreaM2 = georeference->pixelAreaM2;
    vectorOptions.georeference = georeference;
    writeRegionsGeoPackage(dir / "mosaic.gpkg", regions, vectorOptions);

    GDALAllRegister();
    std::unique_ptr<GDALDataset> ds(GDALDataset::Open((dir / "mosaic.gpkg").c_str(), GDAL_OF_VECTOR));
    ASSERT_TRUE(ds);
    OGRLayer* layer = ds->GetLayerByName("regions");
    ASSERT_TRUE(layer);
    ASSERT_TRUE(layer->GetSpatialRef());
    OGRSpatialReference rasterCrs;
    ASSERT_EQ(rasterCrs.importFromWkt(raster.geo.projectionWkt.c_str()), OGRERR_NONE);
    EXPECT_TRUE(layer->GetSpatialRef()->IsSame(&rasterCrs));
    EXPECT_STREQ(layer->GetSpatialRef()->GetAuthorityCode(nullptr), "32614");
    const auto& t = raster.geo.geoTransform;
    const double west = t[0], north = t[3], east = t[0] + raster.width * t[1],
                 south = t[3] + raster.height * t[5];
    double totalM2 = 0;
    std::int64_t pixels = 0;
    for (auto& feature : *layer) {
        const OGRGeometry* g = feature->GetGeometryRef();
        ASSERT_TRUE(g);
        OGREnvelope e;
        g->getEnvelope(&e);
        EXPECT_GE(e.MinX, west - 1e-6);
        EXPECT_LE(e.MaxX, east + 1e-6);
        EXPECT_GE(e.MinY, south - 1e-6);
        EXPECT_LE(e.MaxY, north + 1e-6);
        const double areaM2 = g->toPolygon()->get_Area();
        const GIntBig count = feature->GetFieldAsInteger64("pixel_area");
        EXPECT_NEAR(areaM2, count * 0.01, 1e-6 * std::max(1.0, areaM2));
        EXPECT_NEAR(feature->GetFieldAsDouble("area_m2"), areaM2, 1e-6 * std::max(1.0, areaM2));
        totalM2 += areaM2;
        pixels += count;
    }
    EXPECT_EQ(pixels, static_cast<std::int64_t>(raster.width) * raster.height);
    EXPECT_NEAR(totalM2, (east - west) * (north - south), 1e-3);
}
