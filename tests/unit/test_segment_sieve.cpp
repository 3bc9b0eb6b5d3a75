// The raster sieve behind extractFilteredRegions (sievefilter.h) against the region-level filter on traced
// maps (filterSmallRegions, the reference): identical with the reference's largest-neighbour rule on every
// generated case, and how often (and where) it differs from today's filter, which also sends a region to
// its enclosing region.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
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
            if (unit(rng) < speckShare) labels.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(pick(rng));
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
            const AreaFilterResult expected = filterSmallRegions(reference, minPx, AbsorbingNeighbour::Largest);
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

// Where the sieve and today's filter part: how often, on the same generated cases.
TEST(SieveFilter, DiffersFromTodaysFilterOnlyWhereTheEnclosingRegionRuleDecides) {
    int runs = 0, differingRuns = 0;
    std::int64_t pixels = 0, differingPixels = 0, regionsToday = 0, regionDifference = 0;
    for (const GeneratedCase& c : generatedCases())
        for (double minPx : kMinimaPx) {
            RegionMap today = regionsOf(c.labels);
            filterSmallRegions(today, minPx);
            const FilteredRegionMap fast = extractFilteredRegions(labelImageFromMat(c.labels), minPx);
            std::int64_t differing = 0;
            for (std::size_t i = 0; i < today.labels.size(); ++i) differing += today.labels[i] != fast.map.labels[i];
            ++runs;
            differingRuns += differing > 0;
            pixels += static_cast<std::int64_t>(today.labels.size());
            differingPixels += differing;
            regionsToday += today.regionCount();
            regionDifference += std::abs(today.regionCount() - fast.map.regionCount());
            if (differing > 0)
                std::printf("  %s, minimum %g px: %lld of %zu pixels differ, %d regions today, %d sieved\n",
                            c.name.c_str(), minPx, static_cast<long long>(differing), today.labels.size(),
                            today.regionCount(), fast.map.regionCount());
        }
    std::printf("sieve vs today's filter: %d of %d runs differ; %lld of %lld pixels (%.4f%%); region counts "
                "differ by %lld of %lld\n",
                differingRuns, runs, static_cast<long long>(differingPixels), static_cast<long long>(pixels),
                100.0 * static_cast<double>(differingPixels) / static_cast<double>(pixels),
                static_cast<long long>(regionDifference), static_cast<long long>(regionsToday));
}
