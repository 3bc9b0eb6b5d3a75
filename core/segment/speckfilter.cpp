#include "segment/speckfilter.h"

#include <vector>

#include "segment/regionextraction.h"

namespace spectramap {

namespace {
constexpr int kNone = -1;
constexpr int kSeveral = -2;
}  // namespace

SpeckFilterResult absorbEnclosedSpecks(std::uint16_t* labels, int width, int height, double minAreaPx) {
    SpeckFilterResult result;
    if (width <= 0 || height <= 0 || !(minAreaPx > 1)) return result;
    std::vector<PixelRun> runs;
    std::vector<std::int32_t> rowStart;
    const int n = connectRuns(labels, width, height, runs, rowStart);
    result.regions = n;
    std::vector<std::int64_t> area(n, 0);
    for (const PixelRun& run : runs) area[run.region] += run.x1 - run.x0;
    std::vector<char> small(n);
    bool anySmall = false;
    for (int r = 0; r < n; ++r) anySmall |= (small[r] = static_cast<double>(area[r]) < minAreaPx);
    if (!anySmall) return result;

    // Every pair of 4-adjacent runs of different regions, both ways.
    auto forEachContact = [&](auto&& contact) {
        for (int y = 0; y < height; ++y) {
            for (int k = rowStart[y] + 1; k < rowStart[y + 1]; ++k) {  // left-right neighbours in a row
                contact(runs[k - 1].region, runs[k].region);
                contact(runs[k].region, runs[k - 1].region);
            }
            if (y == 0) continue;
            forEachVerticalContact(runs, rowStart, y, [&](int i, int j) {
                contact(runs[i].region, runs[j].region);
                contact(runs[j].region, runs[i].region);
            });
        }
    };
    // The one neighbour of each small region (kSeveral once a second one shows up).
    std::vector<int> neighbour(n, kNone);
    forEachContact([&](int a, int b) {
        if (!small[a] || a == b) return;
        int& current = neighbour[a];
        if (current == kNone)
            current = b;
        else if (current != b)
            current = kSeveral;
    });
    // A speck qualifies when it lies inside the frame (so its region's first pixel in raster order is its
    // neighbour's, and no region id shifts) and its one neighbour is large. That neighbour must have no other
    // small neighbour: such a region's choice (by areas) or a merge it causes could depend on the speck being
    // counted already, and then the region filter could end differently.
    std::vector<char> touchesFrame(n, 0);
    for (int y = 0; y < height; ++y)
        for (int k = rowStart[y]; k < rowStart[y + 1]; ++k)
            if (y == 0 || y == height - 1 || runs[k].x0 == 0 || runs[k].x1 == width)
                touchesFrame[runs[k].region] = 1;
    std::vector<char> candidate(n, 0);
    for (int r = 0; r < n; ++r)
        candidate[r] = small[r] && !touchesFrame[r] && neighbour[r] >= 0 && !small[neighbour[r]];
    std::vector<char> blocked(n, 0);  // large regions with a small neighbour that is no candidate
    forEachContact([&](int a, int b) {
        if (a != b && small[a] && !candidate[a]) blocked[b] = 1;
    });

    std::vector<std::uint16_t> classOf(n);
    for (int y = 0; y < height; ++y)
        for (int k = rowStart[y]; k < rowStart[y + 1]; ++k)
            classOf[runs[k].region] = labels[static_cast<std::size_t>(y) * width + runs[k].x0];
    std::vector<char> absorbed(n, 0);
    for (int r = 0; r < n; ++r) {
        if (candidate[r] && !blocked[neighbour[r]]) {
            absorbed[r] = 1;
            ++result.specksAbsorbed;
        }
    }
    if (result.specksAbsorbed == 0) return result;
    for (int y = 0; y < height; ++y) {
        std::uint16_t* row = labels + static_cast<std::size_t>(y) * width;
        for (int k = rowStart[y]; k < rowStart[y + 1]; ++k) {
            const PixelRun& run = runs[k];
            if (!absorbed[run.region]) continue;
            const std::uint16_t into = classOf[neighbour[run.region]];
            for (int x = run.x0; x < run.x1; ++x) row[x] = into;
            result.pixelsRelabelled += run.x1 - run.x0;
        }
    }
    return result;
}

}  // namespace spectramap
