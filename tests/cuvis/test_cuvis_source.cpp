// sources.cuvis against the fake Cuvis C API: session files (gaps, raw-only measurements, 12-bit to
// 8/16-bit), poses from GPS and the distance estimate, the simulated and the live camera (modes, references,
// timeouts, lost frames), errors carrying the SDK's message, handles freed, the plugin through the registry,
// and a live run over a session.
#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>

#include "cube/cubereader.h"
#include "cube/valueunit.h"
#include "cuvissource.h"
#include "demo/demoflight.h"
#include "errors.h"
#include "fakecuvis_control.h"
#include "pipeline/liverunner.h"
#include "plugin/pluginregistry.h"
#include "testdata.h"

namespace spectramap {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::errorOf;

void writeJson(const fs::path& path, const QJsonObject& json) {
    std::ofstream(path) << QJsonDocument(json).toJson().toStdString();
}

class Cuvis : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new test::TempDir();
        fs::create_directories(settings());
        DemoFlightOptions options;
        options.frames = 4;
        options.widthPx = options.heightPx = 24;
        options.bands = 12;
        demo_ = new DemoFlightResult(generateDemoFlight(options, dir_->path() / "demo"));
        // Frame 1 of the session is a gap; frame 3 holds raw data only.
        QJsonArray frames;
        for (std::size_t i = 0; i < demo_->flight.frames.size(); ++i) {
            const FlightFrame& f = demo_->flight.frames[i];
            QJsonObject frame{{"cube", QString::fromStdString(demo_->flight.cubePath(f).string())},
                              {"capture_time_ms", double(f.timeUtcMs)},
                              {"distance_mm", f.pose.heightAglM * 1000},
                              {"integration_ms", 10.0 + i},
                              {"stored_cube", i != 2},
                              {"gps", QJsonObject{{"latitude", f.pose.latitudeDeg},
                                                  {"longitude", f.pose.longitudeDeg},
                                                  {"altitude", f.pose.altitudeM},
                                                  {"time_ms", double(f.timeUtcMs)}}}};
            frames.append(frame);
            if (i == 0) frames.append(QJsonObject{{"dropped", true}});
        }
        writeJson(
            session(),
            {{"fake_cuvis_session", 1}, {"fps", 4}, {"frames", frames}, {"timeouts_before", QJsonArray{2}}});
        fs::create_directories(dir_->path() / "factory");
        fs::copy_file(session(), dir_->path() / "factory" / "fake_camera.json");
        writeJson(dir_->path() / "dark.cu3s", {{"fake_cuvis_session", 1}, {"value", 160}});
        writeJson(dir_->path() / "white.cu3s", {{"fake_cuvis_session", 1}, {"value", 4000}});
    }
    static void TearDownTestSuite() {
        delete demo_;
        delete dir_;
    }
    static fs::path settings() { return dir_->path() / "settings"; }
    static fs::path session() { return dir_->path() / "flight.cu3s"; }
    static SourceRequest request(SourceRequest::Target target = SourceRequest::Target::Recording) {
        SourceRequest r;
        r.target = target;
        r.path = session();
        r.timing = ReplayTiming::AsFastAsPossible;
        r.options["settings-dir"] = settings().string();
        r.options["factory-dir"] = (dir_->path() / "factory").string();
        return r;
    }
    static const Cube& demoCube(int index) {
        static std::map<int, Cube> cubes;
        if (!cubes.count(index)) cubes[index] = readCube(demo_->flight.cubePath(demo_->flight.frames[index]));
        return cubes[index];
    }
    static test::TempDir* dir_;
    static DemoFlightResult* demo_;
};
test::TempDir* Cuvis::dir_ = nullptr;
DemoFlightResult* Cuvis::demo_ = nullptr;

TEST_F(Cuvis, ReadsASessionWithItsGapsAndRawOnlyFrames) {
    auto source = cuvis::openCuvisSource(request());
    EXPECT_EQ(*source->capabilities().frameCount, 5);
    EXPECT_TRUE(source->capabilities().seekable);
    EXPECT_EQ(source->camera().widthPx, 24);
    EXPECT_EQ(source->camera().bands, 12);
    source->start();
    Frame frame;
    std::vector<int> ids;
    int demoIndex = 0;
    while (source->next(100, frame) == NextStatus::Frame) {
        ids.push_back(frame.id);
        const Cube& original = demoCube(demoIndex);
        ASSERT_EQ(frame.cube.sampleType(), SampleType::UInt8);
        ASSERT_EQ(frame.cube.byteSize(), original.byteSize());
        EXPECT_EQ(std::memcmp(frame.cube.bytes(), original.bytes(), original.byteSize()), 0)
            << "12-bit raw (DN x 16) back to 8 bits gives the recorded cube, frame " << demoIndex;
        const FlightFrame& f = demo_->flight.frames[demoIndex];
        EXPECT_DOUBLE_EQ(frame.pose.latitudeDeg, f.pose.latitudeDeg);
        EXPECT_DOUBLE_EQ(frame.pose.longitudeDeg, f.pose.longitudeDeg);
        EXPECT_DOUBLE_EQ(frame.pose.heightAglM, f.pose.heightAglM) << "the distance estimate is the height";
        EXPECT_EQ(frame.timeUtcMs, f.timeUtcMs);
        EXPECT_EQ(frame.cube.metadata().wavelengthsNm.size(), 12u);
        EXPECT_EQ(frame.integrationMs, std::optional<double>(10.0 + demoIndex)) << "the exposure time";
        ++demoIndex;
    }
    EXPECT_EQ(source->radiometry().cubeValues, CubeValues::RawCounts) << "a raw session";
    EXPECT_EQ(ids, (std::vector<int>{0, 2, 3, 4}));
    EXPECT_EQ(source->lostFrames(), 1) << "the gap in the session";
    source.reset();
    EXPECT_EQ(fakecuvis::liveHandles(), 0) << "every SDK handle freed";
}

TEST_F(Cuvis, SixteenBitKeepsTheTwelveBitValues) {
    SourceRequest r = request();
    r.depth = CubeDepth::Bits16;
    auto source = cuvis::openCuvisSource(r);
    source->start();
    Frame frame;
    ASSERT_EQ(source->next(100, frame), NextStatus::Frame);
    ASSERT_EQ(frame.cube.sampleType(), SampleType::UInt16);
    EXPECT_EQ(frame.cube.sample(3, 4, 5), demoCube(0).sample(3, 4, 5) * 16);

    Cube small(1, 3, 1, SampleType::UInt8);
    const std::uint16_t raw[3] = {4095, 5000, 17};
    cuvis::convertRaw12(raw, 3, CubeDepth::Bits8, small);
    EXPECT_EQ(small.sample(0, 0, 0), 255);
    EXPECT_EQ(small.sample(1, 0, 0), 255) << "out-of-range samples saturate";
    EXPECT_EQ(small.sample(2, 0, 0), 1);
}

TEST_F(Cuvis, ErrorsCarryTheSdkMessage) {
    SourceRequest r = request();
    r.path = dir_->path() / "none.cu3s";
    EXPECT_TRUE(contains(errorOf([&] { cuvis::openCuvisSource(r); }), "none.cu3s: no such session file"));
    r.path = dir_->path() / "demo" / "flight.json";
    const std::string message = errorOf([&] { cuvis::openCuvisSource(r); });
    EXPECT_TRUE(contains(message, "opening session"));
    EXPECT_TRUE(contains(message, "status -1"));
    EXPECT_TRUE(contains(message, "could not open session file"));
    fakecuvis::failNext("cuvis_session_file_get_mesu", "disk read error");
    EXPECT_TRUE(contains(errorOf([&] { cuvis::openCuvisSource(request()); }), "disk read error"));
    r = request();
    r.options["settings-dir"] = (dir_->path() / "other-settings").string();
    EXPECT_TRUE(contains(errorOf([&] { cuvis::openCuvisSource(r); }), "already initialised"));
    EXPECT_EQ(fakecuvis::initCalls(), 1) << "cuvis_init runs once per process";
}

TEST_F(Cuvis, AMeasurementWithoutGpsOrDistanceIsRefusedNamingIt) {
    const fs::path path = dir_->path() / "nogps.cu3s";
    const std::string cube = demo_->flight.cubePath(demo_->flight.frames[0]).string();
    writeJson(path, {{"fake_cuvis_session", 1},
                     {"frames",
                      QJsonArray{QJsonObject{{"cube", QString::fromStdString(cube)},
                                             {"gps", QJsonObject{{"latitude", 30.6}, {"longitude", -96.4}}}},
                                 QJsonObject{{"cube", QString::fromStdString(cube)}}}}});
    SourceRequest r = request();
    r.path = path;
    EXPECT_TRUE(contains(errorOf([&] { cuvis::openCuvisSource(r); }), "no distance estimate"));
    r.options["height-agl"] = "30";
    auto source = cuvis::openCuvisSource(r);
    source->start();
    Frame frame;
    ASSERT_EQ(source->next(100, frame), NextStatus::Frame);
    EXPECT_DOUBLE_EQ(frame.pose.heightAglM, 30);
    EXPECT_TRUE(contains(errorOf([&] { source->next(100, frame); }),
                         "nogps.cu3s #1: Cuvis: the measurement has no GPS"));
}

TEST_F(Cuvis, TheSimulatedCameraCapturesContinuouslyWithTimeoutsAndLostFrames) {
    SourceRequest r = request(SourceRequest::Target::SimulatedCamera);
    r.options["fps"] = "4";
    r.options["integration-ms"] = "12.5";
    auto source = cuvis::openCuvisSource(r);
    EXPECT_TRUE(source->capabilities().live);
    source->start();
    EXPECT_EQ(fakecuvis::lastOperationMode(), "internal");
    EXPECT_DOUBLE_EQ(fakecuvis::lastIntegrationTimeMs(), 12.5);
    EXPECT_DOUBLE_EQ(fakecuvis::lastFps(), 4);
    EXPECT_TRUE(fakecuvis::continuousRunning());
    Frame frame;
    std::vector<std::string> statuses;
    for (int i = 0; i < 4; ++i) statuses.push_back(nextStatusName(source->next(100, frame)));
    EXPECT_EQ(statuses, (std::vector<std::string>{"frame", "timeout", "frame", "frame"}));
    EXPECT_EQ(source->lostFrames(), 1) << "the camera skipped frame id 1";
    EXPECT_EQ(fakecuvis::lastProcessingMode(), 0);
    source->stop();
    EXPECT_FALSE(fakecuvis::continuousRunning());
    EXPECT_EQ(source->next(100, frame), NextStatus::End);
}

TEST_F(Cuvis, TheLiveCameraNeedsItsReferencesAndCalibration) {
    SourceRequest r = request(SourceRequest::Target::Camera);
    r.options["processing"] = "reflectance";
    r.options["dark"] = (dir_->path() / "dark.cu3s").string();
    EXPECT_TRUE(contains(errorOf([&] { cuvis::openCuvisSource(r); }),
                         "reflectance needs a white (option white) reference"));
    r.options["white"] = (dir_->path() / "white.cu3s").string();
    r.options["operation-mode"] = "software";
    auto source = cuvis::openCuvisSource(r);
    source->start();
    EXPECT_EQ(fakecuvis::lastOperationMode(), "software");
    Frame frame;
    ASSERT_EQ(source->next(100, frame), NextStatus::Frame);
    ASSERT_EQ(frame.cube.sampleType(), SampleType::Float32) << "reflectance comes as the SDK delivers it";
    const double dn = demoCube(0).sample(2, 2, 2);
    EXPECT_NEAR(frame.cube.sample(2, 2, 2), 10000.0 * (dn * 16 - 160) / (4000 - 160), 0.01);
    // The SDK made reflectance: the run records it and refuses to calibrate it a second time.
    EXPECT_EQ(source->radiometry().cubeValues, CubeValues::Reflectance);
    EXPECT_TRUE(contains(source->radiometry().reflectanceBy, "Cuvis SDK"));
    EXPECT_EQ(valueUnitOf(frame.cube.metadata(), frame.cube.sampleType()).reflectanceScale, 10000.0);
    {
        LiveOptions live;
        Radiometry calibrated;
        calibrated.cubeValues = CubeValues::RawCounts;
        calibrated.calibration = StoredCalibration{CalibrationMethod::WhiteReference,
                                                   {std::vector<double>(12, 0.0), std::vector<double>(12, 1e-3),
                                                    std::vector<double>(12, 0.0), std::nullopt},
                                                   {},
                                                   "test"};
        live.radiometry = calibrated;
        const PluginRegistry registry;
        SpectralLibrary library;
        const std::string error = errorOf([&] { LiveRunner runner(*source, library, registry, live); });
        EXPECT_TRUE(contains(error, "delivers reflectance already (Cuvis SDK, reflectance processing)"));
        EXPECT_TRUE(contains(error, "would apply twice"));
    }

    SourceRequest missing = request(SourceRequest::Target::Camera);
    missing.options["factory-dir"] = (dir_->path() / "nowhere").string();
    EXPECT_TRUE(contains(errorOf([&] { cuvis::openCuvisSource(missing); }), "no factory calibration in"));
    fakecuvis::failNext("cuvis_acq_cont_integration_time_set", "integration time out of range");
    auto bad = cuvis::openCuvisSource(request(SourceRequest::Target::Camera));
    EXPECT_TRUE(contains(errorOf([&] { bad->start(); }), "setting integration time"));
}

TEST_F(Cuvis, ThePluginLoadsThroughTheRegistry) {
    const PluginRegistry registry({SPECTRAMAP_FAKE_CUVIS_PLUGIN_DIR});
    ASSERT_TRUE(registry.isLoaded("sources.cuvis"));
    const auto* plugin = registry.instance<CameraSourcePlugin>("sources.cuvis");
    EXPECT_EQ(plugin->targets().size(), 3u);
    SourceRequest r = request();
    EXPECT_EQ(plugin->probe(r).targetName, "session");
    r.path = "frame.img";
    EXPECT_TRUE(contains(plugin->probe(r).reason, "not a Cuvis session file"));
}

// The settings are the plugin's declared options: the registry refuses unknown keys and bad values before
// the plugin sees the request, and fills in the declared defaults.
TEST_F(Cuvis, TheRegistryChecksTheDeclaredOptions) {
    const PluginRegistry registry({SPECTRAMAP_FAKE_CUVIS_PLUGIN_DIR});
    ASSERT_TRUE(registry.isLoaded("sources.cuvis"));
    const std::vector<SourceOptionInfo>& declared = registry.loadedRecord("sources.cuvis").sourceOptions;
    const auto processing = std::find_if(declared.begin(), declared.end(),
                                         [](const SourceOptionInfo& o) { return o.key == "processing"; });
    ASSERT_NE(processing, declared.end());
    EXPECT_EQ(processing->type, SourceOptionInfo::Type::Choice);
    EXPECT_EQ(processing->defaultValue, "raw");

    SourceRequest r = request();
    r.options["gain"] = "2";
    EXPECT_TRUE(contains(errorOf([&] { registry.openSource("sources.cuvis", r); }),
                         "source plugin 'sources.cuvis': unknown option 'gain' (it takes: settings-dir, "
                         "factory-dir, operation-mode,"));
    r = request();
    r.options["integration-ms"] = "fast";
    r.options["processing"] = "hdr";
    const std::string message = errorOf([&] { registry.openSource("sources.cuvis", r); });
    EXPECT_TRUE(contains(message, "option 'integration-ms' wants a number, not 'fast'")) << message;
    EXPECT_TRUE(
        contains(message, "option 'processing' is one of raw, dark, reflectance, radiance, not 'hdr'"))
        << message;
    auto source = registry.openSource("sources.cuvis", request());
    EXPECT_TRUE(contains(source->description(), "flight.cu3s")) << source->description();
}

TEST_F(Cuvis, LiveMappingOverASession) {
    PluginRegistry registry;
    auto source = cuvis::openCuvisSource(request());
    LiveOptions options;
    options.queueCapacity = 8;
    options.pipeline.classify.threads = 1;
    LiveRunner runner(*source, demo_->library, registry, options);
    const LiveResult result = runner.run();
    EXPECT_EQ(result.stats.received, 4);
    EXPECT_EQ(result.stats.processed, 4);
    EXPECT_EQ(result.stats.lostAtSource, 1);
    ASSERT_TRUE(result.map.has_value());
    EXPECT_EQ(result.map->footprints().size(), 4u);
    EXPECT_FALSE(result.map->features().empty());
}

}  // namespace
}  // namespace spectramap
