// sources.cuvis against the fake Cuvis C API: session files (gaps, raw-only measurements, 12-bit to
// 8/16-bit), poses from GPS and the distance estimate, the simulated and the live camera (modes, references,
// timeouts, lost frames), errors carrying the SDK's message, handles freed, the plugin through the registry,
// a live run over a session, and `flight import` of a session (its camera record, frames that name their
// measurements, processed through the plugin).
#include <gtest/gtest.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>

#include "cube/cubereader.h"
#include "cube/valueunit.h"
#include "cuvissource.h"
#include "demo/demoflight.h"
#include "errors.h"
#include "fakecuvis_control.h"
#include "importsession.h"
#include "pipeline/flightprocessor.h"
#include "pipeline/liverunner.h"
#include "pipeline/pluginsessionframes.h"
#include "pipeline/runfeedback.h"
#include "plugin/pluginregistry.h"
#include "source/flightcalibration.h"
#include "source/flightframecube.h"
#include "source/flightimport.h"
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
        // A live camera's own: the registry refuses it for a recording or a simulation.
        if (target == SourceRequest::Target::Camera)
            r.options["factory-dir"] = (dir_->path() / "factory").string();
        return r;
    }
    static fs::path demoCubePath(int index) { return demo_->flight.cubePath(demo_->flight.frames[index]); }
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
    EXPECT_TRUE(contains(message, "opening the session"));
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
                         "nogps.cu3s: measurement 1: Cuvis: the measurement has no GPS"));
}

// A caller with the poses from elsewhere (an imported flight's session frames) asks for the cubes only: a
// measurement without GPS or distance is then no error, and no pose is made up for it.
TEST_F(Cuvis, CubesOnlyReadsMeasurementsWithoutGpsOrDistance) {
    const fs::path path = dir_->path() / "cubesonly.cu3s";
    const std::string cube = demo_->flight.cubePath(demo_->flight.frames[0]).string();
    writeJson(path, {{"fake_cuvis_session", 1},
                     {"frames", QJsonArray{QJsonObject{{"cube", QString::fromStdString(cube)}},
                                           QJsonObject{{"cube", QString::fromStdString(cube)}}}}});
    SourceRequest r = request();
    r.path = path;
    EXPECT_TRUE(contains(errorOf([&] { cuvis::openCuvisSource(r); }), "has no GPS position"));
    r.cubesOnly = true;
    auto source = cuvis::openCuvisSource(r);
    source->start();
    Frame frame;
    for (int i = 0; i < 2; ++i) {
        ASSERT_EQ(source->next(100, frame), NextStatus::Frame) << "measurement " << i;
        EXPECT_EQ(frame.cube.byteSize(), demoCube(0).byteSize());
        EXPECT_EQ(frame.pose.latitudeDeg, 0);
        EXPECT_EQ(frame.pose.heightAglM, 0) << "left to the caller";
    }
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
        calibrated.calibration =
            StoredCalibration{CalibrationMethod::WhiteReference,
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
                         "height-agl)"));
    // A session is recorded: a live camera's settings are refused for it, not ignored.
    r = request();
    r.options["fps"] = "8";
    r.options["processing"] = "reflectance";
    const std::string forCamera = errorOf([&] { registry.openSource("sources.cuvis", r); });
    EXPECT_TRUE(
        contains(forCamera, "option 'fps' is not for a recording (only for: camera, simulated-camera)"))
        << forCamera;
    EXPECT_TRUE(contains(forCamera, "option 'processing' is not for a recording")) << forCamera;
    EXPECT_TRUE(contains(errorOf([&] { registry.readCameraRecord("sources.cuvis", r); }),
                         "option 'fps' is not for a recording"));
    r = request(SourceRequest::Target::SimulatedCamera);
    r.options["factory-dir"] = "/etc/cuvis/factory";
    EXPECT_TRUE(contains(errorOf([&] { registry.openSource("sources.cuvis", r); }),
                         "option 'factory-dir' is not for a simulated-camera (only for: camera)"));
    r = request(SourceRequest::Target::Camera);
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

// The fake plugin first, then the product's (the classifiers).
std::vector<fs::path> fakeCuvisSearchPath() {
    std::vector<fs::path> path = PluginRegistry::defaultSearchPath();
    path.insert(path.begin(), SPECTRAMAP_FAKE_CUVIS_PLUGIN_DIR);
    return path;
}

// flight import --frames SESSION: the session's camera record, read through the plugin without its cubes
// (gaps are no frames, fixes only where the camera had them), posed from the drone's log like a folder's; the
// frames name their measurements, and processing reads those back through the plugin (each frame's cube is
// its measurement's).
TEST_F(Cuvis, ASessionIsImportedAndProcessedThroughThePlugin) {
    test::TempDir work;
    const DemoFlightResult demo = generateDemoFlight(test::importCaseDemoOptions(), work / "demo");
    const fs::path session = test::writeImportSession(demo.flight, work.path(), {3}, 60);
    const PluginRegistry registry(fakeCuvisSearchPath());
    ASSERT_TRUE(registry.isLoaded("sources.cuvis"));
    SourceRequest r = request();
    r.path = session;
    const CameraRecord record = registry.readCameraRecord("sources.cuvis", r);
    ASSERT_EQ(record.frames.size(), 12u) << "the gap is no frame";
    EXPECT_EQ(record.camera.widthPx, 16);
    EXPECT_EQ(record.camera.heightPx, 16);
    EXPECT_EQ(record.camera.bands, 8) << "from the first measurement";
    for (std::size_t i = 0; i < record.frames.size(); ++i) {
        const CameraRecordFrame& entry = record.frames[i];
        SCOPED_TRACE("demo frame " + std::to_string(i));
        EXPECT_EQ(entry.frame.sessionFrame, test::importSessionMeasurement(i));
        EXPECT_EQ(entry.frame.id, test::importSessionMeasurement(i));
        EXPECT_EQ(entry.frame.cube, session);
        EXPECT_EQ(entry.hasGps, i != 3 && i != 11) << "3: no fix; 11: late, no fix";
        EXPECT_EQ(entry.frame.timeUtcMs, demo.flight.frames[i].timeUtcMs - 2500 + (i == 11 ? 60000 : 0))
            << "the camera's clock";
    }

    FlightImportOptions options;
    options.flightFile = work / "flight.json";
    const FlightImport import = importFlight(record, session, fs::current_path(), work / "log.ulg", options);
    EXPECT_TRUE(import.timeOffset.estimated);
    EXPECT_NEAR(import.timeOffset.offsetS, test::kImportCaseCameraLagS, 0.010);
    ASSERT_EQ(import.poses.leftOut.size(), 1u) << describeFramePoses(import.poses);
    EXPECT_EQ(import.poses.leftOut[0].id, "12") << "the late frame, by its measurement";
    ASSERT_EQ(import.flight.frames.size(), 11u);
    for (std::size_t i = 0; i < 11; ++i) {
        const FlightFrame& got = import.flight.frames[i];
        const FlightFrame& want = demo.flight.frames[i];
        SCOPED_TRACE("demo frame " + std::to_string(i));
        EXPECT_EQ(got.sessionFrame, test::importSessionMeasurement(i));
        EXPECT_EQ(got.cube, fs::path("flight.cu3s")) << "relative to the flight file";
        EXPECT_NEAR(got.timeUtcMs, want.timeUtcMs, 10);
        EXPECT_LT(test::horizontalDistanceM(got.pose, want.pose), 0.01);
        EXPECT_NEAR(got.pose.heightAglM, want.pose.heightAglM, 0.01);
        EXPECT_NEAR(std::remainder(got.pose.headingDeg - want.pose.headingDeg, 360.0), 0, 0.1);
        EXPECT_EQ(got.integrationMs, std::optional<double>(10));
    }
    saveFlight(import.flight, options.flightFile);
    const Flight loaded = loadFlight(options.flightFile);
    ASSERT_EQ(loaded.frames.size(), 11u);
    EXPECT_EQ(loaded.frames[5].sessionFrame, 6) << "the raw-only measurement";
    EXPECT_EQ(loaded.cubePath(loaded.frames[5]), session);

    PipelineOptions pipeline;
    pipeline.classify.threads = 1;
    pipeline.sessionSourceOptions["settings-dir"] = settings().string();
    // Every frame read from its measurement: the origin names it, and the cube is the demo's (the session's
    // 12-bit raw data, DN x 16, back to 8 bits).
    RunFeedback feedback;
    std::vector<std::string> origins;
    std::vector<bool> sameCube;
    feedback.setFrameStartedCallback([&](const FrameStartedEvent& e) { origins.push_back(e.origin); });
    feedback.setFrameDoneCallback([&](const FrameDoneEvent& e) {
        const Cube original = readCube(demo.flight.cubePath(demo.flight.frames[sameCube.size()]));
        sameCube.push_back(e.cube && e.cube->byteSize() == original.byteSize() &&
                           std::memcmp(e.cube->bytes(), original.bytes(), original.byteSize()) == 0);
    });
    const ProcessResult fromSession = processFlight(loaded, demo.library, registry, pipeline, &feedback);
    EXPECT_EQ(fromSession.failedFrames(), 0);
    ASSERT_EQ(fromSession.frames.size(), 11u);
    EXPECT_EQ(fromSession.map.footprints().size(), 11u);
    EXPECT_FALSE(fromSession.map.features().empty());
    ASSERT_EQ(origins.size(), 11u);
    ASSERT_EQ(sameCube.size(), 11u);
    for (std::size_t i = 0; i < 11; ++i) {
        EXPECT_EQ(origins[i], session.string() + " #" + std::to_string(test::importSessionMeasurement(i)));
        EXPECT_TRUE(sameCube[i]) << "frame " << i;
    }
}

std::size_t occurrences(const std::string& text, const std::string& word) {
    std::size_t n = 0;
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) ++n;
    return n;
}

// What the session's processing mode made of the values goes into the camera record and from there into
// the imported flight, as the session source says it (raw counts; reflectance the SDK made).
TEST_F(Cuvis, AnImportedSessionSaysWhatItsValuesAre) {
    const PluginRegistry registry(fakeCuvisSearchPath());
    for (const char* mode : {"raw", "reflectance"}) {
        SCOPED_TRACE(mode);
        test::TempDir work;
        const DemoFlightResult demo = generateDemoFlight(test::importCaseDemoOptions(), work / "demo");
        const fs::path session = test::writeImportSession(demo.flight, work.path(), {3}, 0, mode);
        SourceRequest r = request();
        r.path = session;
        const CameraRecord record = registry.readCameraRecord("sources.cuvis", r);
        r.cubesOnly = true;  // as a flight's session frames are read: the session has no distances
        const auto source = registry.openSource("sources.cuvis", r);
        EXPECT_EQ(record.radiometry.cubeValues, source->radiometry().cubeValues) << "as the source says";
        EXPECT_EQ(record.radiometry.reflectanceBy, source->radiometry().reflectanceBy);

        FlightImportOptions options;
        options.flightFile = work / "flight.json";
        const FlightImport import =
            importFlight(record, session, fs::current_path(), work / "log.ulg", options);
        saveFlight(import.flight, options.flightFile);
        const Flight loaded = loadFlight(options.flightFile);
        EXPECT_STREQ(cubeValuesName(loaded.radiometry.cubeValues), mode);
        EXPECT_EQ(loaded.radiometry.reflectanceBy,
                  std::string(mode) == "reflectance" ? "Cuvis SDK, reflectance processing" : "");
        EXPECT_FALSE(loaded.radiometry.calibration);
    }
}

// Bad sessions are errors naming the file, once, whoever reads it; a session frame the plugin cannot read (a
// gap, no plugin) names the frame, the session and the measurement (the replay names the frame and the
// session, the plugin's reason follows).
TEST_F(Cuvis, SessionImportAndReadErrorsNameTheFileAndFrame) {
    test::TempDir work;
    const PluginRegistry registry(fakeCuvisSearchPath());
    SourceRequest r = request();
    auto recordError = [&](const fs::path& path) {
        r.path = path;
        return errorOf([&] { registry.readCameraRecord("sources.cuvis", r); });
    };
    EXPECT_EQ(recordError(work / "none.cu3s"), (work / "none.cu3s").string() + ": no such session file");
    writeJson(
        work / "untimed.cu3s",
        {{"fake_cuvis_session", 1},
         {"frames", QJsonArray{QJsonObject{{"cube", QString::fromStdString(demoCubePath(0).string())}}}}});
    EXPECT_EQ(recordError(work / "untimed.cu3s"),
              (work / "untimed.cu3s").string() + ": measurement 0 has no capture time");
    // The SDK's failure (the fake in this binary, not in the registry's plugin).
    fakecuvis::failNext("cuvis_session_file_get_mesu", "disk error");
    r.path = session();
    const std::string failed = errorOf([&] { cuvis::readSessionRecord(r); });
    EXPECT_EQ(occurrences(failed, "flight.cu3s"), 1u) << failed;
    EXPECT_TRUE(contains(failed, session().string() + ": Cuvis: reading measurement 0 failed")) << failed;
    EXPECT_TRUE(contains(failed, "disk error")) << failed;
    writeJson(work / "empty.cu3s", {{"fake_cuvis_session", 1}, {"frames", QJsonArray{}}});
    EXPECT_TRUE(contains(recordError(work / "empty.cu3s"), "empty.cu3s: the session has no measurements"));
    std::ofstream(work / "text.cu3s") << "not a session";
    const std::string notSession = recordError(work / "text.cu3s");
    EXPECT_TRUE(contains(notSession, "opening the session")) << notSession;
    EXPECT_TRUE(contains(notSession, "text.cu3s")) << notSession;
    EXPECT_TRUE(
        contains(recordError(dir_->path() / "demo" / "flight.json"), "not a Cuvis session file (.cu3s)"));

    // A flight whose frames name measurements 0 and 1 of the session: 1 is the gap.
    Flight flight;
    flight.file = work / "flight.json";
    flight.camera = demo_->flight.camera;
    for (int i = 0; i < 2; ++i) {
        FlightFrame frame = demo_->flight.frames[i];
        frame.cube = session();
        frame.sessionFrame = i;
        flight.frames.push_back(frame);
    }
    PipelineOptions pipeline;
    pipeline.classify.threads = 1;
    pipeline.keepGoing = true;
    pipeline.sessionSourceOptions["settings-dir"] = settings().string();
    const ProcessResult result = processFlight(flight, demo_->library, registry, pipeline);
    ASSERT_EQ(result.frames.size(), 2u);
    EXPECT_TRUE(result.frames[0].ok) << result.frames[0].error;
    EXPECT_FALSE(result.frames[1].ok);
    EXPECT_TRUE(contains(result.frames[1].error, "flight.cu3s #1"));
    EXPECT_TRUE(contains(result.frames[1].error, "no measurement 1 (a gap")) << result.frames[1].error;

    const PluginRegistry withoutCuvis(PluginRegistry::defaultSearchPath());
    ASSERT_FALSE(withoutCuvis.isLoaded("sources.cuvis"));
    pipeline.keepGoing = false;
    const std::string missing =
        errorOf([&] { processFlight(flight, demo_->library, withoutCuvis, pipeline); });
    EXPECT_TRUE(contains(missing, "flight.cu3s #0")) << missing;
    EXPECT_TRUE(contains(missing, "sources.cuvis")) << missing;

    // A session the plugin cannot open.
    const fs::path gaps = work / "gaps.cu3s";
    writeJson(gaps, {{"fake_cuvis_session", 1}, {"frames", QJsonArray{QJsonObject{{"dropped", true}}}}});
    flight.frames.resize(1);
    flight.frames[0].cube = gaps;
    const std::string gapsError = errorOf([&] { processFlight(flight, demo_->library, registry, pipeline); });
    EXPECT_EQ(occurrences(gapsError, "gaps.cu3s"), 1u) << gapsError;
    EXPECT_TRUE(contains(gapsError, "frame " + std::to_string(flight.frames[0].id) + " (" + gaps.string() +
                                        " #0): the session has no readable measurement"))
        << gapsError;

    // A measurement whose cube cannot be read, and one past the session's end: each names the session and
    // the measurement once ("bad.cu3s #1" says both).
    const fs::path bad = work / "bad.cu3s";
    writeJson(bad,
              {{"fake_cuvis_session", 1},
               {"frames",
                QJsonArray{QJsonObject{{"cube", QString::fromStdString(demoCubePath(0).string())}},
                           QJsonObject{{"cube", QString::fromStdString((work / "missing.img").string())}}}}});
    flight.frames.resize(2);
    for (int i = 0; i < 2; ++i) flight.frames[i].cube = bad;
    flight.frames[0].sessionFrame = 1;
    flight.frames[1].sessionFrame = 5;
    pipeline.keepGoing = true;
    const ProcessResult badResult = processFlight(flight, demo_->library, registry, pipeline);
    ASSERT_EQ(badResult.frames.size(), 2u);
    for (const auto& frame : badResult.frames) {
        EXPECT_FALSE(frame.ok);
        EXPECT_EQ(occurrences(frame.error, "bad.cu3s"), 1u) << frame.error;
        EXPECT_FALSE(contains(frame.error, "measurement 1:")) << frame.error;
    }
    EXPECT_TRUE(
        contains(badResult.frames[0].error, "(" + bad.string() + " #1): " + (work / "missing.img").string()))
        << badResult.frames[0].error;
    EXPECT_TRUE(contains(
        badResult.frames[1].error,
        "(" + bad.string() + " #5): cannot seek to measurement 5: the session has measurements 0..1"))
        << badResult.frames[1].error;
}

// A flight of session frames is read wherever a flight's frames are read, through one reader
// (source/flightframecube.h): single frames (evaluate --frame, the workstation's frame view), the panels of a
// calibration, and the replay plugin (live --flight), each giving the demo's own cubes.
TEST_F(Cuvis, ASessionFlightIsReadWhereverAFlightsFramesAreRead) {
    test::TempDir work;
    const DemoFlightResult demo = generateDemoFlight(test::importCaseDemoOptions(), work / "demo");
    const fs::path session = test::writeImportSession(demo.flight, work.path(), {3}, 60);
    const PluginRegistry registry(fakeCuvisSearchPath());
    SourceRequest r = request();
    r.path = session;
    FlightImportOptions importOptions;
    importOptions.flightFile = work / "flight.json";
    saveFlight(importFlight(registry.readCameraRecord("sources.cuvis", r), session, fs::current_path(),
                            work / "log.ulg", importOptions)
                   .flight,
               importOptions.flightFile);
    const Flight flight = loadFlight(importOptions.flightFile);
    ASSERT_EQ(flight.frames.size(), 11u);
    const SourceOptions sessionOptions{{"settings-dir", settings().string()}};
    const auto sameBytes = [](const Cube& a, const Cube& b) {
        return a.byteSize() == b.byteSize() && std::memcmp(a.bytes(), b.bytes(), a.byteSize()) == 0;
    };

    // Single frames, in any order (the reader seeks).
    PluginSessionFrames sessions(registry, sessionOptions);
    for (int i : {4, 0, 10, 2}) {
        const Cube cube = readFlightFrameCube(flight, flight.frames[i], &sessions);
        EXPECT_TRUE(sameBytes(cube, readCube(demo.flight.cubePath(demo.flight.frames[i]))))
            << "demo frame " << i;
    }

    // Calibration panels on session frames: the same calibration as on the demo's cube files.
    const auto panel = [](int frameId, PixelRect rect, double reflectance) {
        PanelSpec p;
        p.name = "panel on " + std::to_string(frameId);
        p.frameId = frameId;
        p.rect = rect;
        p.reflectance = reflectance;
        return p;
    };
    CalibrationInputs onSession, onFiles;
    onSession.panels.panels = {panel(flight.frames[0].id, {1, 1, 5, 5}, 0.2),
                               panel(flight.frames[2].id, {8, 8, 6, 6}, 0.5)};
    onFiles.panels.panels = {panel(demo.flight.frames[0].id, {1, 1, 5, 5}, 0.2),
                             panel(demo.flight.frames[2].id, {8, 8, 6, 6}, 0.5)};
    onSession.sessionFrames = std::make_shared<PluginSessionFrames>(registry, sessionOptions);
    Flight files = demo.flight;
    for (FlightFrame& frame : files.frames) frame.integrationMs = flight.frames[0].integrationMs;
    const CalibrationBuild fromSession = buildCalibration(flight, onSession);
    const CalibrationBuild fromFiles = buildCalibration(files, onFiles);
    ASSERT_EQ(fromSession.calibration.calibration.gain.size(), 8u);
    for (std::size_t b = 0; b < 8; ++b) {
        EXPECT_DOUBLE_EQ(fromSession.calibration.calibration.gain[b],
                         fromFiles.calibration.calibration.gain[b]);
        EXPECT_DOUBLE_EQ(fromSession.calibration.calibration.offset[b],
                         fromFiles.calibration.calibration.offset[b]);
    }
    // Without a session reader the panel's frame is named with the plugin that reads it.
    onSession.sessionFrames.reset();
    const std::string noReader = errorOf([&] { buildCalibration(flight, onSession); });
    EXPECT_TRUE(contains(noReader, "flight.cu3s #0: ")) << noReader;
    EXPECT_TRUE(contains(noReader, "sources.cuvis")) << noReader;

    // The replay plugin, as live --flight opens it: the host hands it the session reader.
    SourceRequest replay;
    replay.path = flight.file;
    replay.timing = ReplayTiming::AsFastAsPossible;
    replay.sessionFrames = std::make_shared<PluginSessionFrames>(registry, sessionOptions);
    const std::unique_ptr<FrameSource> source = registry.openSource("sources.replay", replay);
    source->start();
    Frame frame;
    std::size_t read = 0;
    while (source->next(0, frame) == NextStatus::Frame) {
        ASSERT_LT(read, demo.flight.frames.size());
        EXPECT_EQ(frame.origin, session.string() + " #" + std::to_string(*flight.frames[read].sessionFrame));
        EXPECT_TRUE(sameBytes(frame.cube, readCube(demo.flight.cubePath(demo.flight.frames[read])))) << read;
        ++read;
    }
    EXPECT_EQ(read, 11u);
}

}  // namespace
}  // namespace spectramap
