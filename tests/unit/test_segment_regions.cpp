// Edge image, regions, contours and their hierarchy (issue 4): golden cases and random images checked against
// plain reference implementations (naive 8-neighbour edges, OpenCV connected components, Suzuki border
// following via cv::findContours on every region's mask, GEOS validity and coverage).
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <map>
#include <set>

#include "bench/syntheticlabels.h"
#include "labelart.h"
#include "segment/edgedetection.h"
#include "segment/polygonvalidation.h"
#include "segment/regionextraction.h"
#include "suzukitopology.h"

using namespace spectramap;
using namespace spectramap::test;

namespace {

cv::Mat naiveEdges(const cv::Mat& labels) {
    cv::Mat edges(labels.size(), CV_8UC1, cv::Scalar(0));
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= labels.cols || ny >= labels.rows) continue;
                    if (labels.at<std::uint16_t>(ny, nx) != labels.at<std::uint16_t>(y, x))
                        edges.at<std::uint8_t>(y, x) = 255;
                }
    return edges;
}

Ring ring(std::initializer_list<GridPoint> points) {
    Ring r(points);
    canonicalizeRing(r);
    return r;
}

// The region whose first pixel (raster order) is (x, y).
int regionWithPixel(const RegionMap& map, int x, int y) {
    return map.regionAt(x, y);
}

int referenceRegionCount(const cv::Mat& labels) {
    double maxLabel = 0;
    cv::minMaxLoc(labels, nullptr, &maxLabel);
    int total = 0;
    for (int c = 0; c <= static_cast<int>(maxLabel); ++c) {
        cv::Mat mask = labels == c, cc;
        total += cv::connectedComponents(mask, cc, 4) - 1;
    }
    return total;
}

void expectCoverage(const RegionMap& map) {
    const std::vector<Region> regions = map.toRegions();
    const CoverageCheck check = checkCoverage(regions, map.width, map.height);
    for (int id : check.invalidRegions)
        ADD_FAILURE() << "invalid polygon " << polygonWkt(regions[id].polygon);
    EXPECT_NEAR(check.overlapAreaPx(), 0.0, 1e-6);
    EXPECT_NEAR(check.gapAreaPx(), 0.0, 1e-6);
    for (const Region& r : regions) EXPECT_EQ(polygonArea2(r.polygon), 2 * r.pixelArea) << "region " << r.id;
}

}  // namespace

TEST(EdgeDetection, MatchesNaiveEightNeighbourLoopOnRandomImages) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const int w = 1 + static_cast<int>(seed * 7 % 41), h = 1 + static_cast<int>(seed * 13 % 37);
        for (const cv::Mat& labels : {randomLabels(w, h, 3, seed), blobbyLabels(w, h, 4, seed)}) {
            const cv::Mat fast = detectEdges(labels);
            const cv::Mat slow = naiveEdges(labels);
            EXPECT_EQ(cv::countNonZero(fast != slow), 0) << w << "x" << h << " seed " << seed;
        }
    }
}

TEST(EdgeDetection, MarksBothSidesOfABoundaryAndNothingInUniformAreas) {
    const cv::Mat labels = labelsFromArt({"0000", "0110", "0110", "0000"});
    const cv::Mat edges = detectEdges(labels);
    EXPECT_EQ(cv::countNonZero(edges), 16);  // every pixel touches the 2x2 square
    const cv::Mat uniform = labelsFromArt({"333", "333"});
    EXPECT_EQ(cv::countNonZero(detectEdges(uniform)), 0);
    const cv::Mat diagonal = labelsFromArt({"100", "000", "000"});
    const cv::Mat e = detectEdges(diagonal);
    EXPECT_EQ(e.at<std::uint8_t>(1, 1), 255);  // 8-neighbourhood: the diagonal neighbour counts
    EXPECT_EQ(e.at<std::uint8_t>(2, 2), 0);
}

TEST(RegionExtraction, RectangleKeepsFourCornersAndIsAHoleOfTheBackground) {
    cv::Mat labels(8, 10, CV_16UC1, cv::Scalar(0));
    labels(cv::Rect(2, 3, 5, 3)).setTo(1);
    const RegionMap map = regionsOf(labels);
    ASSERT_EQ(map.regionCount(), 2);
    const int rect = regionWithPixel(map, 2, 3);
    const int background = regionWithPixel(map, 0, 0);
    const GridPolygon p = map.polygon(rect);
    ASSERT_EQ(p.rings.size(), 1u);
    EXPECT_EQ(p.rings[0], ring({{2, 3}, {7, 3}, {7, 6}, {2, 6}}));
    EXPECT_EQ(map.regions[rect].pixelArea, 15);
    EXPECT_EQ(map.regions[rect].classId, 1);
    EXPECT_EQ(map.regions[rect].parent, background);
    const GridPolygon bg = map.polygon(background);
    ASSERT_EQ(bg.rings.size(), 2u);
    EXPECT_EQ(bg.rings[0], ring({{0, 0}, {10, 0}, {10, 8}, {0, 8}}));
    EXPECT_EQ(bg.rings[1], ring({{2, 3}, {2, 6}, {7, 6}, {7, 3}}));
    EXPECT_EQ(map.regions[background].parent, -1);
    expectCoverage(map);
}

TEST(RegionExtraction, OnePixelRegionIsAUnitSquare) {
    const RegionMap map = regionsOf(labelsFromArt({"000", "010", "000"}));
    ASSERT_EQ(map.regionCount(), 2);
    const GridPolygon p = map.polygon(regionWithPixel(map, 1, 1));
    ASSERT_EQ(p.rings.size(), 1u);
    EXPECT_EQ(p.rings[0], ring({{1, 1}, {2, 1}, {2, 2}, {1, 2}}));
    EXPECT_GT(signedArea2(p.rings[0]), 0);
    expectCoverage(map);
}

TEST(RegionExtraction, LShapeHasSixVertices) {
    const RegionMap map = regionsOf(labelsFromArt({"1000", "1000", "1110"}));
    const GridPolygon p = map.polygon(regionWithPixel(map, 0, 0));
    ASSERT_EQ(p.rings.size(), 1u);
    EXPECT_EQ(p.rings[0], ring({{0, 0}, {1, 0}, {1, 2}, {3, 2}, {3, 3}, {0, 3}}));
    expectCoverage(map);
}

TEST(RegionExtraction, DiscAreaIsItsPixelCount) {
    cv::Mat labels(41, 41, CV_16UC1, cv::Scalar(2));
    cv::circle(labels, {20, 20}, 15, cv::Scalar(5), cv::FILLED);
    const RegionMap map = regionsOf(labels);
    ASSERT_EQ(map.regionCount(), 2);
    const int disc = regionWithPixel(map, 20, 20);
    EXPECT_EQ(map.regions[disc].pixelArea, cv::countNonZero(labels == 5));
    EXPECT_EQ(map.regions[disc].parent, regionWithPixel(map, 0, 0));
    expectCoverage(map);
}

TEST(ContourHierarchy, RingWithHoleAndNestedIslands) {
    const RegionMap map = regionsOf(labelsFromArt({
        "000000000",
        "011111110",
        "012222210",
        "012333210",
        "012343210",
        "012333210",
        "012222210",
        "011111110",
        "000000000",
    }));
    ASSERT_EQ(map.regionCount(), 5);
    int previous = -1;
    for (int depth = 0; depth < 5; ++depth) {
        const int r = regionWithPixel(map, depth, depth);
        EXPECT_EQ(map.regions[r].classId, depth);
        EXPECT_EQ(map.regions[r].parent, previous) << "depth " << depth;
        EXPECT_EQ(map.polygon(r).rings.size(), depth < 4 ? 2u : 1u);
        previous = r;
    }
    expectCoverage(map);
}

TEST(ContourHierarchy, SiblingsInsideAHoleShareTheParent) {
    const RegionMap map = regionsOf(labelsFromArt({
        "0000000",
        "0122330",
        "0122330",
        "0444440",
        "0000000",
    }));
    const int outer = regionWithPixel(map, 0, 0);
    for (auto [x, y] : {std::pair{1, 1}, {2, 1}, {4, 1}, {1, 3}})
        EXPECT_EQ(map.regions[map.regionAt(x, y)].parent, outer);
    expectCoverage(map);
}

TEST(RegionExtraction, RegionsTouchingTheBorderAndEachOtherCloseAlongTheFrame) {
    const RegionMap map = regionsOf(labelsFromArt({"1122", "1122", "3344"}));
    ASSERT_EQ(map.regionCount(), 4);
    EXPECT_EQ(map.polygon(map.regionAt(0, 0)).rings[0], ring({{0, 0}, {2, 0}, {2, 2}, {0, 2}}));
    EXPECT_EQ(map.polygon(map.regionAt(3, 2)).rings[0], ring({{2, 2}, {4, 2}, {4, 3}, {2, 3}}));
    for (const auto& info : map.regions) EXPECT_EQ(info.parent, -1);
    // The shared boundary is one arc, used forwards by one region and backwards by the other.
    for (const auto& arc : map.graph.arcs) EXPECT_NE(arc.leftRegion, arc.rightRegion);
    expectCoverage(map);
}

TEST(RegionExtraction, CheckerboardCornersGiveSeparateSquaresUnder4Connectivity) {
    const RegionMap map = regionsOf(labelsFromArt({"1212", "2121", "1212"}));
    EXPECT_EQ(map.regionCount(), 12);
    for (int r = 0; r < map.regionCount(); ++r) {
        const GridPolygon p = map.polygon(r);
        ASSERT_EQ(p.rings.size(), 1u);
        EXPECT_EQ(p.rings[0].size(), 4u);
    }
    expectCoverage(map);
}

TEST(RegionExtraction, DiagonalTouchInsideOneRegionGivesAHoleTouchingTheOuterRing) {
    // Region 1 surrounds the 2 at (1,1), which touches the 2 at (2,0) diagonally: the 2s are separate
    // regions, and region 1's hole touches its outer ring at the shared corner (valid, not a self-touching
    // ring).
    const RegionMap map = regionsOf(labelsFromArt({"112", "121", "111"}));
    const int one = map.regionAt(0, 0);
    const GridPolygon p = map.polygon(one);
    ASSERT_EQ(p.rings.size(), 2u);
    EXPECT_TRUE(isValidPolygon(p)) << polygonWkt(p);
    EXPECT_EQ(map.regions[map.regionAt(1, 1)].parent, one);
    expectCoverage(map);
}

TEST(RegionExtraction, RandomImagesMatchConnectedComponentsSuzukiAndGeos) {
    for (unsigned seed = 1; seed <= 8; ++seed) {
        const int w = 10 + static_cast<int>(seed * 5 % 23), h = 8 + static_cast<int>(seed * 11 % 19);
        for (const cv::Mat& labels :
             {randomLabels(w, h, seed % 2 ? 2 : 4, seed), blobbyLabels(w, h, 3, seed)}) {
            const RegionMap map = regionsOf(labels);
            ASSERT_EQ(map.regionCount(), referenceRegionCount(labels));
            const auto suzuki = suzukiRegionTopology(map);
            for (int r = 0; r < map.regionCount(); ++r) {
                EXPECT_EQ(static_cast<int>(map.graph.regionRings[r].size()) - 1, suzuki[r].holes)
                    << "region " << r << " seed " << seed;
                EXPECT_EQ(map.regions[r].parent, suzuki[r].parent) << "region " << r << " seed " << seed;
            }
            std::int64_t total = 0;
            for (const auto& info : map.regions) total += info.pixelArea;
            EXPECT_EQ(total, static_cast<std::int64_t>(w) * h);
            expectCoverage(map);
        }
    }
}

TEST(RegionExtraction, RegionIdImageAgreesWithRuns) {
    const cv::Mat labels = blobbyLabels(30, 20, 3, 7);
    const RegionMap map = regionsOf(labels);
    const cv::Mat ids = map.regionIdImage();
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 30; ++x) {
            const int r = ids.at<std::int32_t>(y, x);
            ASSERT_EQ(map.regionAt(x, y), r);
            ASSERT_EQ(map.regions[r].classId, labels.at<std::uint16_t>(y, x));
        }
}

TEST(RegionExtraction, EmptyAndSinglePixelImages) {
    const RegionMap empty = regionsOf(cv::Mat(0, 0, CV_16UC1));
    EXPECT_EQ(empty.regionCount(), 0);
    const RegionMap one = regionsOf(labelsFromArt({"7"}));
    ASSERT_EQ(one.regionCount(), 1);
    EXPECT_EQ(one.polygon(0).rings[0], ring({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
}

TEST(ContourHierarchy, SuzukiBorderFollowingAgreesOnAGeneratedFrame) {
    SyntheticLabelOptions options;
    options.width = 260;
    options.height = 200;
    options.featureSizePx = 40;
    options.islandCount = 120;
    options.speckleCount = 100;
    const RegionMap map = regionsOf(generateSyntheticLabels(options));
    const auto suzuki = suzukiRegionTopology(map);
    int withParent = 0, withHoles = 0;
    for (int r = 0; r < map.regionCount(); ++r) {
        EXPECT_EQ(static_cast<int>(map.graph.regionRings[r].size()) - 1, suzuki[r].holes) << "region " << r;
        EXPECT_EQ(map.regions[r].parent, suzuki[r].parent) << "region " << r;
        withParent += map.regions[r].parent >= 0;
        withHoles += suzuki[r].holes > 0;
        EXPECT_FALSE(suzuki[r].outerBorder.empty());
    }
    EXPECT_GT(withParent, 50);
    EXPECT_GT(withHoles, 10);
}

TEST(RegionExtraction, OneRowAndOneColumnFrames) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
        for (const cv::Mat& labels : {randomLabels(17, 1, 3, seed), randomLabels(1, 13, 3, seed)}) {
            const RegionMap map = regionsOf(labels);
            ASSERT_EQ(map.regionCount(), referenceRegionCount(labels));
            expectCoverage(map);
        }
    }
}

TEST(PolygonValidation, CoverageCheckSeesOverlapsGapsAndInvalidRings) {
    auto square = [](int id, int x0, int y0, int x1, int y1) {
        Region r;
        r.id = id;
        r.polygon.rings = {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}};
        return r;
    };
    const CoverageCheck good = checkCoverage({square(0, 0, 0, 2, 4), square(1, 2, 0, 4, 4)}, 4, 4);
    EXPECT_TRUE(good.ok());
    const CoverageCheck overlap = checkCoverage({square(0, 0, 0, 3, 4), square(1, 2, 0, 4, 4)}, 4, 4);
    EXPECT_NEAR(overlap.overlapAreaPx(), 4.0, 1e-9);
    EXPECT_FALSE(overlap.ok());
    const CoverageCheck gap = checkCoverage({square(0, 0, 0, 1, 4), square(1, 2, 0, 4, 4)}, 4, 4);
    EXPECT_NEAR(gap.gapAreaPx(), 4.0, 1e-9);
    Region bowtie;
    bowtie.polygon.rings = {{{0, 0}, {4, 4}, {4, 0}, {0, 4}}};
    EXPECT_FALSE(isValidPolygon(bowtie.polygon));
    // A ring touching itself at a point (the pinch 8-connectivity would give) is invalid too.
    GridPolygon pinched;
    pinched.rings = {{{0, 0}, {1, 0}, {1, 1}, {2, 1}, {2, 2}, {1, 2}, {1, 1}, {0, 1}}};
    EXPECT_FALSE(isValidPolygon(pinched));
}
