// flight import on a synthetic field flight (importcase.h): the demo flight's frames with only the camera's
// time and GPS, the drone's ULog through the frames' poses; the imported poses must be the demo's.
#include <gtest/gtest.h>

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>

#include "enviwriter.h"
#include "errors.h"
#include "geo/cameramodel.h"
#include "importcase.h"
#include "source/flightimport.h"
#include "source/telemetrycsv.h"
#include "testdata.h"
#include "util/error.h"
#include "util/inputfile.h"

namespace spectramap {
namespace {

class FlightImportCase : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new test::TempDir();
        demo_ =
            new DemoFlightResult(generateDemoFlight(test::importCaseDemoOptions(), dir_->path() / "demo"));
    }
    static void TearDownTestSuite() {
        delete demo_;
        delete dir_;
        demo_ = nullptr;
        dir_ = nullptr;
    }
    static const Flight& demo() { return demo_->flight; }
    static inline test::TempDir* dir_ = nullptr;
    static inline DemoFlightResult* demo_ = nullptr;
};

TEST_F(FlightImportCase, EstimatedOffsetGivesTheDemoPoses) {
    test::TempDir dir;
    test::writeImportCase(demo(), dir.path());
    FlightImportOptions options;
    options.flightFile = dir / "flight.json";
    const FlightImport import = importFlight(dir / "frames", dir / "log.ulg", options);

    EXPECT_TRUE(import.timeOffset.estimated);
    EXPECT_NEAR(import.timeOffset.offsetS, test::kImportCaseCameraLagS, 0.010);
    EXPECT_TRUE(import.poses.leftOut.empty()) << describeFramePoses(import.poses);
    EXPECT_EQ(import.logFormat, "PX4 ULog");
    ASSERT_EQ(import.flight.frames.size(), demo().frames.size());
    for (std::size_t i = 0; i < demo().frames.size(); ++i) {
        const FlightFrame& got = import.flight.frames[i];
        const FlightFrame& want = demo().frames[i];
        SCOPED_TRACE("frame " + std::to_string(want.id));
        EXPECT_EQ(got.id, want.id);
        EXPECT_NEAR(got.timeUtcMs, want.timeUtcMs, 10);  // GPS time
        EXPECT_LT(test::horizontalDistanceM(got.pose, want.pose), 0.01);
        EXPECT_NEAR(got.pose.altitudeM, want.pose.altitudeM, 0.01);
        EXPECT_NEAR(got.pose.heightAglM, want.pose.heightAglM, 0.01);  // flat ground at the take-off
        EXPECT_NEAR(std::remainder(got.pose.headingDeg - want.pose.headingDeg, 360.0), 0, 0.1);
        EXPECT_NEAR(got.pose.pitchDeg, 0, 0.1);
        EXPECT_NEAR(got.pose.rollDeg, 0, 0.1);
        EXPECT_EQ(got.pose.fovDeg, want.pose.fovDeg);
    }
    EXPECT_GT(import.trackLengthM, 100);
    EXPECT_EQ(import.trackStartUtcUs, demo().frames.front().timeUtcMs * 1000 - 12000000);

    // Written and read back: version 2, the import block ignored by the reader, cubes found.
    saveFlight(import.flight, options.flightFile);
    const std::string text = readUserFile(options.flightFile);
    EXPECT_TRUE(test::contains(text, "\"version\": 2"));
    EXPECT_TRUE(test::contains(text, "\"timeOffsetSource\": \"estimated\""));
    EXPECT_TRUE(test::contains(text, "\"heightSource\": \"takeoff\""));
    EXPECT_TRUE(test::contains(text, "\"logFormat\": \"PX4 ULog\""));
    const Flight loaded = loadFlight(options.flightFile);
    ASSERT_EQ(loaded.frames.size(), demo().frames.size());
    EXPECT_EQ(loaded.frames[3].pose.latitudeDeg, import.flight.frames[3].pose.latitudeDeg);
}

// A constant-height GeoTIFF in geographic coordinates over [lon0, lon1] x [lat0, lat1].
void writeFlatDem(const std::filesystem::path& path, double lon0, double lat0, double lon1, double lat1,
                  double heightM) {
    GDALAllRegister();
    GDALDataset* ds = GetGDALDriverManager()->GetDriverByName("GTiff")->Create(path.c_str(), 20, 20, 1,
                                                                               GDT_Float32, nullptr);
    ASSERT_TRUE(ds);
    double t[6] = {lon0, (lon1 - lon0) / 20, 0, lat1, 0, -(lat1 - lat0) / 20};
    ds->SetGeoTransform(t);
    OGRSpatialReference srs;
    srs.importFromEPSG(4326);
    ds->SetSpatialRef(&srs);
    std::vector<float> cells(400, static_cast<float>(heightM));
    ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 20, 20, cells.data(), 20, 20, GDT_Float32, 0, 0),
              CE_None);
    GDALClose(ds);
}

// --dem: heights above ground from the altitude minus the terrain under the camera (ground 3 m above the
// take-off here: 3 m less), the flight names the DEM; a DEM beside the flight leaves every frame out.
TEST_F(FlightImportCase, ADemGivesTheHeightsAboveItsTerrainAndTheFlightNamesIt) {
    test::TempDir dir;
    test::writeImportCase(demo(), dir.path());
    double lat0 = 90, lat1 = -90, lon0 = 180, lon1 = -180;
    for (const FlightFrame& f : demo().frames) {
        lat0 = std::min(lat0, f.pose.latitudeDeg), lat1 = std::max(lat1, f.pose.latitudeDeg);
        lon0 = std::min(lon0, f.pose.longitudeDeg), lon1 = std::max(lon1, f.pose.longitudeDeg);
    }
    const FramePose& first = demo().frames.front().pose;
    const double groundM = first.altitudeM - first.heightAglM + 3;
    writeFlatDem(dir / "dem.tif", lon0 - 0.01, lat0 - 0.01, lon1 + 0.01, lat1 + 0.01, groundM);
    FlightImportOptions options;
    options.flightFile = dir / "flight.json";
    options.demPath = dir / "dem.tif";
    const FlightImport import = importFlight(dir / "frames", dir / "log.ulg", options);
    ASSERT_EQ(import.flight.frames.size(), demo().frames.size());
    for (std::size_t i = 0; i < demo().frames.size(); ++i)
        EXPECT_NEAR(import.flight.frames[i].pose.heightAglM, demo().frames[i].pose.heightAglM - 3, 0.01);
    EXPECT_EQ(import.flight.dem, std::filesystem::path("dem.tif")) << "relative to the flight file";
    saveFlight(import.flight, options.flightFile);
    const std::string text = readUserFile(options.flightFile);
    EXPECT_TRUE(test::contains(text, "\"heightSource\": \"dem\""));
    EXPECT_EQ(loadFlight(options.flightFile).resolve(loadFlight(options.flightFile).dem), dir / "dem.tif");

    writeFlatDem(dir / "elsewhere.tif", lon1 + 1, lat1 + 1, lon1 + 1.1, lat1 + 1.1, groundM);
    options.demPath = dir / "elsewhere.tif";
    EXPECT_TRUE(test::contains(test::errorOf([&] { importFlight(dir / "frames", dir / "log.ulg", options); }),
                               "the DEM has no height under the camera"));
}

TEST_F(FlightImportCase, BoresightTiltIsWrittenAsPitchAndRollAndReadBack) {
    test::TempDir dir;
    test::writeImportCase(demo(), dir.path());
    FlightImportOptions options;
    options.timeOffsetS = test::kImportCaseCameraLagS;
    options.mounting.boresightPitchDeg = 3;
    options.mounting.boresightRollDeg = -2;
    options.flightFile = dir / "flight.json";
    const FlightImport import = importFlight(dir / "frames", dir / "log.ulg", options);
    ASSERT_EQ(import.flight.frames.size(), demo().frames.size());
    EXPECT_NEAR(import.flight.frames[2].pose.pitchDeg, 3, 0.01);
    EXPECT_NEAR(import.flight.frames[2].pose.rollDeg, -2, 0.01);
    saveFlight(import.flight, options.flightFile);
    const std::string text = readUserFile(options.flightFile);
    EXPECT_TRUE(test::contains(text, "\"timeOffsetSource\": \"given\""));
    EXPECT_TRUE(test::contains(text, "\"boresightPitchDeg\": 3"));
    const Flight loaded = loadFlight(options.flightFile);
    EXPECT_NEAR(loaded.frames[2].pose.pitchDeg, 3, 0.01);
    EXPECT_NEAR(loaded.frames[2].pose.rollDeg, -2, 0.01);
    EXPECT_NEAR(CameraPose::fromFrame(loaded.frames[2].pose).pitchDeg, 3, 0.01);
}

TEST_F(FlightImportCase, GivenOffsetNeedsNoCameraGps) {
    test::TempDir dir;
    test::writeImportCase(demo(), dir.path(), false);
    FlightImportOptions options;
    EXPECT_TRUE(
        test::contains(test::errorOf([&] { importFlight(dir / "frames", dir / "log.ulg", options); }),
                       "has no GPS fixes (latitude_deg, longitude_deg) to estimate the camera clock's "
                       "offset from: give --time-offset-s"));
    options.timeOffsetS = 2.5;
    const FlightImport import = importFlight(dir / "frames", dir / "log.ulg", options);
    EXPECT_FALSE(import.timeOffset.estimated);
    ASSERT_EQ(import.flight.frames.size(), demo().frames.size());
    EXPECT_LT(test::horizontalDistanceM(import.flight.frames[5].pose, demo().frames[5].pose), 0.01);
}

TEST_F(FlightImportCase, FrameOutsideTheLogIsLeftOutOrAnErrorWhenStrict) {
    test::TempDir dir;
    test::writeImportCase(demo(), dir.path(), true, 60);
    FlightImportOptions options;
    const FlightImport import = importFlight(dir / "frames", dir / "log.ulg", options);
    EXPECT_NEAR(import.timeOffset.offsetS, test::kImportCaseCameraLagS, 0.010);
    ASSERT_EQ(import.poses.leftOut.size(), 1u);
    EXPECT_EQ(import.poses.leftOut[0].id, std::to_string(demo().frames.back().id));
    EXPECT_TRUE(test::contains(import.poses.leftOut[0].reason, "after the log"));
    EXPECT_EQ(import.flight.frames.size(), demo().frames.size() - 1);
    EXPECT_TRUE(
        test::contains(describeFramePoses(import.poses), "11 frames kept, 1 left out:\n  frame 11: "));

    options.strict = true;
    const std::string error = test::errorOf([&] { importFlight(dir / "frames", dir / "log.ulg", options); });
    EXPECT_TRUE(
        test::contains(error, "log.ulg: 1 of 12 frames are not covered by the flight log (--strict)"));
    EXPECT_TRUE(test::contains(error, "frame 11: after the log"));
}

TEST_F(FlightImportCase, OffsetTheFixesCannotTellIsRefusedWithTheReason) {
    test::TempDir dir;
    Flight few = demo();
    few.frames.resize(6);  // under the estimator's 10 fixes
    test::writeImportCase(few, dir.path());
    const std::string error =
        test::errorOf([&] { importFlight(dir / "frames", dir / "log.ulg", FlightImportOptions{}); });
    EXPECT_TRUE(test::contains(error,
                               "frames/telemetry.csv: cannot estimate the camera clock's offset to the "
                               "log's GPS time: "));
    EXPECT_TRUE(test::contains(error, "; give --time-offset-s"));
}

// A folder's record says what the values are only where the cubes' headers say it: the demo's 8-bit cubes
// say nothing (unknown, not taken for raw counts); cubes whose headers say reflectance give a reflectance
// flight, read back so.
TEST_F(FlightImportCase, AFoldersRadiometryIsWhatTheCubesHeadersSay) {
    test::TempDir dir;
    test::writeImportCase(demo(), dir.path());
    FlightImportOptions options;
    options.flightFile = dir / "flight.json";
    EXPECT_EQ(importFlight(dir / "frames", dir / "log.ulg", options).flight.radiometry.cubeValues,
              CubeValues::Unknown);

    test::TempDir reflectance;
    std::filesystem::copy(demo().file.parent_path(), reflectance / "demo",
                          std::filesystem::copy_options::recursive);
    Flight copied = demo();
    copied.file = reflectance / "demo" / demo().file.filename();
    for (const FlightFrame& frame : copied.frames) {
        std::filesystem::path header = copied.cubePath(frame);
        header.replace_extension(".hdr");
        std::ofstream(header, std::ios::app) << "data units = Reflectance\nreflectance scale factor = 255\n";
    }
    test::writeImportCase(copied, reflectance.path());
    options.flightFile = reflectance / "flight.json";
    const FlightImport import = importFlight(reflectance / "frames", reflectance / "log.ulg", options);
    EXPECT_EQ(import.flight.radiometry.cubeValues, CubeValues::Reflectance);
    saveFlight(import.flight, options.flightFile);
    const Flight loaded = loadFlight(options.flightFile);
    EXPECT_EQ(loaded.radiometry.cubeValues, CubeValues::Reflectance);
    EXPECT_EQ(loaded.radiometry.reflectanceBy, "as the cubes' headers say");
}

TEST(FlightImport, HeightAboveGroundIsTheLogsHeightOverTakeoffElseTheAltitudeDifference) {
    FramePoseResult pose;
    pose.altitudeMslM = 131;
    EXPECT_DOUBLE_EQ(heightAboveGroundM(pose, 90), 41);
    pose.heightAboveTakeoffM = 40.5;
    EXPECT_DOUBLE_EQ(heightAboveGroundM(pose, 90), 40.5);
}

TEST(FlightImport, CameraRecordNeedsOnlyCubeAndTime) {
    test::TempDir dir;
    const std::string header = "cube,time_utc\n";
    test::writeText(dir / "telemetry.csv", header + "missing.img,\n");
    EXPECT_TRUE(test::contains(test::errorOf([&] { loadCameraTelemetryCsv(dir / "telemetry.csv", 30); }),
                               "telemetry.csv: line 2: frame 0 has no 'time_utc' (every frame needs the "
                               "camera's time)"));
    test::writeText(dir / "telemetry.csv", "cube,latitude_deg\nx.img,30\n");
    EXPECT_TRUE(test::contains(test::errorOf([&] { loadCameraTelemetryCsv(dir / "telemetry.csv", 30); }),
                               "the header has no column 'time_utc' (needs cube,time_utc)"));
}

TEST(FlightImport, FramePoseTiltReachesTheCameraPose) {
    FramePose pose;
    pose.pitchDeg = 2.5;
    pose.rollDeg = -1.5;
    const CameraPose camera = CameraPose::fromFrame(pose);
    EXPECT_EQ(camera.pitchDeg, 2.5);
    EXPECT_EQ(camera.rollDeg, -1.5);
}

}  // namespace
}  // namespace spectramap
