#include "segment/areafilter.h"

#include "segment/sievefilter.h"
#include "util/timing.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <queue>
#include <string>
#include <unordered_map>

#include "util/error.h"

namespace spectramap {

namespace {

double groundExtentM(double heightAglM, double fovDeg) {
    return 2.0 * heightAglM * std::tan(fovDeg * std::numbers::pi / 360.0);
}

}  // namespace

double FrameGeometry::groundWidthM() const {
    return groundExtentM(heightAglM, fovXDeg);
}
double FrameGeometry::groundHeightM() const {
    return groundExtentM(heightAglM, fovYDeg);
}

double FrameGeometry::pixelAreaM2() const {
    return frameAreaM2() / (static_cast<double>(widthPx) * static_cast<double>(heightPx));
}

void FrameGeometry::validate() const {
    if (widthPx <= 0 || heightPx <= 0) throw Error("frame geometry: the frame has no pixels");
    if (!(heightAglM > 0.0) || !std::isfinite(heightAglM))
        throw Error("frame geometry: the height above ground must be positive (got " +
                    std::to_string(heightAglM) + " m)");
    for (double fov : {fovXDeg, fovYDeg})
        if (!(fov > 0.0 && fov < 180.0))
            throw Error("frame geometry: a field of view must lie between 0 and 180 degrees (got " +
                        std::to_string(fov) + ")");
}

AreaFilterResult filterSmallRegions(RegionMap& map, const FrameGeometry& frame, double minAreaM2) {
    frame.validate();
    if (frame.widthPx != map.width || frame.heightPx != map.height)
        throw Error("area filter: the frame geometry is for " + std::to_string(frame.widthPx) + "x" +
                    std::to_string(frame.heightPx) + " pixels, the labels are " + std::to_string(map.width) +
                    "x" + std::to_string(map.height));
    return filterSmallRegions(map, minAreaInPixels(frame, minAreaM2));
}

double minAreaInPixels(const FrameGeometry& frame, double minAreaM2) {
    frame.validate();
    return minAreaInPixels(frame.pixelAreaM2(), minAreaM2);
}

double minAreaInPixels(double pixelAreaM2, double minAreaM2) {
    if (!(pixelAreaM2 > 0)) throw Error("the pixel area must be positive");
    // An area equal to the minimum up to rounding (9 pixels of 0.04 m^2 against 0.36 m^2) is not smaller.
    return minAreaM2 / pixelAreaM2 * (1.0 - 1e-9);
}

FilteredRegionMap extractFilteredRegions(LabelImage labels, double minAreaPx) {
    FilteredRegionMap out;
    Stopwatch watch;
    RegionRuns runs = connectRuns(labels, minAreaPx > 1);
    const double labellingMs = watch.elapsedMs();
    watch.restart();
    out.filter = sieveSmallRegions(labels.labels.data(), labels.width, labels.height, runs, minAreaPx);
    out.filterMs = watch.elapsedMs();
    watch.restart();
    out.map = extractRegions(std::move(labels), std::move(runs));
    out.extractMs = labellingMs + watch.elapsedMs();
    return out;
}

AreaFilterResult filterSmallRegions(RegionMap& map, double minAreaPx, AbsorbingNeighbour rule) {
    AreaFilterResult result;
    const int n = map.regionCount();
    result.regionsBefore = result.regionsAfter = n;
    if (n == 0) return result;

    std::vector<std::int64_t> area(n);
    std::vector<std::uint16_t> cls(n);
    std::vector<int> rep(n);
    for (int r = 0; r < n; ++r) {
        area[r] = map.regions[r].pixelArea;
        cls[r] = map.regions[r].classId;
        rep[r] = r;
    }
    auto find = [&](int x) {
        while (rep[x] != x) x = rep[x] = rep[rep[x]];
        return x;
    };
    // Region adjacency with shared boundary lengths (pixel edges), keyed by current representatives.
    std::vector<std::unordered_map<int, std::int64_t>> adj(n);
    for (const auto& arc : map.graph.arcs)
        if (arc.leftRegion >= 0 && arc.rightRegion >= 0) {
            adj[arc.leftRegion][arc.rightRegion] += arc.lengthPx;
            adj[arc.rightRegion][arc.leftRegion] += arc.lengthPx;
        }

    using Entry = std::pair<std::int64_t, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
    for (int r = 0; r < n; ++r)
        if (static_cast<double>(area[r]) < minAreaPx) queue.push({area[r], r});

    // Moves `from` into `into` (same class afterwards); returns from's former neighbours other than `into`.
    std::vector<int> touched;
    auto merge = [&](int from, int into) {
        touched.clear();
        for (const auto& [x, length] : adj[from]) {
            auto& xs = adj[x];
            xs.erase(from);
            if (x == into) continue;
            adj[into][x] += length;
            xs[into] += length;
            touched.push_back(x);
        }
        adj[from].clear();
        area[into] += area[from];
        cls[from] = cls[into];
        rep[from] = into;
    };

    while (!queue.empty()) {
        const auto [a, r] = queue.top();
        queue.pop();
        if (find(r) != r || area[r] != a || static_cast<double>(area[r]) >= minAreaPx) continue;
        const auto& neighbours = adj[r];
        if (neighbours.empty()) continue;  // the only region left
        int target = -1;
        if (neighbours.size() == 1) {
            target = neighbours.begin()->first;
        } else {
            const int parent = rule == AbsorbingNeighbour::ParentOrLargest && map.regions[r].parent >= 0
                                   ? find(map.regions[r].parent)
                                   : -1;
            if (parent >= 0 && neighbours.count(parent)) {
                target = parent;
            } else {
                std::int64_t bestLength = -1;
                for (const auto& [x, length] : neighbours) {
                    const bool better = target < 0 || area[x] > area[target] ||
                                        (area[x] == area[target] &&
                                         (length > bestLength || (length == bestLength && x < target)));
                    if (better) {
                        target = x;
                        bestLength = length;
                    }
                }
            }
        }
        merge(r, target);
        ++result.regionsAbsorbed;
        // Keep one region per 4-connected class component: r's other neighbours of the target's class now
        // touch the target (their own neighbours never share their class, so one level is enough).
        const std::vector<int> around = touched;
        for (int x : around)
            if (find(x) == x && x != target && cls[x] == cls[target]) merge(x, target);
        if (static_cast<double>(area[target]) < minAreaPx) queue.push({area[target], target});
    }
    if (result.regionsAbsorbed == 0) return result;

    // New ids in raster order of first pixels (the order a fresh extraction gives), labels and runs updated.
    std::vector<int> newId(n, -1);
    int newCount = 0;
    for (const PixelRun& run : map.runs) {
        const int root = find(run.region);
        if (newId[root] < 0) newId[root] = newCount++;
    }
    std::vector<int> newRegionOf(n);
    for (int r = 0; r < n; ++r) newRegionOf[r] = newId[find(r)];
    std::vector<PixelRun> runs;
    runs.reserve(map.runs.size());
    for (int y = 0; y < map.height; ++y) {
        std::uint16_t* row = map.row(y);
        const int begin = map.rowStart[y];
        const int end = map.rowStart[y + 1];
        map.rowStart[y] = static_cast<std::int32_t>(runs.size());
        for (int k = begin; k < end; ++k) {
            PixelRun run = map.runs[k];
            const int root = find(run.region);
            if (row[run.x0] != cls[root]) {
                std::fill(row + run.x0, row + run.x1, cls[root]);
                result.pixelsRelabelled += run.x1 - run.x0;
            }
            run.region = newId[root];
            if (static_cast<int>(runs.size()) > map.rowStart[y] && runs.back().region == run.region)
                runs.back().x1 = run.x1;
            else
                runs.push_back(run);
        }
    }
    map.rowStart[map.height] = static_cast<std::int32_t>(runs.size());
    map.runs = std::move(runs);
    map.regions.assign(static_cast<std::size_t>(newCount), {});
    mergeRegionsInGraph(map.graph, newRegionOf, newCount);
    refreshRegionInfo(map);
    result.regionsAfter = newCount;
    return result;
}

}  // namespace spectramap
