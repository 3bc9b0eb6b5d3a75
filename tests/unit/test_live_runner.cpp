// Real-time mapping through the file replay (the test double for a camera): the live map equals the batch
// map, the bounded queue drops the oldest frames with exact accounting (made deterministic by gating the
// source, never by timing), stop writes what was processed, bad frames are counted, a failing source is
// reported.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>

#include "demo/demoflight.h"
#include "errors.h"
#include "pipeline/flightprocessor.h"
#include "pipeline/liverunner.h"
#include "plugin/pluginregistry.h"
#include "smalldemoflight.h"
#include "source/replaysource.h"
#include "testdata.h"

namespace spectramap {
namespace {

using test::contains;
using test::errorOf;

class Live : public test::SmallDemoFlightSuite {
  protected:
    static LiveOptions options(std::size_t queue) {
        LiveOptions o;
        o.queueCapacity = queue;
        o.pollTimeoutMs = 20;
        o.pipeline.headingReference = HeadingReference::GridNorth;
        o.pipeline.classify.threads = 1;
        return o;
    }
    static ReplayOptions fast(bool loop = false) { return {ReplayTiming::AsFastAsPossible, 0, loop}; }
};

// Holds every frame after the first until opened, so the test decides when the pipeline falls behind.
class GatedSource : public FrameSource {
  public:
    explicit GatedSource(FrameSource& inner) : inner_(inner) {}
    std::string description() const override { return "gated " + inner_.description(); }
    SourceCapabilities capabilities() const override { return inner_.capabilities(); }
    FlightCamera camera() const override { return inner_.camera(); }
    void start() override { inner_.start(); }
    void stop() override { inner_.stop(); }
    NextStatus next(int timeoutMs, Frame& frame) override {
        if (delivered_ > 0) {
            std::unique_lock lock(mutex_);
            if (!opened_.wait_for(lock, std::chrono::milliseconds(timeoutMs), [&] { return open_; }))
                return NextStatus::Timeout;
        }
        const NextStatus status = inner_.next(timeoutMs, frame);
        if (status == NextStatus::Frame) ++delivered_;
        return status;
    }
    void open() {
        {
            std::lock_guard lock(mutex_);
            open_ = true;
        }
        opened_.notify_all();
    }

  private:
    FrameSource& inner_;
    int delivered_ = 0;
    std::mutex mutex_;
    std::condition_variable opened_;
    bool open_ = false;
};

TEST_F(Live, MapsEveryFrameLikeTheBatchRunWhenItKeepsUp) {
    ReplaySource source(demo_->flight, fast());
    RunFeedback feedback;
    LiveRunner runner(source, demo_->library, *registry_, options(16), &feedback);
    std::vector<int> seenIds;
    feedback.setFrameDoneCallback([&](const FrameDoneEvent& e) {
        seenIds.push_back(e.outcome.frameId);
        EXPECT_EQ(e.map->footprints().size(), seenIds.size()) << "the map grows one frame at a time";
    });
    const LiveResult live = runner.run();
    EXPECT_EQ(live.stats.received, 6);
    EXPECT_EQ(live.stats.processed, 6);
    EXPECT_EQ(live.stats.dropped, 0);
    EXPECT_EQ(live.stats.failed, 0);
    EXPECT_GT(live.stats.rateHz, 0);
    EXPECT_GT(live.stats.latencyMsMedian, 0);
    EXPECT_GE(live.stats.latencyMsP95, live.stats.latencyMsMedian);
    ASSERT_TRUE(live.map.has_value());
    EXPECT_EQ(seenIds.size(), 6u);

    PipelineOptions batchOptions = options(1).pipeline;
    const ProcessResult batch = processFlight(demo_->flight, demo_->library, *registry_, batchOptions);
    EXPECT_EQ(live.map->features().size(), batch.map.features().size());
    const auto liveAreas = live.map->classAreasM2();
    for (const auto& [classId, areaM2] : batch.map.classAreasM2()) {
        ASSERT_TRUE(liveAreas.count(classId)) << classId;
        EXPECT_NEAR(liveAreas.at(classId), areaM2, 1e-6 * std::max(1.0, areaM2)) << classId;
    }
}

TEST_F(Live, DropsTheOldestFramesWhenProcessingFallsBehind) {
    ReplaySource replay(demo_->flight, fast());
    GatedSource source(replay);
    RunFeedback feedback;
    LiveRunner runner(source, demo_->library, *registry_, options(2), &feedback);
    std::vector<int> processedIds;
    feedback.setFrameDoneCallback([&](const FrameDoneEvent& e) {
        processedIds.push_back(e.outcome.frameId);
        if (processedIds.size() > 1) return;
        // The pipeline is "busy" with the first frame while the other five arrive: only two fit the queue.
        source.open();
        // A stalled source fails the test instead of hanging it.
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        while (runner.statsSoFar().received < 6) {
            if (std::chrono::steady_clock::now() > deadline) {
                ADD_FAILURE() << "the source delivered only " << runner.statsSoFar().received
                              << " of 6 frames";
                break;
            }
            std::this_thread::yield();
        }
    });
    const LiveResult result = runner.run();
    EXPECT_EQ(result.stats.received, 6);
    EXPECT_EQ(result.stats.dropped, 3);
    EXPECT_EQ(result.stats.processed, 3);
    const auto& frames = demo_->flight.frames;
    EXPECT_EQ(processedIds, (std::vector<int>{frames[0].id, frames[4].id, frames[5].id}))
        << "the newest frames are kept";
    ASSERT_TRUE(result.map.has_value());
    EXPECT_EQ(result.map->footprints().size(), 3u);
    for (const auto& [id, feature] : result.map->features()) EXPECT_TRUE(feature.geometry.IsValid()) << id;
}

TEST_F(Live, AccountsForEveryFrameAtAnyPace) {
    // Unthrottled replay into a queue of one: how many are dropped depends on the machine, the sum does not.
    ReplaySource source(demo_->flight, fast(true));
    LiveOptions o = options(1);
    o.maxFrames = 18;
    LiveRunner runner(source, demo_->library, *registry_, o);
    const LiveResult result = runner.run();
    EXPECT_EQ(result.stats.received, 18);
    EXPECT_EQ(result.stats.received, result.stats.processed + result.stats.dropped + result.stats.failed);
    ASSERT_TRUE(result.map.has_value());
    EXPECT_EQ(result.map->footprints().size(), static_cast<std::size_t>(result.stats.processed));
}

TEST_F(Live, StopEndsTheRunWithEveryProcessedFrameInTheMap) {
    ReplaySource source(demo_->flight, fast(true));
    RunFeedback feedback;
    LiveRunner runner(source, demo_->library, *registry_, options(2), &feedback);
    int calls = 0;
    feedback.setFrameDoneCallback([&](const FrameDoneEvent&) {
        if (++calls == 2) runner.stop();
    });
    const LiveResult result = runner.run();
    EXPECT_EQ(result.stats.processed, 2);
    EXPECT_EQ(result.stats.received, result.stats.processed + result.stats.dropped);
    ASSERT_TRUE(result.map.has_value());
    EXPECT_EQ(result.map->footprints().size(), 2u);
}

TEST_F(Live, BadFramesAreCountedNamedAndSkipped) {
    Flight broken = demo_->flight;
    broken.frames[2].cube = dir_->path() / "gone.img";
    ReplaySource source(broken, fast());
    LiveRunner runner(source, demo_->library, *registry_, options(16));
    const LiveResult result = runner.run();
    EXPECT_EQ(result.stats.received, 6);
    EXPECT_EQ(result.stats.failed, 1);
    EXPECT_EQ(result.stats.processed, 5);
    ASSERT_EQ(result.errors.size(), 1u);
    EXPECT_TRUE(contains(result.errors[0], "gone.img"));
}

TEST_F(Live, AFrameOfTheWrongSizeIsRefusedAndTheMapStaysConsistent) {
    Flight other = demo_->flight;
    other.camera.widthPx = 50;  // the cubes are 48 px wide
    ReplaySource source(other, fast());
    LiveRunner runner(source, demo_->library, *registry_, options(16));
    const LiveResult result = runner.run();
    EXPECT_EQ(result.stats.failed, 6);
    EXPECT_EQ(result.stats.processed, 0);
    ASSERT_FALSE(result.errors.empty());
    EXPECT_TRUE(contains(result.errors[0], "48 x 48 px, the camera 50 x 48"));
    ASSERT_TRUE(result.map.has_value());
    EXPECT_TRUE(result.map->footprints().empty());
}

class FailingSource : public FrameSource {
  public:
    std::string description() const override { return "broken camera"; }
    SourceCapabilities capabilities() const override { return {}; }
    FlightCamera camera() const override { return {}; }
    void start() override { throw Error("camera: not connected"); }
    void stop() override {}
    NextStatus next(int, Frame&) override { return NextStatus::End; }
};

TEST_F(Live, ASourceThatCannotStartIsReported) {
    FailingSource source;
    LiveRunner runner(source, demo_->library, *registry_, options(2));
    EXPECT_TRUE(contains(errorOf([&] { runner.run(); }), "camera: not connected"));
    EXPECT_TRUE(contains(errorOf([&] { source.seek(0); }), "broken camera is not seekable"));
}

TEST(LivePercentile, NearestRank) {
    EXPECT_EQ(percentileMs({}, 50), 0);
    EXPECT_EQ(percentileMs({5}, 95), 5);
    EXPECT_EQ(percentileMs({4, 1, 3, 2}, 50), 2);
    std::vector<double> hundred;
    for (int i = 100; i >= 1; --i) hundred.push_back(i);
    EXPECT_EQ(percentileMs(hundred, 95), 95);
    EXPECT_EQ(percentileMs(hundred, 100), 100);
}

// A library change during the run (the GUI's "add a class" mid-flight) takes effect from the next frame:
// grass renamed "lawn" under a new id, so every later frame labels lawn, never grass, and the map's new
// features carry the new name.
TEST_F(Live, LibraryUpdateTakesEffectFromTheNextFrame) {
    ReplaySource source(demo_->flight, fast());
    RunFeedback feedback;
    LiveRunner runner(source, demo_->library, *registry_, options(16), &feedback);
    const int grassId = demo_->library.findByName("grass")->id;
    SpectralLibrary updated = demo_->library;
    SpectralClass lawn = *updated.findByName("grass");
    updated.removeClass(grassId);
    lawn.id = 0;
    lawn.name = "lawn";
    const int lawnId = updated.addClass(lawn).id;
    std::vector<std::set<int>> labelsPerFrame;
    feedback.setFrameDoneCallback([&](const FrameDoneEvent& e) {
        ASSERT_NE(e.labels, nullptr);
        ASSERT_NE(e.cube, nullptr);
        EXPECT_EQ(e.labels->size(), static_cast<std::size_t>(e.cube->width()) * e.cube->height());
        labelsPerFrame.emplace_back(e.labels->begin(), e.labels->end());
        if (labelsPerFrame.size() == 1) runner.updateLibrary(updated);
    });
    const LiveResult result = runner.run();
    ASSERT_EQ(labelsPerFrame.size(), 6u);
    EXPECT_TRUE(labelsPerFrame[0].count(grassId)) << "the first frame sees grass";
    EXPECT_FALSE(labelsPerFrame[0].count(lawnId));
    int lawnFrames = 0;
    for (std::size_t f = 1; f < labelsPerFrame.size(); ++f) {
        EXPECT_FALSE(labelsPerFrame[f].count(grassId)) << "frame " << f;
        lawnFrames += labelsPerFrame[f].count(lawnId) ? 1 : 0;
    }
    EXPECT_GT(lawnFrames, 0);
    ASSERT_TRUE(result.map.has_value());
    bool lawnFeature = false;
    for (const auto& [id, f] : result.map->features())
        if (f.classId == lawnId) {
            lawnFeature = true;
            EXPECT_EQ(f.className, "lawn");
        }
    EXPECT_TRUE(lawnFeature);
}

}  // namespace
}  // namespace spectramap
