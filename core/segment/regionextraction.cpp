#include "segment/regionextraction.h"

#include <algorithm>
#include <bit>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "util/error.h"

namespace spectramap {

namespace {

// Calls change(x) for every x in [1, width) where row[x - 1] != row[x], in order: eight labels at a time
// where SSE2 is there (every x86-64), as the frame's rows are mostly long runs.
template <typename Change>
inline void forEachLabelChange(const std::uint16_t* row, int width, Change&& change) {
    int x = 0;
#if defined(__SSE2__)
    for (; x + 8 < width; x += 8) {
        const __m128i here = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + x));
        const __m128i next = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + x + 1));
        // Two mask bits per label; the low one of each pair that differs.
        unsigned differ = ~static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi16(here, next))) & 0x5555u;
        while (differ) {
            change(x + 1 + (std::countr_zero(differ) >> 1));
            differ &= differ - 1;
        }
    }
#endif
    for (; x + 1 < width; ++x)
        if (row[x] != row[x + 1]) change(x + 1);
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
                std::vector<std::int32_t>& rowStart, std::vector<RunContact>* verticalContacts) {
    runs.clear();
    rowStart.assign(static_cast<std::size_t>(height) + 1, 0);
    if (verticalContacts) verticalContacts->clear();
    if (width <= 0 || height <= 0) return 0;
    // Runs of equal labels per row: counted first, so that the runs are allocated once.
    std::size_t count = 0;
    for (int y = 0; y < height; ++y) {
        rowStart[y] = static_cast<std::int32_t>(count++);
        forEachLabelChange(data + static_cast<std::size_t>(y) * width, width, [&](int) { ++count; });
    }
    rowStart[height] = static_cast<std::int32_t>(count);
    runs.resize(count);
    for (int y = 0; y < height; ++y) {
        PixelRun* run = runs.data() + rowStart[y];
        int x0 = 0;
        forEachLabelChange(data + static_cast<std::size_t>(y) * width, width, [&](int x) {
            *run++ = {x0, x, 0};
            x0 = x;
        });
        *run = {x0, width, 0};
    }

    // Union-find over runs, the parent kept in each run's region field: runs of one label overlapping in
    // consecutive rows share an edge (4-connected). The earlier run stays the root, so every run's parent
    // is an earlier run of its region and the roots are the regions' first runs in raster order.
    for (std::size_t k = 0; k < runs.size(); ++k) runs[k].region = static_cast<std::int32_t>(k);
    auto findRoot = [&](int x) {
        while (runs[x].region != x) x = runs[x].region = runs[runs[x].region].region;
        return x;
    };
    if (verticalContacts) verticalContacts->reserve(runs.size());
    for (int y = 1; y < height; ++y) {
        const std::uint16_t* above = data + static_cast<std::size_t>(y - 1) * width;
        const std::uint16_t* row = data + static_cast<std::size_t>(y) * width;
        // Both rows cover [0, width), so each step meets a pair of overlapping runs.
        int i = rowStart[y - 1];
        int j = rowStart[y];
        const int jEnd = rowStart[y + 1];
        while (j < jEnd) {
            const int endAbove = runs[i].x1, endBelow = runs[j].x1;
            if (above[runs[i].x0] != row[runs[j].x0]) {
                if (verticalContacts) verticalContacts->push_back({i, j});
            } else {
                const int a = findRoot(i);
                const int b = findRoot(j);
                if (a < b)
                    runs[b].region = a;
                else if (b < a)
                    runs[a].region = b;
            }
            i += endAbove <= endBelow;
            j += endBelow <= endAbove;
        }
    }
    int regionCount = 0;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const int parent = runs[k].region;  // earlier runs already carry their region id
        runs[k].region = parent == static_cast<int>(k) ? regionCount++ : runs[parent].region;
    }
    return regionCount;
}

RegionRuns connectRuns(const LabelImage& labels, bool withVerticalContacts) {
    labels.checkSize("region extraction");
    RegionRuns out;
    out.regionCount = connectRuns(labels.labels.data(), labels.width, labels.height, out.runs, out.rowStart,
                                  withVerticalContacts ? &out.verticalContacts : nullptr);
    out.verticalContactsListed = withVerticalContacts;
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
    map.graph = traceBoundaryGraph(map.labels.data(), map.width, map.height, map.runs, map.rowStart,
                                   runs.regionCount);
    refreshRegionInfo(map);
    return map;
}

}  // namespace spectramap
