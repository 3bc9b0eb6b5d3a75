// The threshold sweep: the grid of thresholds and the figures per threshold on a hand-made result.
#include <gtest/gtest.h>

#include <cmath>

#include "evaluate/thresholdsweep.h"
#include "util/feedback.h"

using namespace spectramap;

TEST(ThresholdSweep, GridIncludesBothEnds) {
    const std::vector<double> t = sweepThresholds(0.0, 0.3, 0.1);  // 0.3 / 0.1 is 2.9999... in doubles
    ASSERT_EQ(t.size(), 4u);
    EXPECT_DOUBLE_EQ(t.front(), 0.0);
    EXPECT_NEAR(t.back(), 0.3, 1e-12);
    EXPECT_EQ(sweepThresholds(1.0, 1.0, 0.5).size(), 1u);
    EXPECT_TRUE(sweepThresholds(1.0, 0.0, 0.5).empty());
    EXPECT_TRUE(sweepThresholds(0.0, 1.0, 0.0).empty());
}

TEST(ThresholdSweep, RejectsPixelsAboveEachThreshold) {
    // Four labelled pixels, all predicted right, with scores 0.1 .. 0.4; one unlabelled pixel.
    ClassificationResult result;
    result.width = 5;
    result.height = 1;
    result.labels = {1, 1, 2, 2, 1};
    result.bestScore = {0.1f, 0.2f, 0.3f, 0.4f, 0.0f};
    const std::vector<std::uint16_t> truth = {1, 1, 2, 2, 0};
    const std::vector<SweepRow> rows = thresholdSweep(result, truth, {0.05, 0.25, 0.5});
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_DOUBLE_EQ(rows[0].unknownFraction, 1.0);
    EXPECT_DOUBLE_EQ(rows[0].overallAccuracy, 0.0);
    EXPECT_DOUBLE_EQ(rows[1].unknownFraction, 0.5);
    EXPECT_DOUBLE_EQ(rows[1].overallAccuracy, 0.5);
    EXPECT_DOUBLE_EQ(rows[2].unknownFraction, 0.0);
    EXPECT_DOUBLE_EQ(rows[2].overallAccuracy, 1.0);
    EXPECT_DOUBLE_EQ(rows[2].kappa, 1.0);
    EXPECT_DOUBLE_EQ(rows[1].threshold, 0.25);
}

TEST(ThresholdSweep, StopsWhenCanceled) {
    ClassificationResult result;
    result.width = 1;
    result.height = 1;
    result.labels = {1};
    result.bestScore = {0.1f};
    Feedback feedback;
    feedback.cancel();
    EXPECT_THROW(thresholdSweep(result, {1}, {0.1, 0.2}, 0, &feedback), Canceled);
}
