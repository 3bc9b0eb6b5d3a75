// The one pipeline: its pixel-space stage (segmentFrame), the per-region scores, the options' JSON, and
// processFlight as the live loop over a replay that never drops a frame.
#include <gtest/gtest.h>

#include <QJsonObject>

#include <opencv2/imgproc.hpp>

#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "cube/labelmat.h"
#include "demo/demoflight.h"
#include "errors.h"
#include "labelart.h"
#include "pipeline/flightprocessor.h"
#include "pipeline/framesegmentation.h"
#include "pipeline/pipelineoptionsjson.h"
#include "plugin/pluginregistry.h"
#include "segment/majorityfilter.h"
#include "segment/polygonstats.h"
#include "smalldemoflight.h"
#include "testdata.h"
#include "util/error.h"

namespace spectramap {
namespace {

// Blobs of a few classes with speckle between them: regions of every size.
LabelImage blobLabels(int size, unsigned seed) {
    cv::Mat labels = test::randomLabels(size / 8, size / 8, 4, seed);
    cv::Mat large;
    cv::resize(labels, large, cv::Size(size, size), 0, 0, cv::INTER_NEAREST);
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> at(0, size - 1), label(0, 3);
    for (int i = 0; i < size * 2; ++i)
        large.at<std::uint16_t>(at(rng), at(rng)) = static_cast<std::uint16_t>(label(rng));
    return labelImageFromMat(large);
}

TEST(FrameSegmentation, FiltersByGroundAreaAndApproximatesWithinTheTolerance) {
    const LabelImage labels = blobLabels(160, 3);
    const double pixelAreaM2 = 0.0004;  // 2 cm pixels
    SegmentOptions options;
    options.minAreaM2 = 0.004;  // 10 pixels
    options.tolerancePx = 1.5;
    const FrameSegmentation out = segmentFrame(labels, pixelAreaM2, options);
    EXPECT_GT(out.filter.regionsBefore, out.regions.regionCount()) << "speckle was absorbed";
    // Absorbed regions are gone, and same-class neighbours that came to touch merged.
    EXPECT_LE(out.regions.regionCount(), out.filter.regionsBefore - out.filter.regionsAbsorbed);
    for (const RegionInfo& region : out.regions.regions)
        EXPECT_GE(region.pixelArea, 10) << "no region left under the minimum ground area";
    ASSERT_EQ(out.polygons.size(), static_cast<std::size_t>(out.regions.regionCount()));
    const ApproximationReport report = compareApproximation(out.regions.toRegions(), out.polygons, true);
    EXPECT_LT(report.verticesAfter, report.verticesBefore) << "the polygons were approximated";
    EXPECT_LE(report.maxHausdorffPx, options.tolerancePx + 0.5);

    // Exact boundaries: the polygons are the regions' own.
    options.approximation = std::nullopt;
    const FrameSegmentation exact = segmentFrame(labels, pixelAreaM2, options);
    EXPECT_EQ(exact.regions.labels, out.regions.labels) << "the filter does not depend on the approximation";
    const ApproximationReport none = compareApproximation(exact.regions.toRegions(), exact.polygons, true);
    EXPECT_EQ(none.verticesAfter, none.verticesBefore);
    EXPECT_NEAR(none.maxHausdorffPx, 0.0, 1e-9);
    EXPECT_EQ(exact.times.approximationMs, 0.0);

    // No filter: every region of the labels as they came.
    options.minAreaM2 = 0;
    const FrameSegmentation unfiltered = segmentFrame(labels, 0.0, options);
    EXPECT_EQ(unfiltered.regions.labels, labels.labels);
    EXPECT_EQ(unfiltered.regions.regionCount(), unfiltered.filter.regionsBefore);
}

TEST(FrameSegmentation, TheMajorityFilterRunsFirstWhenAsked) {
    const LabelImage labels = blobLabels(96, 5);
    SegmentOptions options;
    options.majorityPx = 5;
    options.approximation = std::nullopt;
    const FrameSegmentation out = segmentFrame(labels, 0.0, options);
    EXPECT_EQ(out.regions.labels, majorityFilter(labels, 5).labels);
    EXPECT_LT(out.filter.regionsBefore, extractRegions(labels).regionCount()) << "speckle smoothed away";
    options.majorityPx = 4;
    EXPECT_THROW(segmentFrame(labels, 0.0, options), Error);
}

TEST(FrameSegmentation, TheAreaFilterNeedsThePixelsGroundArea) {
    SegmentOptions options;
    options.minAreaM2 = 0.1;
    for (double pixelAreaM2 : {0.0, -1.0, std::nan("")}) {
        try {
            segmentFrame(blobLabels(16, 1), pixelAreaM2, options);
            FAIL() << "no pixel area: " << pixelAreaM2;
        } catch (const Error& e) {
            EXPECT_TRUE(test::contains(e.what(), "ground area of a pixel")) << e.what();
        }
    }
    options.minAreaM2 = -1;
    EXPECT_THROW(segmentFrame(blobLabels(16, 1), 1.0, options), Error);
}

TEST(FrameSegmentation, ACanceledFeedbackStopsIt) {
    Feedback feedback;
    feedback.cancel();
    EXPECT_THROW(segmentFrame(blobLabels(32, 2), 1.0, SegmentOptions{}, &feedback), Canceled);
}

// The plain way: a region id per pixel, and a sum per id.
std::vector<double> meanScoresByPixel(const RegionMap& regions, const std::vector<float>& scores) {
    const cv::Mat ids = regions.regionIdImage();
    std::vector<double> sum(regions.regionCount(), 0.0), count(regions.regionCount(), 0.0);
    for (int y = 0; y < regions.height; ++y)
        for (int x = 0; x < regions.width; ++x) {
            const float s = scores[regions.index(x, y)];
            if (!std::isfinite(s)) continue;
            sum[ids.at<std::int32_t>(y, x)] += s;
            count[ids.at<std::int32_t>(y, x)] += 1;
        }
    std::vector<double> mean(sum.size(), std::nan(""));
    for (std::size_t i = 0; i < sum.size(); ++i)
        if (count[i] > 0) mean[i] = sum[i] / count[i];
    return mean;
}

TEST(RegionMeanScores, MatchesAPlainPerPixelMean) {
    const LabelImage labels = blobLabels(96, 7);
    const RegionMap regions = extractRegions(labels);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> score(0.0f, 0.5f);
    std::vector<float> scores(labels.pixelCount());
    for (float& s : scores) s = score(rng);
    // A region whose every score is missing (no valid spectrum) has no mean.
    for (int y = 0; y < regions.height; ++y)
        for (int x = 0; x < regions.width; ++x)
            if (regions.regionAt(x, y) == 0 || (x + y) % 17 == 0) scores[regions.index(x, y)] = std::nanf("");
    const std::vector<double> fast = regionMeanScores(regions, scores);
    const std::vector<double> plain = meanScoresByPixel(regions, scores);
    ASSERT_EQ(fast.size(), plain.size());
    EXPECT_TRUE(std::isnan(fast[0]));
    for (std::size_t i = 0; i < fast.size(); ++i) {
        if (std::isnan(plain[i])) {
            EXPECT_TRUE(std::isnan(fast[i])) << i;
        } else {
            EXPECT_NEAR(fast[i], plain[i], 1e-9) << i;
        }
    }
    EXPECT_THROW(regionMeanScores(regions, std::vector<float>(3)), Error);
}

TEST(PipelineOptionsJson, RoundTripsEveryField) {
    PipelineOptions options;
    options.classify.classifierId = "classifiers.chebyshev";
    options.classify.threshold = 0.25;
    options.classify.classThresholds = {{3, 0.1}, {12, 0.4}};
    options.classify.threads = 2;
    options.classify.bandSelection.excludeNm = {{1340, 1460}, {1790.5, 1960}};
    options.classify.bandSelection.useBands = {{1, 120}, {135, 135}, {140, 218}};
    options.segment.majorityPx = 5;
    options.segment.minAreaM2 = 0.35;
    options.segment.approximation = ApproximationMethod::DouglasPeucker;
    options.segment.tolerancePx = 1.25;
    options.headingReference = HeadingReference::GridNorth;
    options.keepGoing = true;
    QJsonObject json;
    json["other"] = "kept";
    writePipelineOptions(options, json);
    EXPECT_EQ(json.value("other").toString(), QString("kept"));
    EXPECT_EQ(json.value("approximation").toString(), QString("dp"));
    EXPECT_EQ(json.value("heading_north").toString(), QString("grid"));
    EXPECT_EQ(json.value("exclude_nm").toString(), QString("1340-1460,1790.5-1960"));
    EXPECT_EQ(json.value("bands").toString(), QString("1-120,135,140-218"));
    PipelineOptions back;
    readPipelineOptions(json, back);
    EXPECT_EQ(back, options);

    // Exact boundaries and the plugin's default threshold are values too, not missing keys.
    options.segment.approximation = std::nullopt;
    options.classify.threshold.reset();
    writePipelineOptions(options, json);
    PipelineOptions withThreshold;
    withThreshold.classify.threshold = 9.0;
    readPipelineOptions(json, withThreshold);
    EXPECT_FALSE(withThreshold.segment.approximation.has_value());
    EXPECT_EQ(withThreshold.classify.threshold, std::optional<double>(9.0)) << "no threshold key: kept";
}

TEST(PipelineOptionsJson, ReadsOlderFilesAndIgnoresWrongKinds) {
    QJsonObject old;
    old["measure"] = "SID";
    old["approximation"] = 2;      // the old code for Douglas-Peucker
    old["min_area_m2"] = "large";  // the wrong kind: ignored
    old["class_thresholds"] = QJsonObject{{"4", 0.2}, {"x", 0.3}, {"5", "high"}};
    old["exclude_nm"] = "1460-1340";  // no range: ignored
    old["bands"] = "0-5";              // bands count from 1: ignored
    PipelineOptions options;
    options.classify.bandSelection.excludeNm = {{400, 450}};
    options.classify.bandSelection.useBands = {{2, 4}};
    options.segment.minAreaM2 = 0.5;
    readPipelineOptions(old, options);
    EXPECT_EQ(options.classify.classifierId, "classifiers.sid");
    EXPECT_EQ(options.segment.approximation, ApproximationChoice(ApproximationMethod::DouglasPeucker));
    EXPECT_EQ(options.segment.minAreaM2, 0.5);
    EXPECT_EQ(options.classify.classThresholds, (std::map<int, double>{{4, 0.2}}));
    EXPECT_EQ(options.classify.bandSelection.excludeNm, (std::vector<NmRange>{{400, 450}}));
    EXPECT_EQ(options.classify.bandSelection.useBands, (std::vector<BandRange>{{2, 4}}));
    old["approximation"] = 0;
    readPipelineOptions(old, options);
    EXPECT_FALSE(options.segment.approximation.has_value());
    EXPECT_EQ(classifierIdOfStoredName("classifiers.sam"), "classifiers.sam");
    EXPECT_EQ(classifierIdOfStoredName("Euclidean"), "classifiers.euclidean");
}

class OnePipeline : public test::SmallDemoFlightSuite {};

// However slow the frames are to process, a batch run drops none and holds one frame at a time, and the
// feedback sees every frame start and finish, in order.
TEST_F(OnePipeline, ABatchRunNeverDropsAFrameAndReportsEachInOrder) {
    RunFeedback feedback;
    std::vector<std::int64_t> startedIndex;
    std::vector<int> startedIds, doneIds;
    std::vector<std::size_t> footprints;
    feedback.setFrameStartedCallback([&](const FrameStartedEvent& e) {
        startedIndex.push_back(e.index);
        startedIds.push_back(e.frameId);
        EXPECT_EQ(e.total, std::optional<int>(6));
        EXPECT_TRUE(test::contains(e.origin, "frame_")) << e.origin;
    });
    feedback.setFrameDoneCallback([&](const FrameDoneEvent& e) {
        doneIds.push_back(e.outcome.frameId);
        ASSERT_NE(e.map, nullptr);
        footprints.push_back(e.map->footprints().size());
        EXPECT_EQ(e.queued, 0u) << "the next frame is read once this one is done: one frame in memory";
        std::this_thread::sleep_for(std::chrono::milliseconds(40));  // a slow pipeline
    });
    const ProcessResult result =
        processFlight(demo_->flight, demo_->library, *registry_, PipelineOptions{}, &feedback);
    std::vector<int> ids;
    for (const FlightFrame& f : demo_->flight.frames) ids.push_back(f.id);
    EXPECT_EQ(startedIds, ids);
    EXPECT_EQ(doneIds, ids);
    EXPECT_EQ(startedIndex, (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(footprints, (std::vector<std::size_t>{1, 2, 3, 4, 5, 6})) << "the map grows a frame at a time";
    EXPECT_EQ(result.stats.dropped, 0);
    EXPECT_EQ(result.stats.processed, 6);
    EXPECT_EQ(result.stats.received, 6);
    EXPECT_FALSE(result.canceled);
}

TEST_F(OnePipeline, ACancelKeepsTheFramesDoneAndLeavesTheRestOut) {
    RunFeedback feedback;
    int done = 0;
    feedback.setFrameDoneCallback([&](const FrameDoneEvent&) {
        if (++done == 2) feedback.cancel();
    });
    const ProcessResult result =
        processFlight(demo_->flight, demo_->library, *registry_, PipelineOptions{}, &feedback);
    EXPECT_TRUE(result.canceled);
    EXPECT_EQ(result.frames.size(), 2u);
    EXPECT_EQ(result.map.footprints().size(), 2u);
}

// A frame that cannot be read is a failed frame in its place, with its own id, whether the run stops there
// (the first error, thrown) or keeps going.
TEST_F(OnePipeline, AnUnreadableFrameKeepsItsIdAndPlace) {
    Flight flight = demo_->flight;
    flight.frames[3].cube = dir_->path() / "missing.img";
    PipelineOptions options;
    options.keepGoing = true;
    const ProcessResult result = processFlight(flight, demo_->library, *registry_, options);
    ASSERT_EQ(result.frames.size(), 6u);
    EXPECT_FALSE(result.frames[3].ok);
    EXPECT_EQ(result.frames[3].frameId, flight.frames[3].id);
    EXPECT_TRUE(test::contains(result.frames[3].error, "missing.img"));
    EXPECT_EQ(result.failedFrames(), 1);
    EXPECT_EQ(result.map.footprints().size(), 5u);

    // Without keepGoing the first bad frame is the error, even when a later one is bad too.
    flight.frames[4].pose.heightAglM = 0;
    options.keepGoing = false;
    try {
        processFlight(flight, demo_->library, *registry_, options);
        FAIL() << "a missing cube went through";
    } catch (const Error& e) {
        EXPECT_TRUE(test::contains(e.what(), "missing.img")) << e.what();
    }
}

// The flight's camera names bands to leave out: a run that chooses none takes them, one that chooses its own
// takes its own. A camera selection that leaves no band shows it reached the classifier.
TEST_F(OnePipeline, TheCamerasBandSelectionAppliesWhereTheRunChoosesNone) {
    Flight flight = demo_->flight;
    flight.frames.resize(1);
    flight.camera.bandSelection.excludeNm = {{300, 1100}};
    try {
        processFlight(flight, demo_->library, *registry_, PipelineOptions{});
        FAIL() << "a camera selection leaving no band went through";
    } catch (const Error& e) {
        EXPECT_TRUE(test::contains(e.what(), "--exclude-nm 300-1100 leaves no band of 24")) << e.what();
    }
    PipelineOptions own;
    own.classify.bandSelection.useBands = {{1, 20}};
    const ProcessResult result = processFlight(flight, demo_->library, *registry_, own);
    EXPECT_EQ(result.stats.processed, 1);
    EXPECT_TRUE(result.frames[0].ok) << result.frames[0].error;
}

}  // namespace
}  // namespace spectramap
