#include "segment/sievefilter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "util/error.h"

namespace spectramap {

namespace {

struct Contact {
    std::int32_t region;
    std::int32_t lengthPx;  // pixel edges shared with that region
};

// What the merging reads of a region, together: one cache line where separate arrays would cost several.
struct SieveRegion {
    std::int64_t area = 0;
    std::int32_t root = 0;          // union-find parent; a root is the region that absorbed the others
    std::int32_t nextMember = -1;   // chain of the small regions merged into a small root, whose contacts
    std::int32_t lastMember = 0;    // are its own
    std::int32_t contactBegin = 0;  // its contacts (small regions only)
    std::int32_t contactEnd = 0;
    std::int32_t seenBy = -1;    // the region whose neighbours are being gathered (later: the new id)
    std::int32_t seenIndex = 0;  // and this region's index among them
    std::uint16_t classId = 0;
    bool small = false;
};

// Smallest area first, then the lower id: the order of the region filter's priority queue. Areas are below
// the minimum, so buckets by area; within a bucket the first entries (every small region, in id order) and
// those of regions that grew into it (sorted when the bucket's turn comes) are merged.
class AreaQueue {
  public:
    AreaQueue(const std::vector<SieveRegion>& regions, std::int64_t maxArea)
        : firstStart_(static_cast<std::size_t>(maxArea) + 2, 0),
          lateHead_(static_cast<std::size_t>(maxArea) + 1, -1) {
        const int n = static_cast<int>(regions.size());
        for (const SieveRegion& r : regions)
            if (r.small) ++firstStart_[r.area + 1];
        for (std::size_t a = 1; a < firstStart_.size(); ++a) firstStart_[a] += firstStart_[a - 1];
        first_.resize(static_cast<std::size_t>(firstStart_.back()));
        std::vector<std::int32_t> cursor(firstStart_.begin(), firstStart_.end() - 1);
        for (int r = 0; r < n; ++r)
            if (regions[r].small) first_[cursor[regions[r].area]++] = r;
    }
    void push(std::int64_t area, int region) {
        lateNext_.push_back(lateHead_[area]);
        lateRegion_.push_back(region);
        lateHead_[area] = static_cast<std::int32_t>(lateRegion_.size()) - 1;
    }
    // visit(area, region) in queue order; prefetch(region) is told of the regions coming up. visit may push
    // entries with a larger area only.
    template <typename Visit, typename Prefetch>
    void drain(Visit&& visit, Prefetch&& prefetch) {
        constexpr std::size_t kPrefetchAhead = 8;
        std::vector<std::int32_t> late;
        for (std::size_t a = 0; a < lateHead_.size(); ++a) {
            late.clear();
            for (std::int32_t e = lateHead_[a]; e >= 0; e = lateNext_[e]) late.push_back(lateRegion_[e]);
            std::sort(late.begin(), late.end());
            std::size_t i = static_cast<std::size_t>(firstStart_[a]);
            const std::size_t iEnd = static_cast<std::size_t>(firstStart_[a + 1]);
            std::size_t j = 0;
            while (i < iEnd || j < late.size()) {
                if (i + kPrefetchAhead < iEnd) prefetch(first_[i + kPrefetchAhead]);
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
    const std::vector<std::int32_t>& rowStart = regions.rowStart;

    std::vector<SieveRegion> region(static_cast<std::size_t>(n));
    // Per region while contacts are collected, apart from the rest to stay in cache: where its next
    // contact goes (-1: a large region, whose contacts are not needed), and the neighbour last written.
    struct ContactCursor {
        std::int32_t end = 0;
        std::int32_t last = -1;
    };
    std::vector<ContactCursor> cursor(static_cast<std::size_t>(n));
    for (int y = 0; y < height; ++y) {
        const std::uint16_t* row = labels + static_cast<std::size_t>(y) * width;
        for (int k = rowStart[y]; k < rowStart[y + 1]; ++k) {
            const int lengthPx = runs[k].x1 - runs[k].x0;
            SieveRegion& r = region[runs[k].region];
            r.area += lengthPx;
            r.classId = row[runs[k].x0];
        }
    }
    std::int64_t smallAreaSum = 0;
    for (int r = 0; r < n; ++r) {
        SieveRegion& info = region[r];
        info.root = info.lastMember = r;
        info.small = static_cast<double>(info.area) < minAreaPx;
        if (info.small)
            smallAreaSum += info.area;
        else
            cursor[r].end = -1;
    }
    if (smallAreaSum == 0) return result;

    // The contacts of every small region (large ones are never decided), in raster order; a neighbour met
    // again straight after is written once with the summed length. Horizontal neighbours are consecutive
    // runs of a row; vertical ones come from connectRuns. One pass counts, the next writes.
    if (!regions.verticalContactsListed)
        connectRuns(labels, width, height, runs, regions.rowStart, &regions.verticalContacts);
    std::vector<Contact> contacts;
    auto forEachContact = [&](auto&& contact) {
        for (int y = 0; y < height; ++y)
            for (int k = rowStart[y] + 1; k < rowStart[y + 1]; ++k) {
                contact(runs[k - 1].region, runs[k].region, 1);
                contact(runs[k].region, runs[k - 1].region, 1);
            }
        for (const RunContact& c : regions.verticalContacts) {
            const PixelRun& above = runs[c.above];
            const PixelRun& below = runs[c.below];
            const int lengthPx = std::min(above.x1, below.x1) - std::max(above.x0, below.x0);
            contact(above.region, below.region, lengthPx);
            contact(below.region, above.region, lengthPx);
        }
    };
    forEachContact([&](int a, int b, int) {
        ContactCursor& c = cursor[a];
        if (c.end < 0 || c.last == b) return;
        c.last = b;
        ++c.end;
    });
    std::int64_t contactCount = 0;
    for (int r = 0; r < n; ++r) {
        if (cursor[r].end < 0) continue;
        region[r].contactBegin = static_cast<std::int32_t>(contactCount);
        contactCount += cursor[r].end;
        cursor[r] = {region[r].contactBegin, -1};
    }
    if (contactCount > std::numeric_limits<std::int32_t>::max())
        throw Error("area filter: too many small regions to index (" + std::to_string(contactCount) +
                    " contacts)");
    contacts.resize(static_cast<std::size_t>(contactCount));
    forEachContact([&](int a, int b, int lengthPx) {
        ContactCursor& c = cursor[a];
        if (c.end < 0) return;
        if (c.last == b) {
            contacts[c.end - 1].lengthPx += lengthPx;
        } else {
            c.last = b;
            contacts[c.end++] = {b, lengthPx};
        }
    });
    for (int r = 0; r < n; ++r) region[r].contactEnd = std::max(cursor[r].end, 0);
    cursor = {};

    // Union-find whose root is the absorbing region (its id breaks ties, as the region filter's does).
    auto find = [&](int x) {
        while (region[x].root != x) x = region[x].root = region[region[x].root].root;
        return x;
    };
    auto absorb = [&](int from, int into) {
        SieveRegion& f = region[from];
        SieveRegion& t = region[into];
        f.root = into;
        t.area += f.area;
        if (f.small && t.small) {  // a chain matters only while its root is small: never once it was large
            region[t.lastMember].nextMember = from;
            t.lastMember = f.lastMember;
        }
    };

    // A small root is made of small regions only, so no queued area exceeds their sum.
    const double belowMinimum = std::ceil(minAreaPx) - 1;
    const std::int64_t maxArea = belowMinimum < static_cast<double>(smallAreaSum)
                                     ? static_cast<std::int64_t>(belowMinimum)
                                     : smallAreaSum;
    AreaQueue queue(region, maxArea);
    std::vector<std::int32_t> around;  // the neighbours of the region being decided
    std::vector<std::int64_t> shared;  // and the pixel edges it shares with each
    queue.drain(
        [&](std::int64_t a, int r) {
            SieveRegion& self = region[r];
            if (self.root != r || self.area != a) return;  // absorbed, or queued again with its grown area
            if (self.nextMember < 0 && self.contactEnd - self.contactBegin == 1) {
                // One neighbour, most specks: it takes the region, and no other region comes to touch it.
                absorb(r, find(contacts[self.contactBegin].region));
                ++result.regionsAbsorbed;
                const int target = self.root;
                if (static_cast<double>(region[target].area) < minAreaPx)
                    queue.push(region[target].area, target);
                return;
            }
            around.clear();
            shared.clear();
            for (int m = r; m >= 0; m = region[m].nextMember)
                for (int k = region[m].contactBegin; k < region[m].contactEnd; ++k) {
                    const int x = find(contacts[k].region);
                    if (x == r) continue;
                    SieveRegion& neighbour = region[x];
                    if (neighbour.seenBy != r) {
                        neighbour.seenBy = r;
                        neighbour.seenIndex = static_cast<std::int32_t>(around.size());
                        around.push_back(x);
                        shared.push_back(0);
                    }
                    shared[neighbour.seenIndex] += contacts[k].lengthPx;
                }
            if (around.empty()) return;  // the only region left
            std::size_t best = 0;
            for (std::size_t i = 1; i < around.size(); ++i) {
                const std::int64_t ai = region[around[i]].area, ab = region[around[best]].area;
                if (ai > ab || (ai == ab && (shared[i] > shared[best] ||
                                             (shared[i] == shared[best] && around[i] < around[best]))))
                    best = i;
            }
            const int target = around[best];
            absorb(r, target);
            ++result.regionsAbsorbed;
            // r's other neighbours of the target's class now touch it: one region, as a fresh extraction has
            // it.
            const std::uint16_t targetClass = region[target].classId;
            for (int x : around)
                if (x != target && region[x].classId == targetClass) absorb(x, target);
            if (static_cast<double>(region[target].area) < minAreaPx) queue.push(region[target].area, target);
        },
        // The regions and their contacts are read in queue order, not memory order: fetch them ahead.
        [&](int r) {
            __builtin_prefetch(&region[r]);
            __builtin_prefetch(contacts.data() + region[r].contactBegin);
        });
    if (result.regionsAbsorbed == 0) return result;

    // Relabel the raster, join the runs that now belong to one region, and number regions in raster order
    // of their first pixels (as connectRuns does). The ids reuse the roots' seenBy fields.
    for (int r = 0; r < n; ++r) {  // in id order, so that the runs below find their roots in one step
        region[r].root = find(r);
        region[r].seenBy = -1;
    }
    int newCount = 0;
    std::size_t out = 0;
    for (int y = 0; y < height; ++y) {
        std::uint16_t* row = labels + static_cast<std::size_t>(y) * width;
        const std::size_t begin = static_cast<std::size_t>(rowStart[y]);
        const std::size_t end = static_cast<std::size_t>(rowStart[y + 1]);
        regions.rowStart[y] = static_cast<std::int32_t>(out);
        for (std::size_t k = begin; k < end; ++k) {
            PixelRun run = runs[k];
            SieveRegion& root = region[region[run.region].root];
            if (row[run.x0] != root.classId) {
                std::fill(row + run.x0, row + run.x1, root.classId);
                result.pixelsRelabelled += run.x1 - run.x0;
            }
            if (root.seenBy < 0) root.seenBy = newCount++;
            run.region = root.seenBy;
            if (out > static_cast<std::size_t>(rowStart[y]) && runs[out - 1].region == run.region)
                runs[out - 1].x1 = run.x1;
            else
                runs[out++] = run;
        }
    }
    regions.rowStart[height] = static_cast<std::int32_t>(out);
    runs.resize(out);
    regions.verticalContacts.clear();  // of the labels before
    regions.verticalContactsListed = false;
    regions.regionCount = newCount;
    result.regionsAfter = newCount;
    return result;
}

}  // namespace spectramap
