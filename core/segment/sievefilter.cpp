#include "segment/sievefilter.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace spectramap {

namespace {

struct Contact {
    std::int32_t region = 0;
    std::int32_t lengthPx = 0;  // pixel edges shared with that region
};

// Calls contact(a, b, lengthPx) once for every pair of 4-adjacent runs of different regions.
template <typename Contact>
void forEachRunContact(const RegionRuns& regions, int height, Contact&& contact) {
    const std::vector<PixelRun>& runs = regions.runs;
    for (int y = 0; y < height; ++y) {
        for (int k = regions.rowStart[y] + 1; k < regions.rowStart[y + 1]; ++k)
            contact(runs[k - 1].region, runs[k].region, 1);
        if (y == 0) continue;
        forEachVerticalContact(runs, regions.rowStart, y, [&](int i, int j) {
            if (runs[i].region != runs[j].region)
                contact(runs[i].region, runs[j].region,
                        std::min(runs[i].x1, runs[j].x1) - std::max(runs[i].x0, runs[j].x0));
        });
    }
}

// Smallest area first, then the lower id: the order of the region filter's priority queue. Areas are below
// the minimum, so buckets by area; within a bucket the first entries (every small region, in id order) and
// those of regions that grew into it (sorted when the bucket's turn comes) are merged.
class AreaQueue {
  public:
    AreaQueue(const std::vector<std::int64_t>& area, const std::vector<char>& small, std::int64_t maxArea)
        : firstStart_(static_cast<std::size_t>(maxArea) + 2, 0), lateHead_(static_cast<std::size_t>(maxArea) + 1, -1) {
        const int n = static_cast<int>(area.size());
        for (int r = 0; r < n; ++r)
            if (small[r]) ++firstStart_[area[r] + 1];
        for (std::size_t a = 1; a < firstStart_.size(); ++a) firstStart_[a] += firstStart_[a - 1];
        first_.resize(firstStart_.back());
        std::vector<std::int32_t> cursor(firstStart_.begin(), firstStart_.end() - 1);
        for (int r = 0; r < n; ++r)
            if (small[r]) first_[cursor[area[r]]++] = r;
    }
    void push(std::int64_t area, int region) {
        lateNext_.push_back(lateHead_[area]);
        lateRegion_.push_back(region);
        lateHead_[area] = static_cast<std::int32_t>(lateRegion_.size()) - 1;
    }
    // Calls visit(area, region) in queue order. visit may push entries with a larger area only.
    template <typename Visit>
    void drain(Visit&& visit) {
        std::vector<std::int32_t> late;
        for (std::size_t a = 0; a < lateHead_.size(); ++a) {
            late.clear();
            for (std::int32_t e = lateHead_[a]; e >= 0; e = lateNext_[e]) late.push_back(lateRegion_[e]);
            std::sort(late.begin(), late.end());
            std::size_t i = static_cast<std::size_t>(firstStart_[a]);
            const std::size_t iEnd = static_cast<std::size_t>(firstStart_[a + 1]);
            std::size_t j = 0;
            while (i < iEnd || j < late.size()) {
                const bool takeFirst = j == late.size() || (i < iEnd && first_[i] < late[j]);
                visit(static_cast<std::int64_t>(a), takeFirst ? first_[i++] : late[j++]);
            }
        }
    }

  private:
    std::vector<std::int32_t> firstStart_;  // per area, into first_
    std::vector<std::int32_t> first_;
    std::vector<std::int32_t> lateHead_;  // per area, a list through lateNext_
    std::vector<std::int32_t> lateNext_;
    std::vector<std::int32_t> lateRegion_;
};

}  // namespace

AreaFilterResult sieveSmallRegions(std::uint16_t* labels, int width, int height, RegionRuns& regions,
                                   double minAreaPx) {
    AreaFilterResult result;
    const int n = regions.regionCount;
    result.regionsBefore = result.regionsAfter = n;
    if (n == 0 || !(minAreaPx > 1)) return result;
    std::vector<PixelRun>& runs = regions.runs;

    std::vector<std::int64_t> area(n, 0);
    std::vector<std::uint16_t> cls(n);
    for (int y = 0; y < height; ++y) {
        const std::uint16_t* row = labels + static_cast<std::size_t>(y) * width;
        for (int k = regions.rowStart[y]; k < regions.rowStart[y + 1]; ++k) {
            area[runs[k].region] += runs[k].x1 - runs[k].x0;
            cls[runs[k].region] = row[runs[k].x0];
        }
    }
    std::vector<char> small(n);
    std::int64_t smallAreaSum = 0;
    for (int r = 0; r < n; ++r)
        if ((small[r] = static_cast<double>(area[r]) < minAreaPx)) smallAreaSum += area[r];
    if (smallAreaSum == 0) return result;

    // The contacts of every small region (large ones are never decided, so theirs are not needed), with
    // repeats: a neighbour met along several runs appears several times, summed when the region is decided.
    std::vector<std::int32_t> contactStart(static_cast<std::size_t>(n) + 1, 0);
    forEachRunContact(regions, height, [&](int a, int b, int) {
        contactStart[a + 1] += small[a];
        contactStart[b + 1] += small[b];
    });
    for (int r = 0; r < n; ++r) contactStart[r + 1] += contactStart[r];
    std::vector<Contact> contacts(static_cast<std::size_t>(contactStart[n]));
    {
        std::vector<std::int32_t> cursor(contactStart.begin(), contactStart.end() - 1);
        forEachRunContact(regions, height, [&](int a, int b, int lengthPx) {
            if (small[a]) contacts[cursor[a]++] = {b, lengthPx};
            if (small[b]) contacts[cursor[b]++] = {a, lengthPx};
        });
    }

    // Merged regions: union-find whose root is the absorbing region (its id breaks ties, as the region
    // filter's does), and per small root the chain of small regions merged into it, whose contacts are its.
    std::vector<std::int32_t> rep(n), nextMember(n, -1), lastMember(n);
    for (int r = 0; r < n; ++r) rep[r] = lastMember[r] = r;
    auto find = [&](int x) {
        while (rep[x] != x) x = rep[x] = rep[rep[x]];
        return x;
    };
    auto absorb = [&](int from, int into) {
        rep[from] = into;
        area[into] += area[from];
        if (small[from] && small[into]) {  // into's chain matters only while into is small, so never large
            nextMember[lastMember[into]] = from;
            lastMember[into] = lastMember[from];
        }
    };

    const std::int64_t maxArea =
        std::min<std::int64_t>(static_cast<std::int64_t>(std::ceil(minAreaPx)) - 1, smallAreaSum);
    AreaQueue queue(area, small, maxArea);
    std::vector<std::int32_t> seenBy(n, -1);  // the region whose neighbours are being gathered
    std::vector<std::int64_t> shared(n, 0);   // pixel edges shared with it
    std::vector<std::int32_t> around;
    queue.drain([&](std::int64_t a, int r) {
        if (find(r) != r || area[r] != a) return;  // absorbed, or queued again with its grown area
        around.clear();
        for (int m = r; m >= 0; m = nextMember[m])
            for (int k = contactStart[m]; k < contactStart[m + 1]; ++k) {
                const int x = find(contacts[k].region);
                if (x == r) continue;
                if (seenBy[x] != r) {
                    seenBy[x] = r;
                    shared[x] = 0;
                    around.push_back(x);
                }
                shared[x] += contacts[k].lengthPx;
            }
        if (around.empty()) return;  // the only region left
        int target = around[0];
        for (int x : around) {
            const bool better = area[x] > area[target] ||
                                (area[x] == area[target] &&
                                 (shared[x] > shared[target] || (shared[x] == shared[target] && x < target)));
            if (better) target = x;
        }
        absorb(r, target);
        ++result.regionsAbsorbed;
        // r's other neighbours of the target's class now touch it: one region, as a fresh extraction has it.
        for (int x : around)
            if (x != target && cls[x] == cls[target]) absorb(x, target);
        if (static_cast<double>(area[target]) < minAreaPx) queue.push(area[target], target);
    });
    if (result.regionsAbsorbed == 0) return result;

    // Relabel the raster, join the runs that now belong to one region, and number regions in raster order
    // of their first pixels (as connectRuns does).
    std::vector<std::int32_t> newId(n, -1);
    int newCount = 0;
    std::size_t out = 0;
    for (int y = 0; y < height; ++y) {
        std::uint16_t* row = labels + static_cast<std::size_t>(y) * width;
        const std::size_t begin = static_cast<std::size_t>(regions.rowStart[y]);
        const std::size_t end = static_cast<std::size_t>(regions.rowStart[y + 1]);
        regions.rowStart[y] = static_cast<std::int32_t>(out);
        for (std::size_t k = begin; k < end; ++k) {
            PixelRun run = runs[k];
            const int root = find(run.region);
            if (row[run.x0] != cls[root]) {
                std::fill(row + run.x0, row + run.x1, cls[root]);
                result.pixelsRelabelled += run.x1 - run.x0;
            }
            if (newId[root] < 0) newId[root] = newCount++;
            run.region = newId[root];
            if (out > static_cast<std::size_t>(regions.rowStart[y]) && runs[out - 1].region == run.region)
                runs[out - 1].x1 = run.x1;
            else
                runs[out++] = run;
        }
    }
    regions.rowStart[height] = static_cast<std::int32_t>(out);
    runs.resize(out);
    regions.regionCount = newCount;
    result.regionsAfter = newCount;
    return result;
}

}  // namespace spectramap
