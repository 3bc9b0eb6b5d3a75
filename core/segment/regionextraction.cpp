#include "segment/regionextraction.h"

#include <algorithm>
#include <limits>

#include "util/error.h"

namespace spectramap {

namespace {

int findRoot(std::vector<std::int32_t>& parent, int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
}

}  // namespace

int RegionMap::regionAt(int x, int y) const {
    if (x < 0 || y < 0 || x >= width || y >= height) return kOutsideRegion;
    const auto first = runs.begin() + rowStart[y];
    const auto last = runs.begin() + rowStart[y + 1];
    const auto it = std::upper_bound(first, last, x, [](int v, const PixelRun& r) { return v < r.x0; });
    return (it - 1)->region;
}

std::vector<Region> RegionMap::toRegions(const ArcPoints* arcPoints) const {
    std::vector<Region> out(regions.size());
    for (int r = 0; r < regionCount(); ++r) {
        out[r].id = r;
        out[r].classId = regions[r].classId;
        out[r].pixelArea = regions[r].pixelArea;
        out[r].parentId = regions[r].parent;
        out[r].polygon = polygon(r, arcPoints);
    }
    return out;
}

cv::Mat RegionMap::regionIdImage() const {
    cv::Mat ids(height, width, CV_32SC1);
    for (int y = 0; y < height; ++y) {
        std::int32_t* row = ids.ptr<std::int32_t>(y);
        for (int k = rowStart[y]; k < rowStart[y + 1]; ++k)
            std::fill(row + runs[k].x0, row + runs[k].x1, runs[k].region);
    }
    return ids;
}

void refreshRegionInfo(RegionMap& map) {
    const int n = map.regionCount();
    for (auto& info : map.regions) {
        info.pixelArea = 0;
        info.minX = info.minY = std::numeric_limits<int>::max();
        info.maxX = info.maxY = -1;
    }
    for (int y = 0; y < map.height; ++y) {
        const std::uint16_t* row = map.row(y);
        for (int k = map.rowStart[y]; k < map.rowStart[y + 1]; ++k) {
            const PixelRun& run = map.runs[k];
            RegionInfo& info = map.regions[run.region];
            if (info.maxX < 0) info.classId = row[run.x0];
            info.pixelArea += run.x1 - run.x0;
            info.minX = std::min(info.minX, run.x0);
            info.maxX = std::max(info.maxX, run.x1 - 1);
            info.minY = std::min(info.minY, y);
            info.maxY = std::max(info.maxY, y);
        }
    }
    const std::vector<int> parents = regionParents(map.graph, n);
    for (int r = 0; r < n; ++r) map.regions[r].parent = parents[r];
}

int connectRuns(const std::uint16_t* data, int width, int height, std::vector<PixelRun>& runs,
                std::vector<std::int32_t>& rowStart) {
    runs.clear();
    rowStart.assign(static_cast<std::size_t>(height) + 1, 0);
    if (width <= 0 || height <= 0) return 0;
    // Runs of equal labels per row.
    runs.reserve(static_cast<std::size_t>(height) * 16);
    for (int y = 0; y < height; ++y) {
        rowStart[y] = static_cast<std::int32_t>(runs.size());
        const std::uint16_t* row = data + static_cast<std::size_t>(y) * width;
        int x = 0;
        while (x < width) {
            const std::uint16_t v = row[x];
            int end = x + 1;
            while (end < width && row[end] == v) ++end;
            runs.push_back({x, end, 0});
            x = end;
        }
    }
    rowStart[height] = static_cast<std::int32_t>(runs.size());

    // Union-find over runs: runs of one label overlapping in consecutive rows share an edge (4-connected).
    std::vector<std::int32_t> parent(runs.size());
    for (std::size_t i = 0; i < runs.size(); ++i) parent[i] = static_cast<std::int32_t>(i);
    for (int y = 1; y < height; ++y) {
        const std::uint16_t* above = data + static_cast<std::size_t>(y - 1) * width;
        const std::uint16_t* row = data + static_cast<std::size_t>(y) * width;
        forEachVerticalContact(runs, rowStart, y, [&](int i, int j) {
            if (above[runs[i].x0] != row[runs[j].x0]) return;
            const int a = findRoot(parent, i);
            const int b = findRoot(parent, j);
            // Keep the earlier run as root, so region ids follow the raster order of first pixels.
            if (a < b)
                parent[b] = a;
            else if (b < a)
                parent[a] = b;
        });
    }
    std::vector<std::int32_t> regionOfRoot(runs.size(), -1);
    int regionCount = 0;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const int root = findRoot(parent, static_cast<int>(k));
        if (regionOfRoot[root] < 0) regionOfRoot[root] = regionCount++;
        runs[k].region = regionOfRoot[root];
    }
    return regionCount;
}

RegionRuns connectRuns(const LabelImage& labels) {
    labels.checkSize("region extraction");
    RegionRuns out;
    out.regionCount = connectRuns(labels.labels.data(), labels.width, labels.height, out.runs, out.rowStart);
    return out;
}

RegionMap extractRegions(LabelImage labels) {
    RegionRuns runs = connectRuns(labels);
    return extractRegions(std::move(labels), std::move(runs));
}

RegionMap extractRegions(LabelImage labels, RegionRuns runs) {
    labels.checkSize("region extraction");
    RegionMap map;
    map.image() = std::move(labels);
    map.runs = std::move(runs.runs);
    map.rowStart = std::move(runs.rowStart);
    map.rowStart.resize(static_cast<std::size_t>(map.height) + 1, 0);
    if (map.width == 0 || map.height == 0) return map;
    map.regions.assign(static_cast<std::size_t>(runs.regionCount), {});
    map.graph =
        traceBoundaryGraph(map.labels.data(), map.width, map.height, map.runs, map.rowStart, runs.regionCount);
    refreshRegionInfo(map);
    return map;
}

}  // namespace spectramap
