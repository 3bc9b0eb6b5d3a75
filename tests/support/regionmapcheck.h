#pragma once
// Checks on filtered region maps shared by the area filter and sieve tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>
#include <utility>
#include <vector>

#include "segment/regionextraction.h"

namespace spectramap::test {

// The filtered map must be exactly what extracting the filtered labels gives.
inline void expectSameAsFreshExtraction(const RegionMap& filtered) {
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

}  // namespace spectramap::test
