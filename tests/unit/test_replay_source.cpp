// The file-replay source: recorded times, fixed rate, as fast as possible, loop, seek, timeouts and bad
// frames, all on a manual clock (nothing sleeps); the recordings it opens (flight, cubes + telemetry.csv,
// single cube); and the replay plugin loaded through the registry.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cube/cubebufferpool.h"
#include "cube/cubereader.h"
#include "demo/demoflight.h"
#include "errors.h"
#include "plugin/pluginregistry.h"
#include "source/flightframecube.h"
#include "source/recording.h"
#include "source/replaysource.h"
#include "source/telemetrycsv.h"
#include "testdata.h"

namespace spectramap {
namespace {

namespace fs = std::filesystem;
using test::contains;
using test::errorOf;

// A small demo flight (4 frames of 24 x 24 px, 12 bands), generated once for the suite.
class Replay : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new test::TempDir();
        DemoFlightOptions options;
        options.frames = 4;
        options.widthPx = options.heightPx = 24;
        options.bands = 12;
        demo_ = new DemoFlightResult(generateDemoFlight(options, dir_->path() / "demo"));
    }
    static void TearDownTestSuite() {
        delete demo_;
        delete dir_;
    }
    static const Flight& flight() { return demo_->flight; }
    static double recordedOffsetMs(int index) {
        return static_cast<double>(flight().frames[index].timeUtcMs - flight().frames[0].timeUtcMs);
    }
    static test::TempDir* dir_;
    static DemoFlightResult* demo_;
};
test::TempDir* Replay::dir_ = nullptr;
DemoFlightResult* Replay::demo_ = nullptr;

TEST_F(Replay, DeliversFramesAtTheirRecordedTimes) {
    auto clock = std::make_shared<ManualClock>();
    ReplaySource source(flight(), {}, clock);
    source.start();
    Frame frame;
    for (int i = 0; i < 4; ++i) {
        ASSERT_EQ(source.next(1000000, frame), NextStatus::Frame) << i;
        EXPECT_EQ(frame.id, flight().frames[i].id);
        EXPECT_EQ(frame.timeUtcMs, flight().frames[i].timeUtcMs);
        EXPECT_DOUBLE_EQ(frame.pose.latitudeDeg, flight().frames[i].pose.latitudeDeg);
        EXPECT_EQ(frame.cube.width(), 24);
        EXPECT_EQ(frame.cube.bands(), 12);
        EXPECT_DOUBLE_EQ(clock->nowMs(), recordedOffsetMs(i)) << "frame " << i << " handed out at its time";
    }
    EXPECT_EQ(source.next(1000, frame), NextStatus::End);
    ASSERT_GT(recordedOffsetMs(1), 0) << "the demo frames must be spaced in time for this test";
}

TEST_F(Replay, ReportsATimeoutWhenTheNextFrameIsNotDueYet) {
    auto clock = std::make_shared<ManualClock>();
    ReplaySource source(flight(), {}, clock);
    source.start();
    Frame frame;
    ASSERT_EQ(source.next(0, frame), NextStatus::Frame);
    const double gapMs = recordedOffsetMs(1);
    ASSERT_GT(gapMs, 10);
    EXPECT_EQ(source.next(10, frame), NextStatus::Timeout);
    EXPECT_DOUBLE_EQ(clock->nowMs(), 10) << "a timeout waits the whole timeout";
    ASSERT_EQ(source.next(static_cast<int>(gapMs), frame), NextStatus::Frame);
    EXPECT_EQ(frame.id, flight().frames[1].id);
    EXPECT_DOUBLE_EQ(clock->nowMs(), gapMs);
}

TEST_F(Replay, FixedRateAndAsFastAsPossible) {
    auto clock = std::make_shared<ManualClock>();
    ReplaySource fixed(flight(), {ReplayTiming::FixedRate, 20.0, false}, clock);
    EXPECT_DOUBLE_EQ(*fixed.capabilities().nominalRateHz, 20.0);
    fixed.start();
    Frame frame;
    for (int i = 0; i < 4; ++i) {
        ASSERT_EQ(fixed.next(1000, frame), NextStatus::Frame);
        EXPECT_DOUBLE_EQ(clock->nowMs(), 50.0 * i);
    }
    const double before = clock->nowMs();
    ReplaySource fast(flight(), {ReplayTiming::AsFastAsPossible, 0, false}, clock);
    EXPECT_FALSE(fast.capabilities().nominalRateHz.has_value());
    fast.start();
    for (int i = 0; i < 4; ++i) ASSERT_EQ(fast.next(0, frame), NextStatus::Frame);
    EXPECT_DOUBLE_EQ(clock->nowMs(), before) << "as fast as possible never waits";
    EXPECT_TRUE(contains(errorOf([&] {
                             ReplaySource(flight(), {ReplayTiming::FixedRate, 0, false});
                         }),
                         "positive number of Hz"));
}

TEST_F(Replay, LoopsWithNewIdsAndShiftedTimes) {
    auto clock = std::make_shared<ManualClock>();
    ReplaySource source(flight(), {ReplayTiming::AsFastAsPossible, 0, true}, clock);
    source.start();
    Frame frame;
    std::set<int> ids;
    for (int i = 0; i < 10; ++i) {
        ASSERT_EQ(source.next(0, frame), NextStatus::Frame);
        EXPECT_TRUE(ids.insert(frame.id).second) << "id " << frame.id << " repeated";
        if (i == 4) {
            EXPECT_EQ(frame.id, flight().frames[0].id + flight().frames.back().id + 1);
            EXPECT_GT(frame.timeUtcMs, flight().frames.back().timeUtcMs);
        }
    }
}

TEST_F(Replay, SeeksAndRefusesFramesOutsideTheRecording) {
    auto clock = std::make_shared<ManualClock>();
    ReplaySource source(flight(), {}, clock);
    EXPECT_TRUE(source.capabilities().seekable);
    EXPECT_EQ(*source.capabilities().frameCount, 4);
    source.start();
    clock->advanceMs(5);
    source.seek(2);
    Frame frame;
    ASSERT_EQ(source.next(0, frame), NextStatus::Frame) << "the sought frame is due at once";
    EXPECT_EQ(frame.id, flight().frames[2].id);
    EXPECT_TRUE(contains(errorOf([&] { source.seek(4); }), "frames 0..3"));
    EXPECT_TRUE(contains(errorOf([&] { source.seek(-1); }), "cannot seek"));
}

TEST_F(Replay, AFrameThatCannotBeReadIsNamedAndSkipped) {
    test::TempDir dir;
    Flight broken = flight();
    broken.frames[1].cube = dir / "missing.img";
    ReplaySource source(broken, {ReplayTiming::AsFastAsPossible, 0, false});
    source.start();
    Frame frame;
    ASSERT_EQ(source.next(0, frame), NextStatus::Frame);
    const std::string message = errorOf([&] { source.next(0, frame); });
    EXPECT_TRUE(contains(message, "missing.img"));
    EXPECT_TRUE(contains(message, "frame " + std::to_string(broken.frames[1].id)));
    ASSERT_EQ(source.next(0, frame), NextStatus::Frame);
    EXPECT_EQ(frame.id, broken.frames[2].id);
}

// Frames in a camera session (sessionFrame) are read through the reader the replay is given (core loads no
// plugin), named "session #N"; without a reader such a frame fails naming its session and measurement, and
// the replay moves on.
TEST_F(Replay, SessionFramesAreReadThroughTheGivenReaderOrNamedWhenThereIsNone) {
    struct Reader : SessionFrameReader {
        std::vector<std::string> reads;
        Cube read(const fs::path& session, const FlightFrame& frame) override {
            reads.push_back(session.filename().string() + " #" + std::to_string(*frame.sessionFrame));
            return readCube(demo_->flight.cubePath(demo_->flight.frames[0]));
        }
    };
    Flight session = flight();
    session.frames[1].cube = dir_->path() / "flight.cu3s";
    session.frames[1].sessionFrame = 7;
    ReplayOptions options{ReplayTiming::AsFastAsPossible, 0, false};
    auto reader = std::make_shared<Reader>();
    options.sessionFrames = reader;
    ReplaySource source(session, options);
    source.start();
    Frame frame;
    ASSERT_EQ(source.next(0, frame), NextStatus::Frame);
    ASSERT_EQ(source.next(0, frame), NextStatus::Frame);
    EXPECT_EQ(frame.id, session.frames[1].id);
    EXPECT_EQ(frame.origin, (dir_->path() / "flight.cu3s").string() + " #7");
    EXPECT_EQ(frame.cube.bands(), 12);
    EXPECT_EQ(reader->reads, (std::vector<std::string>{"flight.cu3s #7"})) << "only the session frame";

    ReplaySource without(session, {ReplayTiming::AsFastAsPossible, 0, false});
    without.start();
    ASSERT_EQ(without.next(0, frame), NextStatus::Frame);
    const std::string message = errorOf([&] { without.next(0, frame); });
    EXPECT_TRUE(contains(message, "frame " + std::to_string(session.frames[1].id) + " (")) << message;
    EXPECT_TRUE(contains(message, "flight.cu3s #7")) << message;
    EXPECT_TRUE(contains(message, "sources.cuvis")) << message;
    ASSERT_EQ(without.next(0, frame), NextStatus::Frame);
    EXPECT_EQ(frame.id, session.frames[2].id);
}

// How often `what` occurs in `text`.
int occurrences(const std::string& text, const std::string& what) {
    int n = 0;
    for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
        ++n;
    return n;
}

// One reader of a flight's frames for every caller (source/flightframecube.h): a cube file or a session's
// measurement, its band count checked, and every error naming the frame's data once, however many layers
// (the cube reader, the session's plugin, the replay) report it.
TEST_F(Replay, AFrameThatCannotBeReadNamesItsFileOnce) {
    test::TempDir dir;
    fs::copy(demo_->flight.file.parent_path(), dir / "demo", fs::copy_options::recursive);
    Flight copy = loadFlight(dir / "demo");
    const std::string cut = copy.cubePath(copy.frames[2]).string();
    fs::resize_file(cut, 100);
    const std::string direct = errorOf([&] { readFlightFrameCube(copy, copy.frames[2], nullptr); });
    EXPECT_EQ(occurrences(direct, cut), 1) << direct;
    EXPECT_TRUE(contains(direct, "holds 100 bytes")) << direct;
    ReplaySource replay(copy, {ReplayTiming::AsFastAsPossible, 0, false});
    replay.start();
    Frame frame;
    ASSERT_EQ(replay.next(0, frame), NextStatus::Frame);
    ASSERT_EQ(replay.next(0, frame), NextStatus::Frame);
    const std::string replayed = errorOf([&] { replay.next(0, frame); });
    EXPECT_EQ(occurrences(replayed, cut), 1) << replayed;
    EXPECT_TRUE(contains(replayed, "frame " + std::to_string(copy.frames[2].id) + " (" + cut + "): "))
        << replayed;

    // A session whose plugin names the session file in its own message, and one that gives another cube.
    struct Reader : SessionFrameReader {
        int bands = 0;
        Cube read(const fs::path& session, const FlightFrame& frame) override {
            if (bands == 0)
                throw Error(session.string() + ": the session has no measurement " +
                            std::to_string(*frame.sessionFrame) + " (a gap in the recording)");
            return Cube(2, 2, bands, SampleType::UInt8, false);
        }
    };
    Flight session = flight();
    session.frames[1].cube = dir / "flight.cu3s";
    session.frames[1].sessionFrame = 7;
    Reader reader;
    const std::string origin = (dir / "flight.cu3s").string() + " #7";
    EXPECT_EQ(flightFrameOrigin(session, session.frames[1]), origin);
    std::string gap = errorOf([&] { readFlightFrameCube(session, session.frames[1], &reader); });
    EXPECT_EQ(gap, origin + ": the session has no measurement 7 (a gap in the recording)");
    reader.bands = 5;
    const std::string bands = errorOf([&] { readFlightFrameCube(session, session.frames[1], &reader); });
    EXPECT_EQ(bands, origin + ": the cube has 5 bands, but the flight's camera has 12 (camera.bands)");
    reader.bands = 12;
    EXPECT_EQ(readFlightFrameCube(session, session.frames[1], &reader).bands(), 12);
    const std::string none = errorOf([&] { readFlightFrameCube(session, session.frames[1], nullptr); });
    EXPECT_EQ(occurrences(none, "flight.cu3s"), 1) << none;
    EXPECT_TRUE(contains(none, "sources.cuvis")) << none;
    EXPECT_TRUE(hasSessionFrames(session));
    EXPECT_FALSE(hasSessionFrames(flight()));
}

TEST_F(Replay, StoppedOrNotStartedSourcesHaveEnded) {
    ReplaySource source(flight(), {});
    Frame frame;
    EXPECT_EQ(source.next(0, frame), NextStatus::End);
    source.start();
    source.stop();
    EXPECT_EQ(source.next(0, frame), NextStatus::End);
    Flight empty = flight();
    empty.frames.clear();
    EXPECT_TRUE(contains(errorOf([&] { ReplaySource(empty, {}); }), "no frames"));
}

TEST_F(Replay, RecordedRateIsTheNominalRate) {
    ReplaySource source(flight(), {});
    const double spanS = recordedOffsetMs(3) / 1000.0;
    EXPECT_NEAR(*source.capabilities().nominalRateHz, 3 / spanS, 1e-9);
    EXPECT_FALSE(source.capabilities().live);
}

// Writes telemetry.csv for the demo's cubes (header in a different order than documented, a comment line).
fs::path writeTelemetry(const Flight& flight, const fs::path& folder, bool withFov,
                        const std::string& extraRow = {}) {
    fs::create_directories(folder);
    std::ofstream csv(folder / kTelemetryFileName);
    csv << "# exported by the drone\n";
    csv << "time_utc,cube,latitude_deg,longitude_deg,altitude_m,height_agl_m,heading_deg"
        << (withFov ? ",fov_deg" : "") << "\n";
    csv.precision(17);
    for (const FlightFrame& f : flight.frames) {
        csv << formatUtcTime(f.timeUtcMs) << "," << flight.cubePath(f).string() << "," << f.pose.latitudeDeg
            << "," << f.pose.longitudeDeg << "," << f.pose.altitudeM << "," << f.pose.heightAglM << ","
            << f.pose.headingDeg;
        if (withFov) csv << "," << f.pose.fovDeg;
        csv << "\n";
    }
    csv << extraRow;
    return folder / kTelemetryFileName;
}

TEST_F(Replay, ReadsAFolderOfCubesWithTelemetry) {
    test::TempDir dir;
    writeTelemetry(flight(), dir / "cubes", true);
    ASSERT_EQ(detectRecording(dir / "cubes"), RecordingKind::CubeFolder);
    const Flight read = loadRecording(dir / "cubes");
    ASSERT_EQ(read.frames.size(), 4u);
    EXPECT_EQ(read.camera.widthPx, 24);
    EXPECT_EQ(read.camera.bands, 12);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(read.frames[i].id, i);
        EXPECT_EQ(read.frames[i].timeUtcMs, flight().frames[i].timeUtcMs);
        EXPECT_DOUBLE_EQ(read.frames[i].pose.longitudeDeg, flight().frames[i].pose.longitudeDeg);
        EXPECT_DOUBLE_EQ(read.frames[i].pose.fovDeg, flight().frames[i].pose.fovDeg);
    }
}

TEST_F(Replay, TelemetryProblemsNameTheFileAndLine) {
    test::TempDir dir;
    const fs::path noFov = writeTelemetry(flight(), dir / "a", false);
    EXPECT_TRUE(contains(errorOf([&] { loadTelemetryCsv(noFov); }), "line 3: no 'fov_deg'"));
    EXPECT_EQ(loadTelemetryCsv(noFov, 40.0).frames[0].pose.fovDeg, 40.0);
    const fs::path badNumber =
        writeTelemetry(flight(), dir / "b", true, "2024-04-18T16:31:00.000Z,x.img,north,0,0,40,0,35\n");
    const std::string message = errorOf([&] { loadTelemetryCsv(badNumber); });
    EXPECT_TRUE(contains(message, kTelemetryFileName));
    EXPECT_TRUE(contains(message, "line 7: 'latitude_deg' is not a number: \"north\""));
    fs::create_directories(dir / "c");
    std::ofstream(dir / "c" / kTelemetryFileName) << "cube,time_utc\nx.img,2024-04-18T16:30:00Z\n";
    EXPECT_TRUE(contains(errorOf([&] { loadRecording(dir / "c"); }), "no column 'latitude_deg'"));
}

// Each row is read against the header: no extra cells (a decimal comma), no column twice, whole cells
// that are numbers in range, ids whole and unique, rows in time order; errors name the line and column.
TEST_F(Replay, TelemetryRowsAreReadStrictly) {
    test::TempDir dir;
    int folder = 0;
    const auto withRow = [&](const std::string& row) {
        return writeTelemetry(flight(), dir / std::to_string(folder++), true, row + "\n");
    };
    const std::string cube = flight().cubePath(flight().frames[0]).string();
    const auto row = [&](const std::string& time, const std::string& rest) {
        return time + "," + cube + "," + rest;
    };
    const std::string late = "2024-04-18T17:00:00.000Z";
    const std::vector<std::pair<std::string, std::string>> cases{
        {row(late, "30,63,-96.48,130,40,0,35"), "line 7: has 9 cells but the header has 8"},
        {row(late, "95,-96.48,130,40,0,35"), "line 7: 'latitude_deg' 95 is outside [-90, 90]"},
        {row(late, "30.6,-181,130,40,0,35"), "line 7: 'longitude_deg' -181 is outside [-180, 180]"},
        {row(late, "30.6,-96.4,130,40,400,35"), "line 7: 'heading_deg' 400 is outside [-180, 360]"},
        {row(late, "30.6,-96.4,130,0,0,35"), "line 7: 'height_agl_m' 0 must be > 0"},
        {row(late, "30.6,-96.4,130,40,0,180"), "line 7: 'fov_deg' 180 is outside 0..180"},
        {row(late, "30.6,-96.4,130 m,40,0,35"), "line 7: 'altitude_m' is not a number: \"130 m\""},
        {row(late, "30.6,-96.4,nan,40,0,35"), "line 7: 'altitude_m' is not a number: \"nan\""},
        {row("2024-04-18T16:00:00.000Z", "30.6,-96.4,130,40,0,35"),
         "line 7: 'time_utc' 2024-04-18T16:00:00.000Z is before line 6's"}};
    for (const auto& testCase : cases) {
        // Plain names, not a structured binding: clang 14 cannot capture bindings in a lambda.
        const std::string& badRow = testCase.first;
        const std::string& expected = testCase.second;
        const std::string message = errorOf([&] { loadTelemetryCsv(withRow(badRow)); });
        EXPECT_TRUE(contains(message, kTelemetryFileName));
        EXPECT_TRUE(contains(message, expected));
    }
    const auto table = [&](const std::string& header, const std::string& rows) {
        const fs::path folderPath = dir / std::to_string(folder++);
        fs::create_directories(folderPath);
        std::ofstream(folderPath / kTelemetryFileName) << header << "\n" << rows;
        return folderPath / kTelemetryFileName;
    };
    const std::string columns =
        "cube,time_utc,latitude_deg,longitude_deg,altitude_m,height_agl_m,heading_deg,fov_deg";
    const std::string good = cube + ",2024-04-18T16:30:00Z,30.6,-96.4,130,40,0,35";
    EXPECT_TRUE(contains(errorOf([&] { loadTelemetryCsv(table(columns + ",Latitude_deg", good + ",31\n")); }),
                         "line 1: the header names column 'latitude_deg' twice (columns 3 and 9)"));
    EXPECT_TRUE(contains(errorOf([&] { loadTelemetryCsv(table(columns + ",id", good + ",NaN\n")); }),
                         "line 2: 'id' is not a whole number: \"NaN\""));
    EXPECT_TRUE(
        contains(errorOf([&] { loadTelemetryCsv(table(columns + ",id", good + ",7\n" + good + ",7\n")); }),
                 "line 3: 'id' 7 is already used on line 2"));
    EXPECT_EQ(loadTelemetryCsv(table(columns + ",id", good + ",7\n")).frames[0].id, 7);
}

TEST_F(Replay, AFrameWithAnotherBandCountThanTheCameraFailsThatFrame) {
    Flight other = flight();
    other.camera.bands = 13;  // the demo's cubes have 12
    ReplaySource source(other, {ReplayTiming::AsFastAsPossible, 0, false});
    source.start();
    Frame frame;
    const std::string message = errorOf([&] { source.next(0, frame); });
    EXPECT_TRUE(contains(message, flight().cubePath(flight().frames[0]).string()));
    EXPECT_TRUE(contains(message, "the cube has 12 bands, but the flight's camera has 13"));
}

TEST_F(Replay, ASingleCubeNeedsItsPose) {
    const fs::path cube = flight().cubePath(flight().frames[0]);
    ASSERT_EQ(detectRecording(cube), RecordingKind::SingleCube);
    EXPECT_TRUE(contains(errorOf([&] { loadRecording(cube); }), "a single cube carries no pose"));
    FramePose pose = flight().frames[0].pose;
    const Flight one = loadRecording(cube, pose);
    ASSERT_EQ(one.frames.size(), 1u);
    EXPECT_DOUBLE_EQ(one.frames[0].pose.heightAglM, pose.heightAglM);
    pose.fovDeg = 0;
    EXPECT_TRUE(contains(errorOf([&] { loadRecording(cube, pose); }), "field of view"));
    EXPECT_DOUBLE_EQ(loadRecording(cube, pose, 30.0).camera.fovDeg, 30.0);
}

TEST_F(Replay, RecognisesWhatItCannotOpen) {
    test::TempDir dir;
    std::string why;
    EXPECT_FALSE(detectRecording(dir.path(), &why));
    EXPECT_TRUE(contains(why, "neither flight.json nor telemetry.csv"));
    EXPECT_FALSE(detectRecording(dir / "nothing-here", &why));
    EXPECT_TRUE(contains(why, "no such file"));
    std::ofstream(dir / "session.cu3s") << "x";
    EXPECT_FALSE(detectRecording(dir / "session.cu3s", &why));
    EXPECT_TRUE(contains(why, "sources.cuvis"));
}

TEST_F(Replay, ThePluginOpensRecordingsThroughTheRegistry) {
    const PluginRegistry registry;
    ASSERT_TRUE(registry.isLoaded("sources.replay")) << "build the replay plugin first";
    const auto* plugin = registry.instance<CameraSourcePlugin>("sources.replay");
    ASSERT_EQ(plugin->targets().size(), 3u);
    SourceRequest request;
    request.path = dir_->path() / "demo";
    request.timing = ReplayTiming::AsFastAsPossible;
    const SourceProbe probe = plugin->probe(request);
    EXPECT_TRUE(probe.canOpen);
    EXPECT_EQ(probe.targetName, "flight");
    auto source = registry.openSource("sources.replay", request);
    source->start();
    Frame frame;
    int frames = 0;
    while (source->next(0, frame) == NextStatus::Frame) ++frames;
    EXPECT_EQ(frames, 4);

    request.target = SourceRequest::Target::Camera;
    EXPECT_TRUE(contains(errorOf([&] { registry.openSource("sources.replay", request); }),
                         "cannot open this: it replays recordings and cannot open a camera"));
    EXPECT_TRUE(contains(errorOf([&] { registry.openSource("sources.nothing", request); }),
                         "no source plugin with id 'sources.nothing'"));
    EXPECT_TRUE(contains(errorOf([&] { registry.instance<CameraSourcePlugin>("classifiers.sam"); }),
                         "is a classifier plugin, not a source plugin"));
}

TEST_F(Replay, SmallFramesNeedNoPreparedBuffers) {
    ReplaySource source(flight(), {ReplayTiming::AsFastAsPossible, 0, true});
    source.start();
    EXPECT_EQ(pooledCubeBuffers(), 0) << "a 24 x 24 px frame is not worth keeping memory for";
}

// Frame-sized buffers (>= 16 MiB) are read into before the first frame, as many as a run circulates, and
// wait in the cube buffer pool; every frame after that reuses them: a frame's freed buffer is read into
// again.
TEST(ReplayBuffers, StartPreparesTheBuffersARunCirculatesAndFramesReuseThem) {
    test::TempDir dir;
    DemoFlightOptions options;
    options.frames = 2;
    options.widthPx = options.heightPx = 330;  // 330 x 330 x 164 uint8: 17.9 MB per frame
    options.bands = 164;
    const DemoFlightResult demo = generateDemoFlight(options, dir.path() / "big");
    // The expected samples, read first: they hold two buffers outside the pool throughout.
    const Cube first = readCube(demo.flight.cubePath(demo.flight.frames[0]));
    const Cube second = readCube(demo.flight.cubePath(demo.flight.frames[1]));
    ASSERT_EQ(pooledCubeBuffers(), 0);

    ReplayOptions unprepared{ReplayTiming::AsFastAsPossible, 0, true};
    unprepared.prepareBuffers = false;
    ReplaySource plain(demo.flight, unprepared);
    plain.start();
    EXPECT_EQ(pooledCubeBuffers(), 0);

    {
        ReplaySource once(demo.flight, {ReplayTiming::AsFastAsPossible, 0, false});
        once.start();
        EXPECT_EQ(pooledCubeBuffers(), 2) << "a flight that does not loop never has more frames in flight";
    }
    ReplaySource looping(demo.flight, {ReplayTiming::AsFastAsPossible, 0, true});
    looping.start();
    ASSERT_EQ(pooledCubeBuffers(), kMaxPooledBuffers);
    Frame frame;
    ASSERT_EQ(looping.next(0, frame), NextStatus::Frame);
    EXPECT_EQ(pooledCubeBuffers(), kMaxPooledBuffers - 1) << "the frame was read into a prepared buffer";
    EXPECT_GT(frame.readMs, 0);
    ASSERT_EQ(frame.cube.byteSize(), first.byteSize());
    EXPECT_EQ(std::memcmp(frame.cube.bytes(), first.bytes(), first.byteSize()), 0);
    const std::byte* buffer = frame.cube.bytes();
    frame.cube = Cube();  // the pipeline is done with it
    EXPECT_EQ(pooledCubeBuffers(), kMaxPooledBuffers);
    std::vector<Frame> frames(kMaxPooledBuffers);
    for (Frame& f : frames) ASSERT_EQ(looping.next(0, f), NextStatus::Frame);
    EXPECT_EQ(pooledCubeBuffers(), 0);
    EXPECT_TRUE(std::any_of(frames.begin(), frames.end(), [&](const Frame& f) {
        return f.cube.bytes() == buffer;
    })) << "the freed buffer is read into again";
    EXPECT_EQ(std::memcmp(frames.front().cube.bytes(), second.bytes(), second.byteSize()), 0);
}

}  // namespace
}  // namespace spectramap
