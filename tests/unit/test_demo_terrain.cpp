// The terrain demo (demo-data --terrain): its surface, frames whose pixels sample the scene where their rays
// meet the terrain, and the field record (camera telemetry, the drone's PX4 log, the DEM).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "demo/demoflight.h"
#include "demo/demoscene.h"
#include "demo/demoterrain.h"
#include "demoflightfixture.h"
#include "flightlog/flightlogreader.h"
#include "geo/framegeoreferencer.h"
#include "source/flight.h"
#include "testdata.h"
#include "util/error.h"
#include "util/utctime.h"

namespace fs = std::filesystem;
using namespace spectramap;

namespace {

DemoFlightOptions terrainOptions() {
    DemoFlightOptions options;
    options.terrain = true;
    options.frames = 12;
    options.widthPx = options.heightPx = 64;
    options.bands = 8;
    return options;
}

UtmZone demoZone() {
    return {DemoScene::origin().zone, DemoScene::origin().northernHemisphere};
}

// The scene's material under a pixel centre as a georeferencer puts it on the ground.
int materialUnder(const FrameGeoreferencer& georef, const DemoScene& scene, int x, int y) {
    const UtmPoint p = georef.toMap(x + 0.5, y + 0.5);
    return scene.material(p.eastingM - DemoScene::origin().eastingM,
                          p.northingM - DemoScene::origin().northingM);
}

}  // namespace

TEST(DemoTerrain, SurfaceHasAHillAndABankAcrossPartOfTheSite) {
    EXPECT_NEAR(demoTerrainHeightMslM(-8, -12), 94, 1e-9);   // the hill's top
    EXPECT_NEAR(demoTerrainHeightMslM(20, -40), 90, 0.01);   // the plain
    EXPECT_NEAR(demoTerrainHeightMslM(20, 30), 93, 0.01);    // on the bank
    EXPECT_NEAR(demoTerrainHeightMslM(-20, 30), 90, 0.01);   // west of where it fades out
    EXPECT_NEAR(demoTerrainHeightMslM(20, 11), 91.5, 0.01);  // half way up the step
    const DemoTerrain terrain;
    const UtmPoint top{DemoScene::origin().eastingM - 8, DemoScene::origin().northingM - 12};
    EXPECT_NEAR(*terrain.heightMslM(top), 94, 1e-9);
    EXPECT_EQ(terrain.minHeightMslM(), 90);
    EXPECT_EQ(terrain.maxHeightMslM(), 97);
}

// The terrain flight of 12 small frames, generated once for the tests that read it.
class DemoTerrainFiles : public test::GeneratedDemoFlight<terrainOptions> {};

TEST_F(DemoTerrainFiles, PixelsSampleTheSceneWhereTheirRaysMeetTheWrittenDem) {
    // The written DEM (read as any user's DEM), not the analytic surface the frames were rendered on: the
    // pipeline's view of the terrain gives the rendered material at every pixel centre but those within
    // centimetres of a material edge; flat ground at the plain's 90 m misplaces many more.
    const auto dem = std::make_shared<DemTerrain>(result().demFile, demoZone());
    const DemoScene scene(terrainOptions().seed);
    const Flight flight = loadFlight(result().flightFile);
    ASSERT_EQ(flight.dem, fs::path("dem.tif"));
    std::size_t pixels = 0, offDem = 0, offFlat = 0;
    for (std::size_t i = 0; i < result().frames.size(); ++i) {
        const DemoFramePlan& frame = result().frames[i];
        std::vector<std::uint8_t> labels;
        renderDemoFrame(terrainOptions(), frame, &labels, 1);
        const CameraModel camera = CameraModel::fromFov(64, 64, frame.fovDeg);
        const CameraPose pose = CameraPose::fromFrame(flight.frames[i].pose);
        const FrameGeoreferencer onDem(camera, pose, demoZone(), HeadingReference::TrueNorth, dem);
        CameraPose flatPose = pose;
        flatPose.heightAglM = pose.altitudeMslM.value() - DemoScene::kGroundElevationM;
        const FrameGeoreferencer onFlat(camera, flatPose, demoZone(), HeadingReference::TrueNorth);
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                const int rendered = labels[static_cast<std::size_t>(y) * 64 + x];
                ++pixels;
                offDem += materialUnder(onDem, scene, x, y) != rendered;
                offFlat += materialUnder(onFlat, scene, x, y) != rendered;
            }
    }
    EXPECT_LE(offDem, pixels / 2000) << offDem << " of " << pixels;
    EXPECT_GE(offFlat, pixels / 100) << offFlat << " of " << pixels;
}

TEST_F(DemoTerrainFiles, PosesFlyAtOneAltitudeOverTheTerrain) {
    double lowest = 1e9, highest = 0;
    for (const DemoFramePlan& f : result().frames) {
        EXPECT_DOUBLE_EQ(f.pose.altitudeM, 130);
        EXPECT_NEAR(f.pose.heightAglM, 130 - demoTerrainHeightMslM(f.eastM, f.northM), 1e-9);
        lowest = std::min(lowest, f.pose.heightAglM);
        highest = std::max(highest, f.pose.heightAglM);
    }
    EXPECT_LT(lowest, 37.5);   // over the bank
    EXPECT_GT(highest, 39.9);  // over the plain
}

TEST_F(DemoTerrainFiles, CameraRecordHoldsOnlyTimeAndGpsOnTheCameraClock) {
    std::ifstream in(result().cameraRecordFile);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "cube,time_utc,latitude_deg,longitude_deg,altitude_m");
    for (const FlightFrame& frame : result().flight.frames) {
        ASSERT_TRUE(std::getline(in, line));
        std::stringstream row(line);
        std::string cube, time, lat, lon, alt;
        std::getline(row, cube, ',');
        std::getline(row, time, ',');
        std::getline(row, lat, ',');
        std::getline(row, lon, ',');
        std::getline(row, alt, ',');
        EXPECT_EQ(cube, frame.cube.filename().string());
        EXPECT_TRUE(fs::exists(result().cameraRecordFile.parent_path() / cube));
        EXPECT_EQ(*parseUtcTime(time), frame.timeUtcMs - 2500);
        EXPECT_NEAR(std::stod(lat), frame.pose.latitudeDeg, 1e-9);
        EXPECT_NEAR(std::stod(lon), frame.pose.longitudeDeg, 1e-9);
        EXPECT_NEAR(std::stod(alt), frame.pose.altitudeM, 1e-3);
    }
    EXPECT_FALSE(std::getline(in, line));
}

TEST_F(DemoTerrainFiles, DroneLogIsAPx4LogThroughEveryFrame) {
    const FlightLog log = readFlightLog(result().logFile.string());
    EXPECT_EQ(log.format, "PX4 ULog");
    ASSERT_GT(log.positions.size(), 100u);
    EXPECT_EQ(log.attitudes.size(), log.positions.size());
    // 10 Hz, and a fix at every frame's GPS time at its pose.
    EXPECT_NEAR(double(log.lastUtcUs() - log.firstUtcUs()) / 1e5, log.positions.size(), 40);
    // The take-off on the plain (the flat-ground fallback's ground), before the hill.
    EXPECT_NEAR(log.positions.front().altitudeMslM, 90, 0.01);
    for (const FlightFrame& frame : result().flight.frames) {
        const auto at =
            std::find_if(log.positions.begin(), log.positions.end(),
                         [&](const LogPositionSample& p) { return p.timeUtcUs == frame.timeUtcMs * 1000; });
        ASSERT_NE(at, log.positions.end()) << "frame " << frame.id;
        EXPECT_NEAR(at->latitudeDeg, frame.pose.latitudeDeg, 1e-7);
        EXPECT_NEAR(at->altitudeMslM, frame.pose.altitudeM, 1e-3);
    }
}

TEST(DemoTerrain, RawModeIsRefused) {
    DemoFlightOptions options = terrainOptions();
    options.raw = true;
    EXPECT_THROW(validateDemoFlightOptions(options), Error);
}
