// The majority filter against a plain per-pixel count over each window.
#include <gtest/gtest.h>

#include <map>
#include <random>

#include "segment/majorityfilter.h"
#include "util/error.h"

namespace spectramap {
namespace {

LabelImage plainMajority(const LabelImage& in, int k) {
    LabelImage out(in.width, in.height);
    const int r = k / 2;
    for (int y = 0; y < in.height; ++y)
        for (int x = 0; x < in.width; ++x) {
            std::map<std::uint16_t, int> counts;
            for (int v = std::max(0, y - r); v <= std::min(in.height - 1, y + r); ++v)
                for (int u = std::max(0, x - r); u <= std::min(in.width - 1, x + r); ++u)
                    ++counts[in.at(u, v)];
            const std::uint16_t own = in.at(x, y);
            std::uint16_t best = own;
            for (const auto& [label, n] : counts)  // ascending labels: the lowest of a tie
                if (n > counts[best]) best = label;
            out.at(x, y) = best;
        }
    return out;
}

LabelImage randomLabels(int w, int h, const std::vector<std::uint16_t>& values, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::size_t> pick(0, values.size() - 1);
    LabelImage labels(w, h);
    for (std::uint16_t& v : labels.labels) v = values[pick(rng)];
    return labels;
}

TEST(MajorityFilter, MatchesAPlainCountOverEachWindow) {
    for (int k : {1, 3, 5, 7})
        for (unsigned seed : {1u, 2u, 3u}) {
            // Sparse label values (unknown, class ids far apart) and odd sizes, border windows included.
            const LabelImage labels = randomLabels(37, 23, {0, 2, 7, 300}, seed);
            EXPECT_EQ(majorityFilter(labels, k), plainMajority(labels, k)) << "k " << k << " seed " << seed;
        }
    const LabelImage thin = randomLabels(1, 9, {1, 2}, 4);
    EXPECT_EQ(majorityFilter(thin, 5), plainMajority(thin, 5));
}

TEST(MajorityFilter, RemovesIsolatedPixelsAndKeepsLargeRegions) {
    LabelImage labels(20, 20, 1);
    for (int y = 0; y < 20; ++y)
        for (int x = 10; x < 20; ++x) labels.at(x, y) = 2;
    labels.at(4, 4) = 3;  // a lone pixel
    const LabelImage out = majorityFilter(labels, 3);
    EXPECT_EQ(out.at(4, 4), 1);
    for (int y = 0; y < 20; ++y) {
        EXPECT_EQ(out.at(9, y), 1) << "the boundary between two large regions stays";
        EXPECT_EQ(out.at(10, y), 2);
    }
}

TEST(MajorityFilter, RefusesAnEvenWindow) {
    EXPECT_THROW(majorityFilter(LabelImage(4, 4), 4), Error);
    EXPECT_THROW(majorityFilter(LabelImage(4, 4), -1), Error);
}

}  // namespace
}  // namespace spectramap
