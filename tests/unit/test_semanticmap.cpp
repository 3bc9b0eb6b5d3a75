// The stitched map: nearest-centre ownership of overlaps, merging across frames, no gaps or overlaps at
// seams, and per-frame work that does not grow with the map.
#include <gtest/gtest.h>

#include <ogr_geometry.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "map/gridoverlay.h"
#include "map/semanticmap.h"
#include "util/error.h"

using namespace spectramap;

namespace {

constexpr double kE0 = 500000, kN0 = 3400000;  // somewhere in a northern UTM zone

std::vector<UtmPoint> square(double cx, double cy, double half, double rotationDeg = 0) {
    const double r = rotationDeg * M_PI / 180;
    std::vector<UtmPoint> out;
    for (auto [u, v] : {std::pair{-1.0, 1.0}, {1.0, 1.0}, {1.0, -1.0}, {-1.0, -1.0}}) {
        const double x = u * half, y = v * half;
        out.push_back(
            {kE0 + cx + x * std::cos(r) + y * std::sin(r), kN0 + cy - x * std::sin(r) + y * std::cos(r)});
    }
    return out;
}

OGRPolygon polygonOf(const std::vector<UtmPoint>& points) {
    OGRPolygon p;
    auto* ring = new OGRLinearRing();
    for (const UtmPoint& q : points) ring->addPoint(q.eastingM, q.northingM);
    ring->addPoint(points.front().eastingM, points.front().northingM);
    p.addRingDirectly(ring);
    return p;
}

MapFootprint footprintAt(int id, double cx, double cy, double half, double rotationDeg = 0) {
    MapFootprint f;
    f.frameId = id;
    f.gsdM = 0.1;
    f.centre = {kE0 + cx, kN0 + cy};
    f.outline = square(cx, cy, half, rotationDeg);
    return f;
}

// A frame that sees one class everywhere.
std::vector<FramePolygon> whole(const MapFootprint& f, int classId) {
    return {FramePolygon{classId, polygonOf(f.outline), 0.1}};
}

std::vector<MapClass> classes() {
    return {{1, "grass", "things/vegetation/grass", {0, 200, 0}},
            {2, "road", "", {90, 90, 90}},
            {3, "water", "", {0, 0, 255}}};
}

double areaOfClass(const SemanticMap& map, int classId) {
    double a = 0;
    for (const auto& [id, f] : map.features())
        if (f.classId == classId) a += f.geometry.get_Area();
    return a;
}

std::unique_ptr<OGRGeometry> unionOfAll(const SemanticMap& map) {
    OGRMultiPolygon all;
    for (const auto& [id, f] : map.features())
        for (int i = 0; i < f.geometry.getNumGeometries(); ++i) all.addGeometry(f.geometry.getGeometryRef(i));
    return std::unique_ptr<OGRGeometry>(all.UnionCascaded());
}

}  // namespace

TEST(SemanticMap, SameClassAcrossFramesBecomesOneFeature) {
    SemanticMap map(UtmZone{14, true}, classes());
    const MapFootprint a = footprintAt(0, 0, 0, 10), b = footprintAt(1, 10, 0, 10);
    map.addFrame(a, whole(a, 1));
    const AddFrameStats stats = map.addFrame(b, whole(b, 1));
    EXPECT_EQ(stats.neighbourFrames, 1);
    ASSERT_EQ(map.features().size(), 1u);
    const MapFeature& f = map.features().begin()->second;
    EXPECT_NEAR(f.areaM2, 30 * 20, 1e-6);
    EXPECT_TRUE(f.geometry.IsValid());
    EXPECT_EQ(f.geometry.getNumGeometries(), 1);
    EXPECT_EQ(f.frameIds, (std::set<int>{0, 1}));
    EXPECT_EQ(f.className, "grass");
    EXPECT_EQ(f.instanceLabel, "things/vegetation/grass");
    EXPECT_NEAR(f.meanScore, 0.1, 1e-12);
    EXPECT_EQ(map.footprints().size(), 2u);
}

TEST(SemanticMap, OverlapGoesToTheNearestFrameCentre) {
    SemanticMap map(UtmZone{14, true}, classes());
    const MapFootprint a = footprintAt(0, 0, 0, 10), b = footprintAt(1, 10, 0, 10);
    map.addFrame(a, whole(a, 1));
    map.addFrame(b, whole(b, 2));
    // Seam halfway between the centres (x = 5): grass -10..5, road 5..20, never both.
    EXPECT_NEAR(areaOfClass(map, 1), 15 * 20, 1e-6);
    EXPECT_NEAR(areaOfClass(map, 2), 15 * 20, 1e-6);
    EXPECT_NEAR(map.classAreasM2().at(2), 300, 1e-6);
    // The same in the other order: ownership does not depend on which frame came first.
    SemanticMap reversed(UtmZone{14, true}, classes());
    reversed.addFrame(b, whole(b, 2));
    reversed.addFrame(a, whole(a, 1));
    EXPECT_NEAR(areaOfClass(reversed, 1), 300, 1e-6);
    EXPECT_NEAR(areaOfClass(reversed, 2), 300, 1e-6);
}

TEST(SemanticMap, SeamsHaveNoGapsOrOverlapsWithRotatedFrames) {
    SemanticMap map(UtmZone{14, true}, classes());
    OGRMultiPolygon footprints;
    int id = 0;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) {
            const MapFootprint f = footprintAt(id, col * 14.3 + 0.7 * row, row * 13.1, 10, 7.0 * id - 20);
            // Two classes per frame, split along a line through the frame (a different one in each frame).
            const std::vector<UtmPoint> left =
                clipConvex(f.outline, 1, 0.3 * id, f.centre.eastingM + 0.3 * id * f.centre.northingM);
            const std::vector<UtmPoint> right =
                clipConvex(f.outline, -1, -0.3 * id, -(f.centre.eastingM + 0.3 * id * f.centre.northingM));
            const AddFrameStats stats = map.addFrame(f, {FramePolygon{1 + id % 3, polygonOf(left)},
                                                         FramePolygon{1 + (id + 1) % 3, polygonOf(right)}});
            EXPECT_EQ(stats.sliversDropped, 0);  // a gap in the map
            const OGRPolygon footprint = polygonOf(f.outline);
            footprints.addGeometry(&footprint);
            ++id;
        }
    std::unique_ptr<OGRGeometry> covered(footprints.UnionCascaded());
    double sum = 0;
    for (const auto& [fid, f] : map.features()) {
        EXPECT_TRUE(f.geometry.IsValid()) << fid;
        sum += f.geometry.get_Area();
    }
    const std::unique_ptr<OGRGeometry> all = unionOfAll(map);
    // Sum of feature areas == area of their union (no overlaps) == area covered by the frames (no gaps), up
    // to the outline's vertices moving onto the map grid (at most half a diagonal step each way).
    const OGRMultiPolygon coveredParts = polygonParts(covered.get(), 0);
    double outlineM = 0;
    for (const OGRPolygon* part : coveredParts)
        for (const OGRLinearRing* ring : part) outlineM += ring->get_Length();
    const double snapM2 = outlineM * SemanticMap::kGridM * M_SQRT1_2;
    EXPECT_NEAR(sum, coveredParts.get_Area(), snapM2);
    EXPECT_NEAR(polygonParts(all.get(), 0).get_Area(), sum, 1e-3);
    EXPECT_GT(sum, 3 * 14 * 3 * 13.0);
    // Features of different classes meet but do not overlap.
    for (const auto& [i, f] : map.features())
        for (const auto& [k, g] : map.features()) {
            if (i >= k) continue;
            std::unique_ptr<OGRGeometry> both(f.geometry.Intersection(&g.geometry));
            double overlap = 0;
            if (both) overlap = polygonParts(both.get(), 0).get_Area();
            EXPECT_LT(overlap, 1e-4) << i << " " << k;
            if (f.classId == g.classId) {
                EXPECT_FALSE(f.geometry.Intersects(&g.geometry)) << "unmerged " << i << " " << k;
            }
        }
}

TEST(SemanticMap, DisjointSameClassPolygonsStaySeparateAndTouchingOnesMerge) {
    SemanticMap map(UtmZone{14, true}, classes());
    const MapFootprint a = footprintAt(0, 0, 0, 10), b = footprintAt(1, 15, 0, 10);
    map.addFrame(
        a, {FramePolygon{3, polygonOf(square(-5, 0, 2))}, FramePolygon{3, polygonOf(square(4, 0, 3.5))}});
    EXPECT_EQ(map.features().size(), 2u);
    // Frame b sees the second pond continue east across the seam (x = 7.5).
    map.addFrame(b, {FramePolygon{3, polygonOf(square(9, 0, 3))}});
    ASSERT_EQ(map.features().size(), 2u);
    double small = 1e9, big = 0;
    for (const auto& [id, f] : map.features()) {
        small = std::min(small, f.areaM2);
        big = std::max(big, f.areaM2);
    }
    EXPECT_NEAR(small, 16, 1e-6);
    // 0.5..7.5 x -3.5..3.5 from frame a (the rest of it past the seam is frame b's), 7.5..12 x -3..3 from b.
    EXPECT_NEAR(big, 7 * 7 + 4.5 * 6, 1e-6);
}

TEST(SemanticMap, PerFrameWorkDoesNotGrowWithTheMap) {
    SemanticMap map(UtmZone{14, true}, classes());
    std::vector<int> examined;
    for (int i = 0; i < 60; ++i) {
        const MapFootprint f = footprintAt(i, i * 14.0, 0, 10);
        // Small ponds inside each frame's own cell: they never merge, so the map keeps growing.
        std::vector<FramePolygon> polygons;
        for (int k = 0; k < 4; ++k) polygons.push_back({3, polygonOf(square(i * 14.0 - 4.5 + 3 * k, 2, 1))});
        examined.push_back(map.addFrame(f, polygons).featuresExamined);
    }
    EXPECT_EQ(map.features().size(), 240u);
    // Only the neighbours' features are looked at: as few at frame 59 as at frame 5.
    EXPECT_LE(*std::max_element(examined.begin() + 5, examined.end()), 12);
    EXPECT_THROW(map.addFrame(footprintAt(3, 0, 0, 10), {}), std::exception);
}

TEST(SemanticMap, OneClassUnderRotatedFramesIsOneFeatureWithoutCracks) {
    // Seams between rotated frames run at odd angles, through no vertex of either side: the two sides of a
    // cut must still meet exactly, or the union keeps a crack (a zero-width inlet, drawn as a line through
    // uniform grass) or leaves the sides as two features.
    SemanticMap map(UtmZone{14, true}, classes());
    OGRMultiPolygon footprints;
    int id = 0;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 4; ++col) {
            const MapFootprint f = footprintAt(id, col * 14.3 + 0.7 * row, row * 13.1, 10, 11.0 * id - 23);
            map.addFrame(f, whole(f, 1));
            const OGRPolygon footprint = polygonOf(f.outline);
            footprints.addGeometry(&footprint);
            ++id;
        }
    ASSERT_EQ(map.features().size(), 1u);
    const OGRMultiPolygon& grass = map.features().begin()->second.geometry;
    ASSERT_EQ(grass.getNumGeometries(), 1);
    const OGRPolygon* outline = grass.getGeometryRef(0);
    EXPECT_EQ(outline->getNumInteriorRings(), 0);
    std::unique_ptr<OGRGeometry> covered(footprints.UnionCascaded());
    const OGRMultiPolygon truth = polygonParts(covered.get(), 0);
    ASSERT_EQ(truth.getNumGeometries(), 1);
    // An inlet adds twice its length to the outline.
    EXPECT_NEAR(outline->getExteriorRing()->get_Length(),
                truth.getGeometryRef(0)->getExteriorRing()->get_Length(), 0.01);
    EXPECT_NEAR(outline->get_Area(), truth.get_Area(), 0.01);
}

TEST(SemanticMap, ClassEdgeAlongASeamLeavesNoSliver) {
    // Two frames place the same class edge 2 cm either side of their seam (x = 5): a sees grass up to 4.98,
    // b up to 5.02. Clipped to their cells each leaves a strip 2 cm wide (a fifth of the GSD) of the other
    // class along the seam; those go to the neighbour along their length, not into the map.
    SemanticMap map(UtmZone{14, true}, classes());
    const MapFootprint a = footprintAt(0, 0, 0, 10), b = footprintAt(1, 10, 0, 10);
    auto rectangle = [](double west, double east) {
        return polygonOf(
            {{kE0 + west, kN0 + 10}, {kE0 + east, kN0 + 10}, {kE0 + east, kN0 - 10}, {kE0 + west, kN0 - 10}});
    };
    map.addFrame(a, {FramePolygon{1, rectangle(-10, 4.98), 0.1}, FramePolygon{2, rectangle(4.98, 10), 0.2}});
    const AddFrameStats stats = map.addFrame(
        b, {FramePolygon{1, rectangle(0, 5.02), 0.1}, FramePolygon{2, rectangle(5.02, 20), 0.2}});
    EXPECT_EQ(stats.sliversAbsorbed, 2);
    ASSERT_EQ(map.features().size(), 2u);
    for (const auto& [id, f] : map.features()) {
        ASSERT_EQ(f.geometry.getNumGeometries(), 1) << f.className;
        const OGRPolygon* p = f.geometry.getGeometryRef(0);
        EXPECT_GT(2 * p->get_Area() / p->getExteriorRing()->get_Length(), a.gsdM) << f.className;
        EXPECT_TRUE(f.geometry.IsValid());
    }
    // The edge ends up within the strips (4.98..5.02), the map still covers both frames.
    EXPECT_NEAR(areaOfClass(map, 1), 15 * 20, 0.05 * 20);
    EXPECT_NEAR(areaOfClass(map, 1) + areaOfClass(map, 2), 30 * 20, 1e-3);
}

// Memory follows the work: a footprint kilometres wide grows the index cell instead of filling millions of
// 20 m cells, and the map stays right (a feature per class, the frames merged).
TEST(SemanticMap, TheIndexCellGrowsWithTheFootprints) {
    SemanticMap map(UtmZone{14, true}, classes());
    map.addFrame(footprintAt(1, 0, 0, 10), whole(footprintAt(1, 0, 0, 10), 1));
    EXPECT_EQ(map.indexCellM(), 20.0);
    const std::size_t smallCells = map.indexCellCount();
    // 16 km across: at 20 m cells 640 000 of them; the cell doubles until 16 span the footprint.
    const MapFootprint wide = footprintAt(2, 8000, 0, 8000);
    map.addFrame(wide, whole(wide, 1));
    EXPECT_GE(map.indexCellM(), 16000.0 / SemanticMap::kFootprintCellsAcross);
    EXPECT_LE(
        map.indexCellCount(),
        2 * (SemanticMap::kFootprintCellsAcross + 2) * (SemanticMap::kFootprintCellsAcross + 2) + smallCells);
    // The rebuilt index still finds the neighbours: a third frame loses ground to the first (the second's
    // centre is kilometres away) and merges with the one feature.
    const MapFootprint third = footprintAt(3, -5, 0, 10);
    const AddFrameStats stats = map.addFrame(third, whole(third, 1));
    EXPECT_EQ(stats.neighbourFrames, 1);
    EXPECT_EQ(stats.featuresMerged, 1);
    ASSERT_EQ(map.features().size(), 1u);
    EXPECT_EQ(map.features().begin()->second.frameIds, (std::set<int>{1, 2, 3}));
}

// A footprint wider than the limit (a height of 1e9 m, a FOV of 179.9 degrees) is an error naming the frame
// and the limit, and leaves the map as it was; so is one with non-finite corners.
TEST(SemanticMap, AFootprintBeyondTheLimitIsAnErrorNamingTheFrame) {
    SemanticMap map(UtmZone{14, true}, classes());
    const MapFootprint huge = footprintAt(7, 0, 0, 3e8);
    try {
        map.addFrame(huge, whole(huge, 1));
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("frame 7: its ground footprint is 6e+05 km across, more than the 20 km"),
                  std::string::npos)
            << message;
    }
    EXPECT_TRUE(map.footprints().empty());
    EXPECT_EQ(map.indexCellCount(), 0u);
    MapFootprint nan = footprintAt(8, 0, 0, 10);
    nan.outline[2].eastingM = std::nan("");
    EXPECT_THROW(map.addFrame(nan, {}), Error);
    // Just under the limit is mapped.
    const MapFootprint limit = footprintAt(9, 0, 0, SemanticMap::kMaxFootprintM / 2 - 1);
    EXPECT_NO_THROW(map.addFrame(limit, whole(limit, 2)));
    // A stored map with such a footprint is refused the same way.
    EXPECT_THROW(SemanticMap::restore(UtmZone{14, true}, classes(), {huge}, {}), Error);
}

// A feature far wider than the index cell (read back from a file) goes to the short list of wide ones: no
// cell per 20 m of it, and it is still found.
TEST(SemanticMap, AWideStoredFeatureDoesNotFillTheIndex) {
    MapFeature f;
    f.id = 1;
    f.classId = 1;
    const OGRPolygon big = polygonOf(square(0, 0, 1e6));
    f.geometry.addGeometry(&big);
    f.areaM2 = f.geometry.get_Area();
    SemanticMap map = SemanticMap::restore(UtmZone{14, true}, classes(), {footprintAt(1, 0, 0, 10)}, {f});
    EXPECT_LT(map.indexCellCount(), 100u);
    const MapFootprint next = footprintAt(2, 5, 0, 10);
    const AddFrameStats stats = map.addFrame(next, whole(next, 1));
    EXPECT_EQ(stats.featuresExamined, 1);
}

namespace {

// A U open to the north (what a frame can see of the ground beyond a ridge, taken to the extreme): the
// 20 x 20 m square at (0, 0) less x -5..5, y -5..10.
std::vector<UtmPoint> uShape() {
    std::vector<UtmPoint> out;
    for (auto [x, y] : {std::pair{-10.0, 10.0},
                        {-5.0, 10.0},
                        {-5.0, -5.0},
                        {5.0, -5.0},
                        {5.0, 10.0},
                        {10.0, 10.0},
                        {10.0, -10.0},
                        {-10.0, -10.0}})
        out.push_back({kE0 + x, kN0 + y});
    return out;
}

// A square whose edges bow by bowM at their middles (inward for bowM > 0: not convex), 8 points an edge,
// clockwise as a frame's outline.
std::vector<UtmPoint> bowedSquare(double cx, double cy, double half, double bowM) {
    const std::vector<UtmPoint> corners = square(cx, cy, half);
    std::vector<UtmPoint> out;
    for (std::size_t i = 0; i < 4; ++i) {
        const UtmPoint &a = corners[i], &b = corners[(i + 1) % 4];
        const double dx = b.eastingM - a.eastingM, dy = b.northingM - a.northingM,
                     length = std::hypot(dx, dy);
        for (int k = 0; k < 8; ++k) {
            const double t = k / 8.0, bend = bowM * std::sin(M_PI * t);
            // Clockwise: the inside is to the right of a -> b.
            out.push_back(
                {a.eastingM + t * dx + bend * dy / length, a.northingM + t * dy - bend * dx / length});
        }
    }
    return out;
}

MapFootprint outlineFootprint(int id, double cx, double cy, std::vector<UtmPoint> outline) {
    MapFootprint f;
    f.frameId = id;
    f.gsdM = 0.1;
    f.centre = {kE0 + cx, kN0 + cy};
    f.outline = std::move(outline);
    return f;
}

// The part of polygon p with a*x + b*y <= c, by GEOS (what the test holds the map to).
OGRPolygon halfOf(const OGRPolygon& p, double a, double b, double c) {
    OGREnvelope e;
    p.getEnvelope(&e);
    const std::vector<UtmPoint> box = clipConvex({{e.MinX - 1, e.MaxY + 1},
                                                  {e.MaxX + 1, e.MaxY + 1},
                                                  {e.MaxX + 1, e.MinY - 1},
                                                  {e.MinX - 1, e.MinY - 1}},
                                                 a, b, c);
    if (box.size() < 3) return {};
    const OGRPolygon halfPlane = polygonOf(box);
    std::unique_ptr<OGRGeometry> part(p.Intersection(&halfPlane));
    const OGRMultiPolygon parts = polygonParts(part.get(), 0);
    return parts.IsEmpty() ? OGRPolygon() : *parts.getGeometryRef(0);
}

}  // namespace

TEST(SemanticMap, NonConvexFootprintKeepsTheGroundItSeesAndNoMore) {
    // The U (centre (0, 4)) and a square under it (centre (0, -6), x -6..6, y -12..0): the seam is y = -1.
    // The U's part nearer its centre is its two prongs above the seam, apart: a clip that bridged them
    // would take the gap between them (ground the U does not see) from the square.
    const MapFootprint u = outlineFootprint(0, 0, 4, uShape());
    const MapFootprint below = footprintAt(1, 0, -6, 6);
    for (bool uFirst : {true, false}) {
        SemanticMap map(UtmZone{14, true}, classes());
        if (uFirst) map.addFrame(u, whole(u, 1));
        map.addFrame(below, whole(below, 2));
        if (!uFirst) map.addFrame(u, whole(u, 1));
        // The U: 250 m2, less its 68 m2 under the square south of the seam. The square: 144 m2, less the
        // prongs' 2 x 1 x 1 m north of the seam.
        EXPECT_NEAR(areaOfClass(map, 1), 250 - 68, 1e-3) << uFirst;
        EXPECT_NEAR(areaOfClass(map, 2), 144 - 2, 1e-3) << uFirst;
        for (const auto& [id, f] : map.features()) EXPECT_TRUE(f.geometry.IsValid()) << id;
        // The notch's ground, which only the square sees, is the square's.
        const OGRPoint inNotch(kE0, kN0 - 0.5), northOfNotch(kE0, kN0 + 5);
        int notchClass = 0;
        for (const auto& [id, f] : map.features())
            if (f.geometry.Contains(&inNotch)) notchClass = f.classId;
        EXPECT_EQ(notchClass, 2) << uFirst;
        EXPECT_FALSE(unionOfAll(map)->Contains(&northOfNotch)) << uFirst;
    }
    // One class: one feature, the union of the two (a U-shaped field with a square below), without cracks.
    SemanticMap one(UtmZone{14, true}, classes());
    one.addFrame(u, whole(u, 1));
    one.addFrame(below, whole(below, 1));
    ASSERT_EQ(one.features().size(), 1u);
    const OGRMultiPolygon& field = one.features().begin()->second.geometry;
    ASSERT_EQ(field.getNumGeometries(), 1);
    EXPECT_EQ(field.getGeometryRef(0)->getNumInteriorRings(), 0);
    EXPECT_NEAR(field.get_Area(), 250 + 144 - 70, 1e-3);
}

TEST(SemanticMap, BowedFootprintsAreOwnedByTheNearestCentreWithoutGapsOrOverlaps) {
    // Frames over a terrain: outlines whose edges bow in (not convex) or out, overlapping; each frame sees
    // two classes split by a line of its own.
    struct Frame {
        MapFootprint footprint;
        double a, b, c;  // its first class where a*x + b*y <= c
        int first, second;
    };
    std::vector<Frame> frames;
    int id = 0;
    for (int row = 0; row < 2; ++row)
        for (int col = 0; col < 3; ++col) {
            const double cx = col * 15.0 + 0.9 * row, cy = row * 14.0, bowM = id % 2 ? -1.0 : 1.5 + 0.3 * id;
            Frame f{outlineFootprint(id, cx, cy, bowedSquare(cx, cy, 10, bowM)),
                    1,
                    0.4 * id,
                    0,
                    1 + id % 3,
                    1 + (id + 1) % 3};
            f.c = f.footprint.centre.eastingM + 0.4 * id * f.footprint.centre.northingM;
            frames.push_back(f);
            ++id;
        }
    ASSERT_FALSE(isConvex(frames[0].footprint.outline));
    SemanticMap map(UtmZone{14, true}, classes()), one(UtmZone{14, true}, classes());
    OGRMultiPolygon footprints;
    for (const Frame& f : frames) {
        const OGRPolygon footprint = f.footprint.polygon();
        footprints.addGeometry(&footprint);
        const AddFrameStats stats =
            map.addFrame(f.footprint, {FramePolygon{f.first, halfOf(footprint, f.a, f.b, f.c)},
                                       FramePolygon{f.second, halfOf(footprint, -f.a, -f.b, -f.c)}});
        EXPECT_EQ(stats.sliversDropped, 0) << f.footprint.frameId;  // a gap in the map
        one.addFrame(f.footprint, whole(f.footprint, 1));
    }
    std::unique_ptr<OGRGeometry> covered(footprints.UnionCascaded());
    const OGRMultiPolygon coveredParts = polygonParts(covered.get(), 0);
    double outlineM = 0;
    for (const OGRPolygon* part : coveredParts)
        for (const OGRLinearRing* ring : part) outlineM += ring->get_Length();
    const double snapM2 = outlineM * SemanticMap::kGridM * M_SQRT1_2;
    // No gap, no overlap: the features' areas add up to the ground the frames cover, and to their union.
    double sum = 0;
    for (const auto& [fid, f] : map.features()) {
        EXPECT_TRUE(f.geometry.IsValid()) << fid;
        sum += f.geometry.get_Area();
    }
    EXPECT_NEAR(sum, coveredParts.get_Area(), snapM2);
    EXPECT_NEAR(polygonParts(unionOfAll(map).get(), 0).get_Area(), sum, 1e-3);
    for (const auto& [i, f] : map.features())
        for (const auto& [k, g] : map.features())
            if (i < k && f.classId == g.classId)
                EXPECT_FALSE(f.geometry.Intersects(&g.geometry)) << i << " " << k;

    // Ownership: every ground point (but those within 5 cm of a line that decides it) has the class that
    // the frame seeing it with the nearest centre gives it.
    int checked = 0;
    for (double y = -12; y <= 26; y += 0.53)
        for (double x = -12; x <= 42; x += 0.61) {
            const OGRPoint p(kE0 + x, kN0 + y);
            const Frame* owner = nullptr;
            double nearestM = 1e9, runnerUpM = 1e9, edgeM = 1e9;
            for (const Frame& f : frames) {
                const OGRPolygon footprint = f.footprint.polygon();
                const OGRLineString border(*footprint.getExteriorRing());
                edgeM = std::min(edgeM, p.Distance(&border));
                if (!footprint.Contains(&p)) continue;
                const double d = std::hypot(p.getX() - f.footprint.centre.eastingM,
                                            p.getY() - f.footprint.centre.northingM);
                if (d < nearestM) {
                    runnerUpM = nearestM, nearestM = d, owner = &f;
                } else {
                    runnerUpM = std::min(runnerUpM, d);
                }
            }
            if (!owner || edgeM < 0.05 || runnerUpM - nearestM < 0.1) continue;
            const double side = owner->a * p.getX() + owner->b * p.getY() - owner->c;
            if (std::abs(side) / std::hypot(owner->a, owner->b) < 0.05) continue;
            const int expected = side <= 0 ? owner->first : owner->second;
            int got = 0;
            for (const auto& [fid, f] : map.features())
                if (f.geometry.Contains(&p)) got = f.classId;
            EXPECT_EQ(got, expected) << x << ", " << y;
            ++checked;
        }
    EXPECT_GT(checked, 2000);

    // One class everywhere: the seams merge into one feature without cracks.
    ASSERT_EQ(one.features().size(), 1u);
    const OGRMultiPolygon& field = one.features().begin()->second.geometry;
    ASSERT_EQ(field.getNumGeometries(), coveredParts.getNumGeometries());
    EXPECT_EQ(field.getGeometryRef(0)->getNumInteriorRings(),
              coveredParts.getGeometryRef(0)->getNumInteriorRings());
    EXPECT_NEAR(field.get_Area(), coveredParts.get_Area(), snapM2);
    EXPECT_NEAR(field.getGeometryRef(0)->getExteriorRing()->get_Length(),
                coveredParts.getGeometryRef(0)->getExteriorRing()->get_Length(), 0.01);
}

TEST(SemanticMap, HalfPlaneClipOfANonConvexRingKeepsItsPiecesApart) {
    // The U cut at y = 0, its prongs kept: two squares of 5 x 10 m, not one polygon bridging the gap.
    const GridOverlay grid(SemanticMap::kGridM);
    const OGRMultiPolygon prongs = clipToHalfPlane(uShape(), 0, -1, -kN0, grid);
    ASSERT_EQ(prongs.getNumGeometries(), 2);
    EXPECT_TRUE(prongs.IsValid());
    EXPECT_NEAR(prongs.get_Area(), 2 * 5 * 10, 1e-6);
    // A convex ring: clipConvex's points exactly.
    const std::vector<UtmPoint> box = square(0, 0, 10);
    const OGRMultiPolygon half = clipToHalfPlane(box, 1, 0, kE0 + 2, grid);
    ASSERT_EQ(half.getNumGeometries(), 1);
    const OGRLinearRing* ring = half.getGeometryRef(0)->getExteriorRing();
    const std::vector<UtmPoint> exact = clipConvex(box, 1, 0, kE0 + 2);
    ASSERT_EQ(ring->getNumPoints(), static_cast<int>(exact.size()) + 1);
    for (std::size_t i = 0; i < exact.size(); ++i) {
        EXPECT_EQ(ring->getX(static_cast<int>(i)), exact[i].eastingM);
        EXPECT_EQ(ring->getY(static_cast<int>(i)), exact[i].northingM);
    }
    EXPECT_TRUE(clipToHalfPlane(uShape(), 0, 1, kN0 - 20, grid).IsEmpty());
    EXPECT_TRUE(isConvex(box));
    EXPECT_FALSE(isConvex(uShape()));
}

TEST(SemanticMap, AFootprintThatCrossesItselfIsAnErrorNamingTheFrame) {
    // A bow tie.
    MapFootprint tie = footprintAt(4, 0, 0, 10);
    std::swap(tie.outline[1], tie.outline[2]);
    SemanticMap map(UtmZone{14, true}, classes());
    try {
        map.addFrame(tie, {});
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("frame 4: its ground footprint crosses itself"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_TRUE(map.footprints().empty());
}

namespace {

// 3 x 3 overlapping frames of one kind of outline, in one of three orders.
std::vector<MapFootprint> gridOfFrames(int layout) {
    const int kind = layout % 3, order = layout / 3 % 3;
    std::vector<MapFootprint> frames;
    int id = 0;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) {
            const double cx = col * (14.0 + 0.137 * layout) + 0.9 * row + 0.0731 * layout,
                         cy = row * (13.0 + 0.093 * layout);
            // Flat ground (a rotated quadrilateral), or a terrain's curved edges: bowed out (convex) or in.
            std::vector<UtmPoint> outline = kind == 0   ? square(cx, cy, 10, 3.0 * id + layout)
                                            : kind == 1 ? bowedSquare(cx, cy, 10, -(0.3 + 0.05 * id))
                                                        : bowedSquare(cx, cy, 10, 0.2 + 0.04 * id);
            frames.push_back(outlineFootprint(id, cx, cy, std::move(outline)));
            ++id;
        }
    if (order == 1) std::reverse(frames.begin(), frames.end());
    if (order == 2) {
        std::vector<MapFootprint> shuffled;
        for (int i : {4, 0, 8, 2, 6, 1, 7, 3, 5}) shuffled.push_back(frames[i]);
        frames = std::move(shuffled);
    }
    return frames;
}

// What the map is held to: g on the grid with notches narrower than 2 gapM closed (where two inward-bowed
// outlines meet at a small angle).
OGRMultiPolygon closedOver(const OGRGeometry& g, double gapM) {
    const GridOverlay grid(SemanticMap::kGridM);
    return grid.unionClosingGaps(g, gapM);
}

// Parts, holes and outline length of a feature against what it should be: a crack (a zero-width inlet)
// adds twice its length to the outline, a thin hole adds a ring.
void expectShape(const OGRMultiPolygon& got, const OGRMultiPolygon& expected, const std::string& what) {
    ASSERT_EQ(got.getNumGeometries(), expected.getNumGeometries()) << what;
    double gotM = 0, expectedM = 0;
    int gotHoles = 0, expectedHoles = 0;
    for (const OGRPolygon* p : got)
        gotM += p->getExteriorRing()->get_Length(), gotHoles += p->getNumInteriorRings();
    for (const OGRPolygon* p : expected)
        expectedM += p->getExteriorRing()->get_Length(), expectedHoles += p->getNumInteriorRings();
    EXPECT_EQ(gotHoles, expectedHoles) << what;
    EXPECT_NEAR(gotM, expectedM, 0.01) << what;
    EXPECT_TRUE(got.IsValid()) << what;
}

// The narrowest a ring comes to itself away from a corner: the least distance from a vertex to a segment
// more than 10 cm along the ring from it. A crack (the ring running into the ground and back out along
// the same line) comes within a fraction of a millimetre; a corner's sides, however sharp, do not.
double narrowestM(const OGRLinearRing& ring) {
    const int n = ring.getNumPoints() - 1;
    std::vector<double> along(n + 1, 0);
    for (int i = 0; i < n; ++i)
        along[i + 1] =
            along[i] + std::hypot(ring.getX(i + 1) - ring.getX(i), ring.getY(i + 1) - ring.getY(i));
    const double perimeterM = along[n], awayM = 0.1;
    auto apartM = [&](int i, int k) {
        const double d = std::abs(along[i] - along[k]);
        return std::min(d, perimeterM - d);
    };
    double narrowest = 1e9;
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < n; ++k) {
            if (apartM(i, k) < awayM || apartM(i, k + 1) < awayM) continue;
            const double ax = ring.getX(k), ay = ring.getY(k), dx = ring.getX(k + 1) - ax,
                         dy = ring.getY(k + 1) - ay;
            const double t = std::clamp(
                ((ring.getX(i) - ax) * dx + (ring.getY(i) - ay) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
            narrowest =
                std::min(narrowest, std::hypot(ring.getX(i) - ax - t * dx, ring.getY(i) - ay - t * dy));
        }
    return narrowest;
}

}  // namespace

TEST(SemanticMap, SeamsLeaveNoCracksInAnyLayout) {
    // Separate overlays (an earlier feature cut by the new cell, the new polygons clipped to it) each round
    // the crossings they make to the grid their own way, so the two sides of a seam can lie up to a grid
    // step apart; the union has to close that, or the map keeps a crack (a zero-width inlet, 2.9 m long in
    // one of these layouts) or a thin hole through uniform ground. Every layout, every order: one class is
    // one feature, the footprints' union; two classes split by an edge crossing the seams are the union's
    // parts either side of it.
    const double gapM = SemanticMap::kSeamGapGridSteps * SemanticMap::kGridM;
    int layouts = 0;
    for (int layout = 0; layout < 45; ++layout) {
        const std::string name = "layout " + std::to_string(layout);
        const std::vector<MapFootprint> frames = gridOfFrames(layout);
        // The class edge, at a slant across the flight: grass west of it, road east.
        const double a = 1, b = 0.35, c = kE0 + 19 + 0.21 * layout + b * (kN0 + 13);
        SemanticMap one(UtmZone{14, true}, classes()), two(UtmZone{14, true}, classes());
        OGRMultiPolygon footprints;
        for (const MapFootprint& f : frames) {
            const OGRPolygon footprint = f.polygon();
            footprints.addGeometry(&footprint);
            one.addFrame(f, whole(f, 1));
            two.addFrame(f, {FramePolygon{1, halfOf(footprint, a, b, c)},
                             FramePolygon{2, halfOf(footprint, -a, -b, -c)}});
        }
        std::unique_ptr<OGRGeometry> covered(footprints.UnionCascaded());
        const OGRMultiPolygon truth = polygonParts(covered.get(), 0);
        double outlineM = 0;
        for (const OGRLinearRing* ring : truth.getGeometryRef(0)) outlineM += ring->get_Length();
        // The outline's vertices move onto the map grid: at most half a diagonal step each way.
        const double snapM2 = outlineM * SemanticMap::kGridM * M_SQRT1_2;

        ASSERT_EQ(one.features().size(), 1u) << name;
        const OGRMultiPolygon& field = one.features().begin()->second.geometry;
        expectShape(field, closedOver(truth, gapM), name);
        for (const OGRLinearRing* ring : field.getGeometryRef(0))
            EXPECT_GT(narrowestM(*ring), 2 * gapM) << name;
        EXPECT_NEAR(field.get_Area(), truth.get_Area(), snapM2) << name;

        // Two classes: together the footprints' union, no gap between them; each the union's part on its
        // side of the edge, but for slivers that went to the other class where the edge runs near a seam.
        OGRMultiPolygon all;
        for (const auto& [id, f] : two.features())
            for (const OGRPolygon* p : f.geometry) all.addGeometry(p);
        // (Features of different classes are cut apart by separate overlays too: up to a grid step between
        // them is allowed here, as the same-class union closes it.)
        expectShape(closedOver(all, gapM), closedOver(truth, gapM), name + " both classes");
        for (int classId : {1, 2}) {
            const double sign = classId == 1 ? 1 : -1;
            const OGRPolygon halfPlane = halfOf(polygonOf(square(30, 13, 200)), sign * a, sign * b, sign * c);
            std::unique_ptr<OGRGeometry> side(covered->Intersection(&halfPlane));
            const OGRMultiPolygon sideParts = polygonParts(side.get(), 0.01);  // smaller: slivers
            int features = 0, holes = 0, expectedHoles = 0;
            double areaM2 = 0;
            for (const OGRPolygon* p : sideParts) expectedHoles += p->getNumInteriorRings();
            const std::string what = name + " class " + std::to_string(classId);
            for (const auto& [id, f] : two.features()) {
                if (f.classId != classId) continue;
                features += f.geometry.getNumGeometries();
                for (const OGRPolygon* p : f.geometry) {
                    holes += p->getNumInteriorRings();
                    areaM2 += p->get_Area();
                    for (const OGRLinearRing* ring : p) EXPECT_GT(narrowestM(*ring), 2 * gapM) << what;
                }
            }
            EXPECT_EQ(features, sideParts.getNumGeometries()) << what;
            EXPECT_EQ(holes, expectedHoles) << what;
            EXPECT_NEAR(areaM2, sideParts.get_Area(), 0.5) << what;
        }
        ++layouts;
    }
    EXPECT_EQ(layouts, 45);
}
