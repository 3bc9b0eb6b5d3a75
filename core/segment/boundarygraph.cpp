#include "segment/boundarygraph.h"

#include <algorithm>
#include <numeric>
#include <string>

#include "util/error.h"

namespace spectramap {

namespace {

// Directions 0 east, 1 south, 2 west, 3 north (pixel coordinates, y down).
constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};
// The four pixels around a vertex, clockwise on screen: 0 NW, 1 NE, 2 SE, 3 SW (offsets from the vertex).
// Leaving a vertex in direction d, the crack has pixel (d + 2) & 3 on its (-dy, dx) side and (d + 1) & 3 on
// the other.
constexpr int kCellDx[4] = {-1, 0, 0, -1};
constexpr int kCellDy[4] = {-1, -1, 0, 0};

int directionOf(const GridPoint& a, const GridPoint& b) {
    if (b.x > a.x) return 0;
    if (b.y > a.y) return 1;
    if (b.x < a.x) return 2;
    return 3;
}

int turnCross(int dirIn, int dirOut) {
    return kDx[dirIn] * kDy[dirOut] - kDy[dirIn] * kDx[dirOut];
}

// Three or more labels around the vertex, or two labels on the diagonals (a checkerboard vertex: under
// 4-connectivity the diagonal pixels are four regions or three, never two).
bool isNodeCells(int nw, int ne, int se, int sw) {
    const int distinct = 1 + (ne != nw) + (se != nw && se != ne) + (sw != nw && sw != ne && sw != se);
    return distinct >= 3 || (nw == se && ne == sw && nw != ne);
}

std::int64_t arcShoelace(const std::vector<GridPoint>& p) {
    std::int64_t s = 0;
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
        s += static_cast<std::int64_t>(p[i].x) * p[i + 1].y - static_cast<std::int64_t>(p[i + 1].x) * p[i].y;
    return s;
}

// Removes vertices where the boundary runs straight on (joins of arcs at dissolved nodes).
void dropStraightVertices(std::vector<GridPoint>& p, bool closed) {
    if (p.size() < 3) return;
    std::vector<GridPoint> out;
    out.reserve(p.size());
    if (closed) {
        p.pop_back();
        const std::size_t n = p.size();
        for (std::size_t i = 0; i < n; ++i)
            if (cross(p[(i + n - 1) % n], p[i], p[(i + 1) % n]) != 0) out.push_back(p[i]);
        out.push_back(out.front());
    } else {
        out.push_back(p.front());
        for (std::size_t i = 1; i + 1 < p.size(); ++i)
            if (cross(out.back(), p[i], p[i + 1]) != 0) out.push_back(p[i]);
        out.push_back(p.back());
    }
    p.swap(out);
}

class Tracer {
  public:
    Tracer(const std::uint16_t* labels, int width, int height, const std::vector<PixelRun>& runs,
           const std::vector<std::int32_t>& rowStart)
        : labels_(labels),
          w_(width),
          h_(height),
          runs_(runs),
          rowStart_(rowStart),
          visited_(static_cast<std::size_t>(width + 1) * (height + 1), 0) {}

    int cell(int px, int py) const {
        return (static_cast<unsigned>(px) < static_cast<unsigned>(w_) &&
                static_cast<unsigned>(py) < static_cast<unsigned>(h_))
                   ? labels_[static_cast<std::size_t>(py) * w_ + px]
                   : -1;
    }
    int around(int vx, int vy, int k) const { return cell(vx + kCellDx[k], vy + kCellDy[k]); }
    bool isCorner(int vx, int vy) const { return (vx == 0 || vx == w_) && (vy == 0 || vy == h_); }
    bool isNode(int vx, int vy) const {
        return isCorner(vx, vy) ||
               isNodeCells(around(vx, vy, 0), around(vx, vy, 1), around(vx, vy, 2), around(vx, vy, 3));
    }

    int regionOfPixel(int px, int py) const {
        if (static_cast<unsigned>(px) >= static_cast<unsigned>(w_) ||
            static_cast<unsigned>(py) >= static_cast<unsigned>(h_))
            return kOutsideRegion;
        const auto first = runs_.begin() + rowStart_[py];
        const auto last = runs_.begin() + rowStart_[py + 1];
        const auto it = std::upper_bound(first, last, px, [](int x, const PixelRun& r) { return x < r.x0; });
        return (it - 1)->region;
    }

    std::size_t key(int vx, int vy) const { return static_cast<std::size_t>(vy) * (w_ + 1) + vx; }
    std::uint8_t& crackFlag(int vx, int vy, int dir, std::uint8_t& bit) {
        // East and south cracks belong to their vertex; west and north ones to the neighbouring vertex.
        switch (dir) {
            case 0:
                bit = 1;
                return visited_[key(vx, vy)];
            case 1:
                bit = 2;
                return visited_[key(vx, vy)];
            case 2:
                bit = 1;
                return visited_[key(vx - 1, vy)];
            default:
                bit = 2;
                return visited_[key(vx, vy - 1)];
        }
    }
    // crackFlag sets bit, so it must run before bit is read: in "crackFlag(..., bit) |= bit" C++17 reads the
    // right side first (clang does; GCC 12 happened not to), and "&" leaves the order unspecified.
    bool visited(int vx, int vy, int dir) {
        std::uint8_t bit = 0;
        const std::uint8_t flags = crackFlag(vx, vy, dir, bit);
        return (flags & bit) != 0;
    }
    void markVisited(int vx, int vy, int dir) {
        std::uint8_t bit = 0;
        std::uint8_t& flags = crackFlag(vx, vy, dir, bit);
        flags |= bit;
    }

    // Follows the boundary from vertex (vx, vy) leaving in direction dir until the next node (open) or back
    // to the start (closed: a ring that meets no node).
    BoundaryArc trace(int vx, int vy, int dir, bool closed) {
        BoundaryArc arc;
        const int a = around(vx, vy, (dir + 2) & 3);  // label on the left side
        const int b = around(vx, vy, (dir + 1) & 3);  // label on the right side
        {
            const int k = (dir + 2) & 3;
            arc.leftRegion = regionOfPixel(vx + kCellDx[k], vy + kCellDy[k]);
            const int j = (dir + 1) & 3;
            arc.rightRegion = regionOfPixel(vx + kCellDx[j], vy + kCellDy[j]);
        }
        arc.points.push_back({vx, vy});
        int x = vx, y = vy, d = dir;
        std::int64_t length = 0;
        for (;;) {
            markVisited(x, y, d);
            x += kDx[d];
            y += kDy[d];
            ++length;
            if (closed && x == vx && y == vy) break;
            // Behind us lie a (left) and b (right); the two pixels ahead decide where the boundary goes.
            const int frontLeft = around(x, y, (d + 2) & 3);
            const int frontRight = around(x, y, (d + 1) & 3);
            const bool node = (frontLeft != a && frontLeft != b) || (frontRight != a && frontRight != b) ||
                              (frontLeft == b && frontRight == a) || isCorner(x, y);
            if (node) {
                if (closed) throw Error("boundary tracing: a ring without nodes met a node");
                arc.points.push_back({x, y});
                break;
            }
            int next = d;
            if (frontLeft == a)
                next = frontRight == b ? d : (d + 3) & 3;  // straight on, or round the right pixel's corner
            else
                next = (d + 1) & 3;  // round the left pixel's corner
            if (next != d) arc.points.push_back({x, y});
            d = next;
        }
        if (closed) {
            if (d == dir) arc.points.erase(arc.points.begin());  // the start was mid-way along a straight run
            arc.points.push_back(arc.points.front());
        }
        arc.lengthPx = length;
        return arc;
    }

  private:
    const std::uint16_t* labels_;
    int w_, h_;
    const std::vector<PixelRun>& runs_;
    const std::vector<std::int32_t>& rowStart_;
    std::vector<std::uint8_t> visited_;
};

int nodeIndex(const std::vector<GridPoint>& nodes, const GridPoint& p) {
    const auto it = std::lower_bound(nodes.begin(), nodes.end(), p, rasterLess);
    if (it == nodes.end() || !(*it == p)) throw Error("boundary tracing: an arc ended away from any node");
    return static_cast<int>(it - nodes.begin());
}

}  // namespace

void canonicalizeArc(BoundaryArc& arc) {
    auto& p = arc.points;
    if (p.size() < 2) return;
    bool reverse = false;
    if (arc.closed()) {
        p.pop_back();
        const auto first = std::min_element(p.begin(), p.end(), rasterLess);
        std::rotate(p.begin(), first, p.end());
        if (p.size() > 2 && rasterLess(p.back(), p[1])) {
            std::reverse(p.begin() + 1, p.end());
            std::swap(arc.leftRegion, arc.rightRegion);
        }
        p.push_back(p.front());
        return;
    }
    if (p.front() == p.back())
        reverse = p.size() > 3 && rasterLess(p[p.size() - 2], p[1]);
    else
        reverse = rasterLess(p.back(), p.front());
    if (reverse) {
        std::reverse(p.begin(), p.end());
        std::swap(arc.leftRegion, arc.rightRegion);
        std::swap(arc.startNode, arc.endNode);
    }
}

std::int64_t ringArea2(const BoundaryGraph& graph, const RingTopology& ring, const ArcPoints* arcPoints) {
    std::int64_t s = 0;
    for (const ArcUse& use : ring.arcs) {
        const auto& pts = arcPoints ? (*arcPoints)[use.arc] : graph.arcs[use.arc].points;
        const std::int64_t a = arcShoelace(pts);
        s += use.reversed ? -a : a;
    }
    return s;
}

namespace {

void appendRing(const BoundaryGraph& graph, const RingTopology& ring, const ArcPoints* arcPoints, Ring& out) {
    out.clear();
    for (const ArcUse& use : ring.arcs) {
        const auto& pts = arcPoints ? (*arcPoints)[use.arc] : graph.arcs[use.arc].points;
        if (pts.size() < 2) continue;
        if (use.reversed)
            for (std::size_t i = pts.size() - 1; i > 0; --i) out.push_back(pts[i]);
        else
            out.insert(out.end(), pts.begin(), pts.end() - 1);
    }
    canonicalizeRing(out);
}

}  // namespace

GridPolygon assemblePolygon(const BoundaryGraph& graph, int region, const ArcPoints* arcPoints) {
    GridPolygon polygon;
    const auto& rings = graph.regionRings.at(static_cast<std::size_t>(region));
    polygon.rings.resize(rings.size());
    for (std::size_t i = 0; i < rings.size(); ++i) appendRing(graph, rings[i], arcPoints, polygon.rings[i]);
    return polygon;
}

void assembleRings(BoundaryGraph& graph, int regionCount) {
    const auto& arcs = graph.arcs;
    const int arcCount = static_cast<int>(arcs.size());
    // Half-arc h = 2 * arc + reversed: the arc as one of its two regions' rings runs along it.
    auto regionOf = [&](int h) { return (h & 1) ? arcs[h >> 1].rightRegion : arcs[h >> 1].leftRegion; };
    auto startNode = [&](int h) { return (h & 1) ? arcs[h >> 1].endNode : arcs[h >> 1].startNode; };
    auto endNode = [&](int h) { return (h & 1) ? arcs[h >> 1].startNode : arcs[h >> 1].endNode; };
    std::vector<std::uint8_t> firstDir(arcCount), lastDir(arcCount);
    for (int a = 0; a < arcCount; ++a) {
        const auto& p = arcs[a].points;
        if (p.size() < 2) throw Error("boundary graph: an arc with fewer than two vertices");
        firstDir[a] = static_cast<std::uint8_t>(directionOf(p[0], p[1]));
        lastDir[a] = static_cast<std::uint8_t>(directionOf(p[p.size() - 2], p.back()));
    }
    auto outDir = [&](int h) { return (h & 1) ? (lastDir[h >> 1] + 2) & 3 : firstDir[h >> 1]; };
    auto inDir = [&](int h) { return (h & 1) ? (firstDir[h >> 1] + 2) & 3 : lastDir[h >> 1]; };

    // Half-arcs leaving each node (at most four), by counting sort.
    const int nodeCount = static_cast<int>(graph.nodes.size());
    std::vector<int> outStart(nodeCount + 1, 0);
    for (int h = 0; h < 2 * arcCount; ++h)
        if (regionOf(h) >= 0 && startNode(h) >= 0) ++outStart[startNode(h) + 1];
    std::partial_sum(outStart.begin(), outStart.end(), outStart.begin());
    std::vector<int> outList(outStart.back());
    {
        std::vector<int> fill(outStart.begin(), outStart.end() - 1);
        for (int h = 0; h < 2 * arcCount; ++h)
            if (regionOf(h) >= 0 && startNode(h) >= 0) outList[fill[startNode(h)]++] = h;
    }

    graph.regionRings.assign(static_cast<std::size_t>(regionCount), {});
    std::vector<std::uint8_t> used(2 * static_cast<std::size_t>(arcCount), 0);
    for (int h0 = 0; h0 < 2 * arcCount; ++h0) {
        const int region = regionOf(h0);
        if (region < 0 || used[h0]) continue;
        if (region >= regionCount) throw Error("boundary graph: region id out of range");
        RingTopology ring;
        if (arcs[h0 >> 1].closed()) {
            used[h0] = 1;
            ring.arcs.push_back({h0 >> 1, (h0 & 1) != 0});
        } else {
            int h = h0;
            do {
                if (used[h]) throw Error("boundary graph: rings do not close");
                used[h] = 1;
                ring.arcs.push_back({h >> 1, (h & 1) != 0});
                const int node = endNode(h);
                const int dirIn = inDir(h);
                int next = -1;
                for (int k = outStart[node]; k < outStart[node + 1]; ++k) {
                    const int cand = outList[k];
                    if (regionOf(cand) != region) continue;
                    // Two candidates only where two diagonal pixels of the region touch: turn away from the
                    // region there (round the other pixels' corner), keeping every ring simple.
                    if (next < 0 || turnCross(dirIn, outDir(cand)) == -1) next = cand;
                }
                if (next < 0) throw Error("boundary graph: a ring stops at a node");
                h = next;
            } while (h != h0);
        }
        ring.outer = ringArea2(graph, ring) > 0;
        graph.regionRings[region].push_back(std::move(ring));
    }
    // Outer ring first, holes in raster order of their smallest vertex (deterministic output).
    Ring scratch;
    for (int r = 0; r < regionCount; ++r) {
        auto& rings = graph.regionRings[r];
        const auto outerCount =
            std::count_if(rings.begin(), rings.end(), [](const auto& x) { return x.outer; });
        if (outerCount != 1)
            throw Error("boundary graph: region " + std::to_string(r) + " has " + std::to_string(outerCount) +
                        " outer rings");
        std::vector<std::pair<GridPoint, RingTopology>> keyed;
        keyed.reserve(rings.size());
        for (auto& ring : rings) {
            appendRing(graph, ring, nullptr, scratch);
            keyed.emplace_back(scratch.front(), std::move(ring));
        }
        std::stable_sort(keyed.begin(), keyed.end(), [](const auto& l, const auto& rr) {
            if (l.second.outer != rr.second.outer) return l.second.outer;
            return rasterLess(l.first, rr.first);
        });
        for (std::size_t i = 0; i < keyed.size(); ++i) rings[i] = std::move(keyed[i].second);
    }
}

std::vector<int> regionParents(const BoundaryGraph& graph, int regionCount) {
    // For every half-arc: is it on its region's outer ring?
    const std::size_t arcCount = graph.arcs.size();
    std::vector<std::int8_t> onOuter(2 * arcCount, -1);  // -1: no region (outside)
    for (int r = 0; r < regionCount; ++r)
        for (const auto& ring : graph.regionRings[r])
            for (const ArcUse& use : ring.arcs)
                onOuter[2 * use.arc + (use.reversed ? 1 : 0)] = ring.outer ? 1 : 0;
    // Regions whose outer rings touch are siblings; a sibling group's outer boundary lies along one region's
    // hole (the parent) or along the frame (no parent).
    std::vector<int> uf(static_cast<std::size_t>(regionCount));
    std::iota(uf.begin(), uf.end(), 0);
    auto find = [&](int x) {
        while (uf[x] != x) x = uf[x] = uf[uf[x]];
        return x;
    };
    for (std::size_t a = 0; a < arcCount; ++a) {
        const auto& arc = graph.arcs[a];
        if (arc.leftRegion >= 0 && arc.rightRegion >= 0 && onOuter[2 * a] == 1 && onOuter[2 * a + 1] == 1)
            uf[find(arc.leftRegion)] = find(arc.rightRegion);
    }
    std::vector<int> groupParent(static_cast<std::size_t>(regionCount), -2);
    for (std::size_t a = 0; a < arcCount; ++a) {
        const auto& arc = graph.arcs[a];
        for (int side = 0; side < 2; ++side) {
            const int region = side ? arc.rightRegion : arc.leftRegion;
            const int other = side ? arc.leftRegion : arc.rightRegion;
            if (region < 0 || onOuter[2 * a + side] != 1) continue;
            if (other < 0)
                groupParent[find(region)] = -1;
            else if (onOuter[2 * a + (1 - side)] == 0)
                groupParent[find(region)] = other;
        }
    }
    std::vector<int> parents(static_cast<std::size_t>(regionCount));
    for (int r = 0; r < regionCount; ++r) parents[r] = std::max(groupParent[find(r)], -1);
    return parents;
}

BoundaryGraph traceBoundaryGraph(const std::uint16_t* labels, int width, int height,
                                 const std::vector<PixelRun>& runs, const std::vector<std::int32_t>& rowStart,
                                 int regionCount) {
    BoundaryGraph graph;
    graph.width = width;
    graph.height = height;
    if (width <= 0 || height <= 0) return graph;
    Tracer tracer(labels, width, height, runs, rowStart);

    // Nodes can only sit where a run starts or ends in the row above or below the vertex: elsewhere the
    // pixels above the vertex are equal and so are those below. Merge both rows' run boundaries.
    std::vector<int> candidates;
    for (int vy = 0; vy <= height; ++vy) {
        candidates.clear();
        auto addRow = [&](int y) {
            if (y < 0 || y >= height) return;
            for (int k = rowStart[y]; k < rowStart[y + 1]; ++k) candidates.push_back(runs[k].x0);
        };
        addRow(vy - 1);
        const std::size_t mid = candidates.size();
        addRow(vy);
        std::inplace_merge(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(mid),
                           candidates.end());
        candidates.push_back(width);
        int last = -1;
        for (int x : candidates) {
            if (x == last) continue;
            last = x;
            if (tracer.isNode(x, vy)) graph.nodes.push_back({x, vy});
        }
    }

    for (int n = 0; n < static_cast<int>(graph.nodes.size()); ++n) {
        const GridPoint v = graph.nodes[n];
        for (int dir = 0; dir < 4; ++dir) {
            if (tracer.around(v.x, v.y, (dir + 2) & 3) == tracer.around(v.x, v.y, (dir + 1) & 3)) continue;
            if (tracer.visited(v.x, v.y, dir)) continue;
            BoundaryArc arc = tracer.trace(v.x, v.y, dir, false);
            arc.startNode = n;
            arc.endNode = nodeIndex(graph.nodes, arc.points.back());
            graph.arcs.push_back(std::move(arc));
        }
    }
    // Rings that meet no node (an island inside one other region) are found by their unvisited vertical
    // cracks.
    for (int y = 0; y < height; ++y)
        for (int k = rowStart[y]; k < rowStart[y + 1]; ++k) {
            const int x = runs[k].x0;
            if (x == 0 || tracer.visited(x, y, 1)) continue;
            graph.arcs.push_back(tracer.trace(x, y, 1, true));
        }
    for (auto& arc : graph.arcs) canonicalizeArc(arc);
    assembleRings(graph, regionCount);
    return graph;
}

void mergeRegionsInGraph(BoundaryGraph& graph, const std::vector<int>& newRegionOf, int newRegionCount) {
    std::vector<BoundaryArc> arcs;
    arcs.reserve(graph.arcs.size());
    for (auto& arc : graph.arcs) {
        const int l = arc.leftRegion >= 0 ? newRegionOf[arc.leftRegion] : kOutsideRegion;
        const int r = arc.rightRegion >= 0 ? newRegionOf[arc.rightRegion] : kOutsideRegion;
        if (l == r) continue;  // now inside one region
        arc.leftRegion = l;
        arc.rightRegion = r;
        arcs.push_back(std::move(arc));
    }
    // Arc ends at every node; nodes left with two ends (and not a frame corner) now separate only two
    // regions.
    const int nodeCount = static_cast<int>(graph.nodes.size());
    std::vector<std::vector<std::pair<int, bool>>> ends(
        static_cast<std::size_t>(nodeCount));  // (arc, atStart)
    for (int a = 0; a < static_cast<int>(arcs.size()); ++a) {
        if (arcs[a].closed()) continue;
        ends[arcs[a].startNode].push_back({a, true});
        ends[arcs[a].endNode].push_back({a, false});
    }
    auto isCorner = [&](const GridPoint& p) {
        return (p.x == 0 || p.x == graph.width) && (p.y == 0 || p.y == graph.height);
    };
    std::vector<std::uint8_t> dissolved(static_cast<std::size_t>(nodeCount), 0);
    for (int n = 0; n < nodeCount; ++n) dissolved[n] = ends[n].size() == 2 && !isCorner(graph.nodes[n]);

    // The other arc end at a dissolved node.
    auto otherEnd = [&](int node, int arc, bool atStart) {
        const auto& e = ends[node];
        return (e[0].first == arc && e[0].second == atStart) ? e[1] : e[0];
    };
    std::vector<BoundaryArc> joined;
    joined.reserve(arcs.size());
    std::vector<std::uint8_t> consumed(arcs.size(), 0);
    for (int a0 = 0; a0 < static_cast<int>(arcs.size()); ++a0) {
        if (consumed[a0]) continue;
        if (arcs[a0].closed()) {
            consumed[a0] = 1;
            joined.push_back(std::move(arcs[a0]));
            continue;
        }
        // Walk back to the start of the chain (a kept node), or once round a cycle of dissolved nodes.
        int a = a0;
        bool forward = true;  // the chain runs along arc a forwards
        bool cycle = false;
        for (;;) {
            const int startNodeOfUse = forward ? arcs[a].startNode : arcs[a].endNode;
            if (!dissolved[startNodeOfUse]) break;
            const auto [prevArc, prevAtStart] = otherEnd(startNodeOfUse, a, forward);
            // The previous arc must end at this node along the chain: if its end here is its start, reverse
            // it.
            a = prevArc;
            forward = !prevAtStart;
            if (a == a0 && forward) {
                cycle = true;
                break;
            }
        }
        BoundaryArc chain;
        const auto& first = arcs[a];
        chain.leftRegion = forward ? first.leftRegion : first.rightRegion;
        chain.rightRegion = forward ? first.rightRegion : first.leftRegion;
        chain.startNode = forward ? first.startNode : first.endNode;
        const int startArc = a;
        const bool startForward = forward;
        for (;;) {
            consumed[a] = 1;
            const auto& arc = arcs[a];
            if (chain.points.empty()) {
                if (forward)
                    chain.points = arc.points;
                else
                    chain.points.assign(arc.points.rbegin(), arc.points.rend());
            } else if (forward) {
                chain.points.insert(chain.points.end(), arc.points.begin() + 1, arc.points.end());
            } else {
                chain.points.insert(chain.points.end(), arc.points.rbegin() + 1, arc.points.rend());
            }
            chain.lengthPx += arc.lengthPx;
            const int endNodeOfUse = forward ? arc.endNode : arc.startNode;
            if (!dissolved[endNodeOfUse]) {
                chain.endNode = endNodeOfUse;
                break;
            }
            const auto [nextArc, nextAtStart] = otherEnd(endNodeOfUse, a, !forward);
            a = nextArc;
            forward = nextAtStart;
            if (a == startArc && forward == startForward) {  // round a cycle of dissolved nodes
                cycle = true;
                break;
            }
        }
        if (cycle) {
            chain.startNode = chain.endNode = -1;
            dropStraightVertices(chain.points, true);
        } else {
            dropStraightVertices(chain.points, false);
        }
        joined.push_back(std::move(chain));
    }
    // Renumber the nodes that stay.
    std::vector<int> newNode(static_cast<std::size_t>(nodeCount), -1);
    std::vector<GridPoint> nodes;
    for (int n = 0; n < nodeCount; ++n)
        if (!dissolved[n] && !ends[n].empty()) {
            newNode[n] = static_cast<int>(nodes.size());
            nodes.push_back(graph.nodes[n]);
        }
    for (auto& arc : joined) {
        if (!arc.closed()) {
            arc.startNode = newNode[arc.startNode];
            arc.endNode = newNode[arc.endNode];
        }
        canonicalizeArc(arc);
    }
    graph.nodes = std::move(nodes);
    graph.arcs = std::move(joined);
    assembleRings(graph, newRegionCount);
}

}  // namespace spectramap
