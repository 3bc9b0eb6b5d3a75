// The area filter (the paper's Eq. 1): units, absorption rules, and agreement with a fresh extraction of the
// filtered label raster (raster and polygons agree). These tests run the region-level filter, the reference
// the raster sieve is checked against in test_segment_sieve.cpp.
#include <gtest/gtest.h>

#include <cmath>

#include "bench/syntheticlabels.h"
#include "labelart.h"
#include "regionmapcheck.h"
#include "segment/areafilter.h"
#include "segment/polygonvalidation.h"
#include "util/error.h"

using namespace spectramap;
using namespace spectramap::test;

TEST(AreaFilter, PixelAreaFollowsEquationOneForSquareAndSeparateFieldsOfView) {
    const FrameGeometry square = FrameGeometry::square(100, 100, 10.0, 90.0);
    EXPECT_NEAR(square.groundWidthM(), 20.0, 1e-9);  // 2 h tan(45 deg)
    EXPECT_NEAR(square.frameAreaM2(), 400.0, 1e-9);
    EXPECT_NEAR(square.pixelAreaM2(), 0.04, 1e-12);
    const FrameGeometry wide{200, 100, 10.0, 90.0, 60.0};
    EXPECT_NEAR(wide.frameAreaM2(), 20.0 * 2.0 * 10.0 * std::tan(M_PI / 6.0), 1e-9);
    EXPECT_NEAR(wide.pixelAreaM2(), wide.frameAreaM2() / 20000.0, 1e-15);
    // The paper's setting: 1886 pixels square; doubling the height quadruples the pixel footprint.
    const FrameGeometry low = FrameGeometry::square(1886, 1886, 20.0, 30.0);
    const FrameGeometry high = FrameGeometry::square(1886, 1886, 40.0, 30.0);
    EXPECT_NEAR(high.pixelAreaM2() / low.pixelAreaM2(), 4.0, 1e-12);
}

TEST(AreaFilter, RejectsUnusableGeometry) {
    RegionMap map = regionsOf(labelsFromArt({"01", "10"}));
    EXPECT_THROW(filterSmallRegions(map, FrameGeometry::square(2, 2, 10.0, 0.0), 1.0), Error);
    EXPECT_THROW(filterSmallRegions(map, FrameGeometry::square(2, 2, 10.0, 180.0), 1.0), Error);
    EXPECT_THROW(filterSmallRegions(map, FrameGeometry::square(2, 2, -1.0, 60.0), 1.0), Error);
    EXPECT_THROW(filterSmallRegions(map, FrameGeometry::square(3, 2, 10.0, 60.0), 1.0), Error);
}

TEST(AreaFilter, MinimumIsInSquareMetresAndStrictlySmallerRegionsGo) {
    cv::Mat labels(100, 100, CV_16UC1, cv::Scalar(0));
    labels(cv::Rect(40, 40, 3, 3)).setTo(1);  // 9 pixels = 0.36 m^2 at 0.04 m^2 per pixel
    const FrameGeometry frame = FrameGeometry::square(100, 100, 10.0, 90.0);
    {
        RegionMap map = regionsOf(labels);
        const AreaFilterResult r = filterSmallRegions(map, frame, 0.36);
        EXPECT_EQ(r.regionsAbsorbed, 0);
        EXPECT_EQ(map.regionCount(), 2);
    }
    {
        RegionMap map = regionsOf(labels);
        const AreaFilterResult r = filterSmallRegions(map, frame, 0.3601);
        EXPECT_EQ(r.regionsAbsorbed, 1);
        EXPECT_EQ(r.pixelsRelabelled, 9);
        EXPECT_EQ(map.regionCount(), 1);
        EXPECT_EQ(cv::countNonZero(labelMat(map)), 0);  // the raster follows the polygons
        EXPECT_EQ(map.polygon(0).rings.size(), 1u);     // the hole is gone
    }
}

TEST(AreaFilter, IslandTakesTheClassOfItsSurroundingRegion) {
    RegionMap map = regionsOf(labelsFromArt({
        "2222222",
        "2222222",
        "2223222",
        "2222222",
        "1111111",
    }));
    filterSmallRegions(map, 2.0);
    EXPECT_EQ(map.at(3, 2), 2);
    EXPECT_EQ(map.regionCount(), 2);
    expectSameAsFreshExtraction(map);
}

TEST(AreaFilter, SmallRegionBetweenNeighboursJoinsItsParentOrTheLargest) {
    // The 3 lies in the 0's hole (its parent) but also touches the bigger 1 island: the parent wins.
    RegionMap withParent = regionsOf(labelsFromArt({
        "000000000000",
        "011111111110",
        "011111111110",
        "011111111130",
        "011111111110",
        "011111111110",
        "011111111110",
        "000000000000",
    }));
    ASSERT_GT(withParent.regions[withParent.regionAt(1, 1)].pixelArea,
              withParent.regions[withParent.regionAt(0, 0)].pixelArea);
    filterSmallRegions(withParent, 2.0);
    EXPECT_EQ(withParent.at(10, 3), 0);
    expectSameAsFreshExtraction(withParent);
    // Touching the frame between two top-level regions: the larger neighbour wins.
    RegionMap largest = regionsOf(labelsFromArt({
        "1111222",
        "1113222",
        "1111222",
    }));
    filterSmallRegions(largest, 2.0);
    EXPECT_EQ(largest.at(3, 1), 1);
    expectSameAsFreshExtraction(largest);
}

TEST(AreaFilter, SameClassRegionsThatComeToTouchBecomeOne) {
    // Absorbing the 2 into the big 1 region joins it to the small 1 on the right: one region, as a fresh
    // extraction of the filtered raster would see it.
    RegionMap map = regionsOf(labelsFromArt({
        "1111110000",
        "1111121000",
        "1111110000",
    }));
    const int before = map.regionCount();
    EXPECT_EQ(before, 4);
    filterSmallRegions(map, 2.0);
    EXPECT_EQ(map.regionCount(), 2);
    EXPECT_EQ(map.regions[map.regionAt(6, 1)].pixelArea, 19);
    expectSameAsFreshExtraction(map);
}

TEST(AreaFilter, EveryRegionSmallMergesDownToOne) {
    RegionMap map = regionsOf(randomLabels(12, 9, 3, 3));
    filterSmallRegions(map, 1e9);
    EXPECT_EQ(map.regionCount(), 1);
    expectSameAsFreshExtraction(map);
}

TEST(AreaFilter, MatchesFreshExtractionOnRandomImages) {
    for (unsigned seed = 1; seed <= 10; ++seed) {
        const cv::Mat labels =
            seed % 3 ? blobbyLabels(40 + seed, 30 + 2 * seed, 4, seed) : randomLabels(25, 20, 3, seed);
        for (double minPx : {2.0, 5.0, 30.0}) {
            RegionMap map = regionsOf(labels);
            const AreaFilterResult r = filterSmallRegions(map, minPx);
            EXPECT_EQ(r.regionsAfter, map.regionCount());
            for (const auto& info : map.regions) {
                if (map.regionCount() > 1) {
                    EXPECT_GE(static_cast<double>(info.pixelArea), minPx);
                }
            }
            // The raster and the regions agree pixel by pixel.
            for (int y = 0; y < map.height; ++y)
                for (int x = 0; x < map.width; ++x)
                    ASSERT_EQ(map.regions[map.regionAt(x, y)].classId, map.at(x, y));
            expectSameAsFreshExtraction(map);
            const CoverageCheck check = checkCoverage(map.toRegions(), map.width, map.height);
            EXPECT_TRUE(check.ok()) << "seed " << seed << " min " << minPx;
        }
    }
}

TEST(AreaFilter, GeneratedFrameKeepsOnlyLargeRegions) {
    SyntheticLabelOptions options;
    options.width = 300;
    options.height = 260;
    options.islandCount = 60;
    options.speckleCount = 80;
    RegionMap map = regionsOf(generateSyntheticLabels(options));
    const int before = map.regionCount();
    const AreaFilterResult r = filterSmallRegions(map, 50.0);
    EXPECT_LT(map.regionCount(), before);
    EXPECT_EQ(r.regionsBefore, before);
    expectSameAsFreshExtraction(map);
}
