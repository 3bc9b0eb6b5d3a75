// The raster sieve behind extractFilteredRegions (sievefilter.h) against the region-level filter on traced
// maps (filterSmallRegions, the reference): identical with the reference's largest-neighbour rule on every
// generated case, and how often (and where) it differs from today's filter, which also sends a region to
// its enclosing region.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "bench/syntheticlabels.h"
#include "labelart.h"
#include "regionmapcheck.h"
#include "segment/areafilter.h"
#include "segment/polygonvalidation.h"
#include "segment/sievefilter.h"

using namespace spectramap;
using namespace spectramap::test;

namespace {

// Classifier-like output: a generated texture with a share of its pixels replaced by random classes.
cv::Mat speckledLabels(const SyntheticLabelOptions& options, double speckShare) {
    cv::Mat labels = generateSyntheticLabels(options);
    std::mt19937 rng(options.seed + 1000);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::uniform_int_distribution<int> pick(0, options.classCount - 1);
    for (int y = 0; y < labels.rows; ++y)
        for (int x = 0; x < labels.cols; ++x)
            if (unit(rng) < speckShare)
                labels.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(pick(rng));
    return labels;
}

struct GeneratedCase {
    std::string name;
    cv::Mat labels;
};

// Random speckle, blobby images, the benchmark's generated texture with and without speckle noise, and
// hand-made images with holes and nested regions.
std::vector<GeneratedCase> generatedCases() {
    std::vector<GeneratedCase> cases;
    for (unsigned seed = 1; seed <= 8; ++seed) {
        cases.push_back({"random " + std::to_string(seed),
                         randomLabels(30 + 9 * static_cast<int>(seed), 25 + 7 * static_cast<int>(seed),
                                      2 + static_cast<int>(seed % 4), seed)});
        cases.push_back({"blobby " + std::to_string(seed),
                         blobbyLabels(50 + 5 * static_cast<int>(seed), 40 + 3 * static_cast<int>(seed),
                                      3 + static_cast<int>(seed % 3), seed)});
        SyntheticLabelOptions options;
        options.width = 120 + 11 * static_cast<int>(seed);
        options.height = 100 + 7 * static_cast<int>(seed);
        options.featureSizePx = 25.0 + 5.0 * seed;
        options.islandCount = 20 + 3 * static_cast<int>(seed);
        options.speckleCount = 200;
        options.classCount = 3 + static_cast<int>(seed % 4);
        options.seed = seed;
        cases.push_back({"texture " + std::to_string(seed), generateSyntheticLabels(options)});
        cases.push_back({"speckled texture " + std::to_string(seed), speckledLabels(options, 0.05 * seed)});
    }
    cases.push_back({"nested", labelsFromArt({
                                   "0000000000000",
                                   "0111111111110",
                                   "0122222222210",
                                   "0123333333210",
                                   "0123444443210",
                                   "0123454543210",
                                   "0123444443210",
                                   "0123333333210",
                                   "0122222222210",
                                   "0111111111110",
                                   "0000000000000",
                               })});
    cases.push_back({"holes and siblings", labelsFromArt({
                                               "000000000000",
                                               "011111111110",
                                               "011111111130",
                                               "012211111110",
                                               "012211111110",
                                               "011111144110",
                                               "011111144130",
                                               "000000000000",
                                           })});
    cases.push_back({"diagonal touches", labelsFromArt({
                                             "0000000000",
                                             "0111011100",
                                             "0101110100",
                                             "0111011100",
                                             "0000020000",
                                             "0000000000",
                                         })});
    return cases;
}

const std::vector<double> kMinimaPx{2.0, 5.0, 17.0, 60.0, 400.0};

}  // namespace

// The sieve must decide exactly as the region filter does with the same rules: the same labels, regions,
// polygons and counts.
TEST(SieveFilter, MatchesTheRegionFilterWithTheLargestNeighbourRule) {
    int absorbed = 0;
    for (const GeneratedCase& c : generatedCases())
        for (double minPx : kMinimaPx) {
            SCOPED_TRACE(c.name + ", minimum " + std::to_string(minPx) + " px");
            RegionMap reference = regionsOf(c.labels);
            const AreaFilterResult expected =
                filterSmallRegions(reference, minPx, AbsorbingNeighbour::Largest);
            const FilteredRegionMap fast = extractFilteredRegions(labelImageFromMat(c.labels), minPx);
            ASSERT_TRUE(fast.map.labels == reference.labels);
            ASSERT_EQ(fast.map.regionCount(), reference.regionCount());
            for (int r = 0; r < reference.regionCount(); ++r)
                ASSERT_EQ(fast.map.polygon(r).rings, reference.polygon(r).rings) << "region " << r;
            EXPECT_EQ(fast.filter.regionsBefore, expected.regionsBefore);
            EXPECT_EQ(fast.filter.regionsAbsorbed, expected.regionsAbsorbed);
            EXPECT_EQ(fast.filter.pixelsRelabelled, expected.pixelsRelabelled);
            EXPECT_EQ(fast.filter.regionsAfter, expected.regionsAfter);
            expectSameAsFreshExtraction(fast.map);
            absorbed += fast.filter.regionsAbsorbed;
        }
    EXPECT_GT(absorbed, 10000);  // the cases exercise the merging
}

// Where the sieve and today's filter part, and why: on the same cases, every difference goes away when the
// region filter leaves out its enclosing-region rule (as the sieve does), and differences are rare.
TEST(SieveFilter, DiffersFromTodaysFilterOnlyWhereTheEnclosingRegionRuleDecides) {
    int runs = 0, differingRuns = 0;
    std::int64_t pixels = 0, differingPixels = 0;
    std::vector<std::string> differingCases;
    for (const GeneratedCase& c : generatedCases())
        for (double minPx : kMinimaPx) {
            RegionMap today = regionsOf(c.labels);
            filterSmallRegions(today, minPx);
            RegionMap largest = regionsOf(c.labels);
            filterSmallRegions(largest, minPx, AbsorbingNeighbour::Largest);
            const FilteredRegionMap fast = extractFilteredRegions(labelImageFromMat(c.labels), minPx);
            ASSERT_TRUE(fast.map.labels == largest.labels) << c.name << ", minimum " << minPx;
            std::int64_t differing = 0;
            for (std::size_t i = 0; i < today.labels.size(); ++i)
                differing += today.labels[i] != fast.map.labels[i];
            ++runs;
            pixels += static_cast<std::int64_t>(today.labels.size());
            differingPixels += differing;
            if (differing > 0) {
                ++differingRuns;
                differingCases.push_back(c.name);
                std::printf("  %s, minimum %g px: %lld of %zu pixels differ (%d regions today, %d sieved)\n",
                            c.name.c_str(), minPx, static_cast<long long>(differing), today.labels.size(),
                            today.regionCount(), fast.map.regionCount());
            }
        }
    std::printf("sieve vs today's filter: %d of %d runs differ, %lld of %lld pixels (%.4f%%)\n",
                differingRuns, runs, static_cast<long long>(differingPixels), static_cast<long long>(pixels),
                100.0 * static_cast<double>(differingPixels) / static_cast<double>(pixels));
    // The hand-made speck between a ring and the larger island it holds is the one case of that shape.
    EXPECT_NE(std::find(differingCases.begin(), differingCases.end(), "holes and siblings"),
              differingCases.end());
    EXPECT_LT(differingPixels * 10000, pixels);  // under 0.01 %
}

// The one decision that changed: a small region in its enclosing region's hole that also touches a larger
// neighbour goes to the larger one (today's filter gives it to the enclosing one).
TEST(SieveFilter, SmallRegionBetweenItsEnclosingRegionAndALargerOneJoinsTheLarger) {
    const cv::Mat labels = labelsFromArt({
        "00000000000",
        "01111111110",
        "03111111110",
        "01111111110",
        "01111111110",
        "00000000000",
    });
    RegionMap today = regionsOf(labels);
    ASSERT_EQ(today.regions[today.regionAt(1, 2)].parent, today.regionAt(0, 0));
    ASSERT_GT(today.regions[today.regionAt(2, 2)].pixelArea, today.regions[today.regionAt(0, 0)].pixelArea);
    filterSmallRegions(today, 2.0);
    EXPECT_EQ(today.at(1, 2), 0);
    const FilteredRegionMap fast = extractFilteredRegions(labelImageFromMat(labels), 2.0);
    EXPECT_EQ(fast.map.at(1, 2), 1);
    EXPECT_EQ(fast.filter.regionsAbsorbed, 1);
    EXPECT_EQ(fast.filter.pixelsRelabelled, 1);
    expectSameAsFreshExtraction(fast.map);
}

TEST(SieveFilter, NothingSmallOrNoMinimumChangesNothing) {
    const cv::Mat labels = randomLabels(23, 17, 3, 5);
    cv::Mat blocks;  // every region at least 2 x 2 pixels
    cv::resize(labels, blocks, cv::Size(), 2.0, 2.0, cv::INTER_NEAREST);
    for (const auto& [image, minPx] : std::vector<std::pair<cv::Mat, double>>{
             {labels, 0.0}, {labels, 1.0}, {labels, -5.0}, {blocks, 4.0}}) {
        const RegionMap plain = regionsOf(image);
        const FilteredRegionMap none = extractFilteredRegions(labelImageFromMat(image), minPx);
        EXPECT_TRUE(none.map.labels == plain.labels) << minPx;
        EXPECT_EQ(none.map.regionCount(), plain.regionCount());
        EXPECT_EQ(none.filter.regionsBefore, plain.regionCount());
        EXPECT_EQ(none.filter.regionsAfter, plain.regionCount());
        EXPECT_EQ(none.filter.regionsAbsorbed, 0);
        EXPECT_EQ(none.filter.pixelsRelabelled, 0);
    }
    const cv::Mat uniform(9, 31, CV_16UC1, cv::Scalar(4));
    const FilteredRegionMap one = extractFilteredRegions(labelImageFromMat(uniform), 1e9);
    EXPECT_EQ(one.map.regionCount(), 1);  // the only region stays, however small
    EXPECT_EQ(one.filter.regionsAbsorbed, 0);
    for (double everything : {1e9, 1e300, std::numeric_limits<double>::infinity()}) {
        const FilteredRegionMap all = extractFilteredRegions(labelImageFromMat(labels), everything);
        EXPECT_EQ(all.map.regionCount(), 1);
        expectSameAsFreshExtraction(all.map);
    }
    EXPECT_EQ(extractFilteredRegions(LabelImage(0, 0), 50.0).map.regionCount(), 0);
    EXPECT_EQ(extractFilteredRegions(LabelImage(7, 0), 50.0).map.regionCount(), 0);
    const FilteredRegionMap pixel = extractFilteredRegions(LabelImage(1, 1, 3), 50.0);
    EXPECT_EQ(pixel.map.regionCount(), 1);
    EXPECT_EQ(pixel.map.at(0, 0), 3);
}

// connectRuns finds runs eight labels at a time and lists the vertical contacts: against a plain scan and a
// flood fill, on widths around the vector width and images with long runs and with speckle.
TEST(RegionExtraction, ConnectRunsMatchesAPlainScanAndFloodFill) {
    std::mt19937 rng(3);
    for (int width : {1, 2, 7, 8, 9, 15, 16, 17, 33, 100})
        for (int height : {1, 2, 5, 40})
            for (int kind = 0; kind < 2; ++kind) {
                SCOPED_TRACE("width " + std::to_string(width) + ", height " + std::to_string(height));
                const cv::Mat labels =
                    kind ? randomLabels(width, height, 3, rng()) : blobbyLabels(width, height, 3, rng());
                const LabelImage image = labelImageFromMat(labels);
                const RegionRuns got = connectRuns(image, true);
                ASSERT_TRUE(got.verticalContactsListed);
                // Runs by a plain scan.
                std::vector<std::array<int, 3>> runs;  // y, x0, x1
                for (int y = 0; y < height; ++y)
                    for (int x = 0; x < width;) {
                        int end = x + 1;
                        while (end < width && image.at(end, y) == image.at(x, y)) ++end;
                        runs.push_back({y, x, end});
                        x = end;
                    }
                ASSERT_EQ(got.runs.size(), runs.size());
                for (std::size_t k = 0; k < runs.size(); ++k) {
                    EXPECT_EQ(got.runs[k].x0, runs[k][1]);
                    EXPECT_EQ(got.runs[k].x1, runs[k][2]);
                    EXPECT_GE(static_cast<int>(k), got.rowStart[runs[k][0]]);
                    EXPECT_LT(static_cast<int>(k), got.rowStart[runs[k][0] + 1]);
                }
                // Regions by a 4-connected flood fill, numbered in raster order of their first pixels.
                std::vector<int> id(image.pixelCount(), -1);
                int regions = 0;
                for (int y0 = 0; y0 < height; ++y0)
                    for (int x0 = 0; x0 < width; ++x0) {
                        if (id[image.index(x0, y0)] >= 0) continue;
                        std::vector<std::pair<int, int>> stack{{x0, y0}};
                        id[image.index(x0, y0)] = regions;
                        while (!stack.empty()) {
                            const auto [x, y] = stack.back();
                            stack.pop_back();
                            const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
                            for (int d = 0; d < 4; ++d) {
                                const int nx = x + dx[d], ny = y + dy[d];
                                if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
                                if (id[image.index(nx, ny)] >= 0 || image.at(nx, ny) != image.at(x, y))
                                    continue;
                                id[image.index(nx, ny)] = regions;
                                stack.push_back({nx, ny});
                            }
                        }
                        ++regions;
                    }
                EXPECT_EQ(got.regionCount, regions);
                for (std::size_t k = 0; k < runs.size(); ++k)
                    EXPECT_EQ(got.runs[k].region, id[image.index(runs[k][1], runs[k][0])]);
                // Vertical contacts: every pair of runs of different labels in consecutive rows that overlap.
                std::vector<std::pair<int, int>> contacts;
                for (std::size_t i = 0; i < runs.size(); ++i)
                    for (std::size_t j = i + 1; j < runs.size(); ++j)
                        if (runs[j][0] == runs[i][0] + 1 && runs[i][1] < runs[j][2] &&
                            runs[j][1] < runs[i][2] &&
                            image.at(runs[i][1], runs[i][0]) != image.at(runs[j][1], runs[j][0]))
                            contacts.emplace_back(static_cast<int>(i), static_cast<int>(j));
                std::vector<std::pair<int, int>> listed;
                for (const RunContact& c : got.verticalContacts) listed.emplace_back(c.above, c.below);
                std::sort(listed.begin(), listed.end());
                EXPECT_EQ(listed, contacts);
            }
}
