// The area filter (the paper's Eq. 1): units, absorption rules, and agreement with a fresh extraction of the
// filtered label raster (raster and polygons agree).
#include <gtest/gtest.h>

#include <cmath>

#include "bench/syntheticlabels.h"
#include "labelart.h"
#include "segment/areafilter.h"
#include "segment/polygonvalidation.h"
#include "segment/speckfilter.h"
#include "util/error.h"

using namespace spectramap;
using namespace spectramap::test;

namespace {

// The filtered map must be exactly what extracting the filtered labels gives.
void expectSameAsFreshExtraction(const RegionMap& filtered) {
    const RegionMap fresh = extractRegions(filtered.image());
    ASSERT_EQ(filtered.regionCount(), fresh.regionCount());
    for (int r = 0; r < fresh.regionCount(); ++r) {
        EXPECT_EQ(filtered.regions[r].classId, fresh.regions[r].classId) << "region " << r;
        EXPECT_EQ(filtered.regions[r].pixelArea, fresh.regions[r].pixelArea) << "region " << r;
        EXPECT_EQ(filtered.regions[r].parent, fresh.regions[r].parent) << "region " << r;
        EXPECT_EQ(filtered.polygon(r).rings, fresh.polygon(r).rings) << "region " << r;
    }
    ASSERT_EQ(filtered.runs.size(), fresh.runs.size());
    for (std::size_t k = 0; k < fresh.runs.size(); ++k) {
        EXPECT_EQ(filtered.runs[k].x0, fresh.runs[k].x0);
        EXPECT_EQ(filtered.runs[k].region, fresh.runs[k].region);
    }
    // The same arcs (as sets): the same geometry, sides and nodes.
    auto key = [](const RegionMap& m) {
        std::vector<std::tuple<std::vector<std::pair<int, int>>, int, int>> arcs;
        for (const auto& a : m.graph.arcs) {
            std::vector<std::pair<int, int>> pts;
            for (const auto& p : a.points) pts.emplace_back(p.x, p.y);
            arcs.emplace_back(pts, a.leftRegion, a.rightRegion);
        }
        std::sort(arcs.begin(), arcs.end());
        return arcs;
    };
    EXPECT_EQ(key(filtered), key(fresh));
    EXPECT_EQ(filtered.graph.nodes, fresh.graph.nodes);
}

}  // namespace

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

// The speck pass before tracing must change nothing but the cost: the same labels, regions and polygons as
// extracting everything and filtering on the region graph.
TEST(AreaFilter, SpeckPassGivesTheSameResultAsTheRegionFilter) {
    int specksSeen = 0;
    for (unsigned seed = 1; seed <= 12; ++seed) {
        SyntheticLabelOptions options;
        options.width = 90 + 7 * static_cast<int>(seed);
        options.height = 70 + 5 * static_cast<int>(seed);
        options.islandCount = 10 + static_cast<int>(seed);
        options.speckleCount = 300;
        options.seed = seed;
        const cv::Mat labels =
            seed % 4 == 0 ? randomLabels(40, 30, 3, seed) : generateSyntheticLabels(options);
        for (double minPx : {2.0, 6.0, 40.0, 400.0}) {
            RegionMap reference = regionsOf(labels);
            const AreaFilterResult expected = filterSmallRegions(reference, minPx);
            const FilteredRegionMap fast = extractFilteredRegions(labelImageFromMat(labels), minPx);
            ASSERT_TRUE(fast.map.labels == reference.labels) << "seed " << seed << " min " << minPx;
            ASSERT_EQ(fast.map.regionCount(), reference.regionCount());
            for (int r = 0; r < reference.regionCount(); ++r)
                EXPECT_EQ(fast.map.polygon(r).rings, reference.polygon(r).rings) << "region " << r;
            EXPECT_EQ(fast.filter.regionsBefore, expected.regionsBefore);
            EXPECT_EQ(fast.filter.regionsAbsorbed, expected.regionsAbsorbed);
            EXPECT_EQ(fast.filter.pixelsRelabelled, expected.pixelsRelabelled);
            EXPECT_EQ(fast.filter.regionsAfter, expected.regionsAfter);
            expectSameAsFreshExtraction(fast.map);
            specksSeen += absorbEnclosedSpecks(cv::Mat(labels.clone()).ptr<std::uint16_t>(), labels.cols,
                                               labels.rows, minPx)
                              .specksAbsorbed;
        }
    }
    EXPECT_GT(specksSeen, 50);  // the pass did real work
}

TEST(AreaFilter, SpeckPassTakesOnlySpecksWithOneLargeNeighbour) {
    // A speck inside one large region with no other small neighbour: absorbed.
    cv::Mat inside = (cv::Mat_<std::uint16_t>(3, 5) << 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0);
    SpeckFilterResult r = absorbEnclosedSpecks(inside.ptr<std::uint16_t>(), 5, 3, 3.0);
    EXPECT_EQ(r.regions, 2);
    EXPECT_EQ(r.specksAbsorbed, 1);
    EXPECT_EQ(r.pixelsRelabelled, 1);
    EXPECT_EQ(inside.at<std::uint16_t>(1, 1), 0);
    // 0 0 0 0 0 0
    // 0 1 0 0 2 3     the 0 region also borders the small 2 and 3, whose fate depends on the 0 region's area:
    // 0 0 0 0 0 3     nothing is taken here, the region filter decides them all.
    cv::Mat blocked = (cv::Mat_<std::uint16_t>(3, 6) << 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 2, 3, 0, 0, 0, 0, 0, 3);
    r = absorbEnclosedSpecks(blocked.ptr<std::uint16_t>(), 6, 3, 3.0);
    EXPECT_EQ(r.regions, 4);
    EXPECT_EQ(r.specksAbsorbed, 0);
    // A speck on the frame edge is left too (absorbing it could renumber the regions).
    cv::Mat edge = (cv::Mat_<std::uint16_t>(3, 4) << 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);
    EXPECT_EQ(absorbEnclosedSpecks(edge.ptr<std::uint16_t>(), 4, 3, 3.0).specksAbsorbed, 0);
    // A minimum of one pixel or less removes nothing.
    cv::Mat again = (cv::Mat_<std::uint16_t>(1, 3) << 0, 1, 0);
    EXPECT_EQ(absorbEnclosedSpecks(again.ptr<std::uint16_t>(), 3, 1, 1.0).specksAbsorbed, 0);
}
