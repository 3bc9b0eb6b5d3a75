// Performance tests (OpenCV's perf/ beside test/): timings, run by hand, not by CTest:
//   build/bin/spectramap_perf_tests
// The segmentation benchmark here is the one `spectramap-cli bench --segmentation` prints.
#include <gtest/gtest.h>

#include <cstdio>

#include "bench/segmentationbench.h"

using namespace spectramap;

TEST(SegmentationPerf, SegmentationBenchOnTheGeneratedFrame) {
    SegmentationBenchOptions options;
    const SegmentationBenchResult result = runSegmentationBench(options);
    std::printf("%s", formatSegmentationBench(result).c_str());
    EXPECT_GT(result.regionsBefore, 1000);
}
