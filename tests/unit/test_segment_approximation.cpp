// Polygon approximation (the paper's Algorithm 1 done right, and Douglas-Peucker) and its topology
// guarantees: no gaps or overlaps between neighbours, valid polygons, islands staying where they are.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <random>

#include "bench/syntheticlabels.h"
#include "labelart.h"
#include "segment/boundaryapproximation.h"
#include "segment/douglaspeucker.h"
#include "segment/polygonstats.h"
#include "segment/polygonvalidation.h"
#include "segment/thicknessapproximation.h"

using namespace spectramap;
using namespace spectramap::test;

namespace {

Ring canonical(Ring r) {
    canonicalizeRing(r);
    return r;
}

// Every dropped vertex lies within the tolerance of the segment that replaced it.
void expectWithinTolerance(const std::vector<GridPoint>& p, const std::vector<std::size_t>& kept,
                           double tol) {
    ASSERT_FALSE(kept.empty());
    EXPECT_EQ(kept.front(), 0u);
    EXPECT_EQ(kept.back(), p.size() - 1);
    for (std::size_t i = 0; i + 1 < kept.size(); ++i) {
        ASSERT_LT(kept[i], kept[i + 1]);
        for (std::size_t k = kept[i] + 1; k < kept[i + 1]; ++k)
            EXPECT_LE(segmentDistanceSquared(p[k], p[kept[i]], p[kept[i + 1]]), tol * tol + 1e-9);
    }
}

// All lattice points along a closed polygon (the paper's contours hold every boundary pixel).
std::vector<GridPoint> densify(const std::vector<GridPoint>& corners, bool close) {
    std::vector<GridPoint> out;
    const std::size_t n = corners.size();
    for (std::size_t i = 0; i + (close ? 0 : 1) < n; ++i) {
        GridPoint a = corners[i];
        const GridPoint b = corners[(i + 1) % n];
        while (!(a == b)) {
            out.push_back(a);
            a.x += (b.x > a.x) - (b.x < a.x);
            a.y += (b.y > a.y) - (b.y < a.y);
        }
    }
    out.push_back(close ? corners.front() : corners.back());
    return out;
}

void expectValidCoverage(const RegionMap& map, const std::vector<Region>& polygons, const std::string& what) {
    const CoverageCheck check = checkCoverage(polygons, map.width, map.height);
    for (int id : check.invalidRegions)
        ADD_FAILURE() << what << ": invalid polygon " << polygonWkt(polygons[id].polygon);
    EXPECT_NEAR(check.overlapAreaPx(), 0.0, 1e-6) << what;
    EXPECT_NEAR(check.gapAreaPx(), 0.0, 1e-6) << what;
}

}  // namespace

TEST(ThicknessApproximation, RectangleKeepsItsFourCorners) {
    const Ring rect{{3, 2}, {43, 2}, {43, 22}, {3, 22}};
    for (double tol : {0.8, 2.0, 5.0}) {
        EXPECT_EQ(canonical(approximateThicknessRing(rect, tol)), canonical(rect)) << tol;
        EXPECT_EQ(canonical(approximateDouglasPeuckerRing(rect, tol)), canonical(rect)) << tol;
    }
    // With every boundary point present (as OpenCV contours have them), and starting mid-side.
    std::vector<GridPoint> dense = densify(rect, true);
    dense.pop_back();
    std::rotate(dense.begin(), dense.begin() + 17, dense.end());
    EXPECT_EQ(canonical(approximateThicknessRing(dense, 2.0)), canonical(rect));
    EXPECT_EQ(canonical(approximateDouglasPeuckerRing(dense, 2.0)), canonical(rect));
}

TEST(ThicknessApproximation, DominantPointIsTheCornerNotAPointPastIt) {
    const std::vector<GridPoint> l = densify({{0, 0}, {30, 0}, {30, 25}}, false);
    const auto out = approximateThicknessOpen(l, 3.0);
    EXPECT_EQ(out, (std::vector<GridPoint>{{0, 0}, {30, 0}, {30, 25}}));
}

TEST(ThicknessApproximation, ToleranceIsAPlainDistanceInPixels) {
    const std::vector<GridPoint> bump{{0, 0}, {5, 1}, {10, 0}};  // (5, 1) lies 1 px from the chord
    EXPECT_EQ(approximateThicknessOpen(bump, 0.99).size(), 3u);
    EXPECT_EQ(approximateThicknessOpen(bump, 1.0).size(), 2u);
    EXPECT_EQ(approximateDouglasPeuckerOpen(bump, 0.99).size(), 3u);
    EXPECT_EQ(approximateDouglasPeuckerOpen(bump, 1.0).size(), 2u);
    // Not scaled by the segment's length (the paper's code): a long chord with the same offset behaves alike.
    const std::vector<GridPoint> longBump{{0, 0}, {500, 1}, {1000, 0}};
    EXPECT_EQ(approximateThicknessOpen(longBump, 0.99).size(), 3u);
    EXPECT_EQ(approximateThicknessOpen(longBump, 1.0).size(), 2u);
}

TEST(ThicknessApproximation, ClosedRingsWrapAroundWithoutDroppingTheTail) {
    // A corner just before the start point: a sweep that stops at the last point (the paper's code) drops it.
    const Ring ring{{0, 0}, {20, 0}, {20, 10}, {6, 10}, {6, 14}, {0, 14}};
    for (double tol : {1.0, 2.0, 3.0}) {
        const Ring out = approximateThicknessRing(ring, tol);
        const double h = hausdorffDistance(GridPolygon{{ring}}, GridPolygon{{out}});
        EXPECT_LE(h, tol + 1e-9) << tol;
    }
    // Densified disc: every vertex of the original lies within the tolerance of the result.
    cv::Mat labels(60, 60, CV_16UC1, cv::Scalar(0));
    cv::circle(labels, {30, 30}, 22, cv::Scalar(1), cv::FILLED);
    const RegionMap map = regionsOf(labels);
    const Ring disc = map.polygon(map.regionAt(30, 30)).rings[0];
    for (double tol : {1.0, 2.0, 4.0}) {
        const Ring out = approximateThicknessRing(disc, tol);
        EXPECT_GE(out.size(), 3u);
        EXPECT_LT(out.size(), disc.size());
        EXPECT_LE(hausdorffDistance(GridPolygon{{disc}}, GridPolygon{{out}}), tol + 1e-9);
        EXPECT_TRUE(isValidPolygon(GridPolygon{{out}}));
    }
    // A one-pixel square never collapses below a triangle.
    EXPECT_GE(approximateThicknessRing({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 10.0).size(), 3u);
    EXPECT_GE(approximateDouglasPeuckerRing({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 10.0).size(), 3u);
}

TEST(ThicknessApproximation, HullBasedSweepMatchesThePlainScan) {
    std::mt19937 rng(5);
    int compared = 0;
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const RegionMap map = regionsOf(blobbyLabels(70, 60, 3, seed));
        for (const auto& arc : map.graph.arcs) {
            const auto& p = arc.points;
            for (double tol : {0.5, 1.0, 1.5, 2.0, 3.5, 8.0}) {
                const auto fast = thicknessDominantPoints(p.data(), p.size(), tol);
                const auto slow = thicknessDominantPointsNaive(p.data(), p.size(), tol);
                ASSERT_EQ(fast, slow) << "tolerance " << tol;
                expectWithinTolerance(p, fast, tol);
                ++compared;
            }
        }
    }
    // Dense digital curves (long windows, collinear runs).
    for (int k = 0; k < 20; ++k) {
        std::vector<GridPoint> corners{{0, 0}};
        for (int i = 0; i < 12; ++i)
            corners.push_back({corners.back().x + 1 + static_cast<int>(rng() % 9),
                               corners.back().y + static_cast<int>(rng() % 7) - 1});
        std::vector<GridPoint> curve;
        for (std::size_t i = 0; i + 1 < corners.size(); ++i) {
            // Lattice staircase between consecutive corners: x first, then y.
            GridPoint a = corners[i];
            const GridPoint b = corners[i + 1];
            while (a.x != b.x) {
                curve.push_back(a);
                ++a.x;
            }
            while (a.y != b.y) {
                curve.push_back(a);
                a.y += b.y > a.y ? 1 : -1;
            }
        }
        curve.push_back(corners.back());
        for (double tol : {0.7, 1.0, 2.5, 6.0}) {
            ASSERT_EQ(thicknessDominantPoints(curve.data(), curve.size(), tol),
                      thicknessDominantPointsNaive(curve.data(), curve.size(), tol));
            ++compared;
        }
    }
    EXPECT_GT(compared, 1000);
}

TEST(PolygonApproximation, DouglasPeuckerKeepsEveryVertexWithinTheTolerance) {
    const RegionMap map = regionsOf(blobbyLabels(80, 60, 3, 9));
    for (const auto& arc : map.graph.arcs)
        for (double tol : {0.5, 1.0, 3.0}) {
            const auto kept = douglasPeuckerIndices(arc.points.data(), arc.points.size(), tol);
            expectWithinTolerance(arc.points, kept, tol);
        }
}

TEST(PolygonApproximation, NoGapsOrOverlapsAfterApproximation) {
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const cv::Mat labels = seed % 2 ? blobbyLabels(60, 45, 4, seed) : randomLabels(30, 24, 2, seed);
        const RegionMap map = regionsOf(labels);
        const std::vector<Region> exact = map.toRegions();
        for (ApproximationMethod method :
             {ApproximationMethod::Thickness, ApproximationMethod::DouglasPeucker})
            for (double tol : {1.0, 2.0, 4.0, 10.0}) {
                ApproximationOptions options;
                options.method = method;
                options.tolerancePx = tol;
                ApproximatedBoundaries details;
                const std::vector<Region> polygons = approximateRegions(map, options, &details);
                const std::string what = "seed " + std::to_string(seed) + " tol " + std::to_string(tol) +
                                         (method == ApproximationMethod::Thickness ? " thickness" : " dp");
                expectValidCoverage(map, polygons, what);
                // The approximation never moves the boundary farther than the tolerance.
                const ApproximationReport report = compareApproximation(exact, polygons);
                EXPECT_LE(report.maxHausdorffPx, tol + 1e-6) << what;
                EXPECT_LE(report.verticesAfter, report.verticesBefore) << what;
                EXPECT_TRUE(findTopologyConflicts(map.graph, details.arcs).empty()) << what;
            }
    }
}

TEST(PolygonApproximation, GeneratedFrameStaysAValidCoverageAndGeosAgrees) {
    SyntheticLabelOptions frame;
    frame.width = 320;
    frame.height = 240;
    frame.featureSizePx = 50;
    frame.islandCount = 150;
    frame.speckleCount = 150;
    const RegionMap map = regionsOf(generateSyntheticLabels(frame));
    int refined = 0;
    for (ApproximationMethod method : {ApproximationMethod::Thickness, ApproximationMethod::DouglasPeucker})
        for (double tol : {2.0, 6.0}) {
            ApproximationOptions options;
            options.method = method;
            options.tolerancePx = tol;
            options.validateWithGeos = true;
            ApproximatedBoundaries details;
            const std::vector<Region> polygons = approximateRegions(map, options, &details);
            EXPECT_EQ(details.geosRejected, 0);
            refined += details.arcsRefined;
            expectValidCoverage(map, polygons, "generated frame tol " + std::to_string(tol));
        }
    EXPECT_GT(refined, 0);  // the checks had conflicts to resolve
}

TEST(TopologyPreservation, IslandInsideABumpDoesNotJumpToTheOtherSide) {
    // The 1|2 boundary bulges down round x = 10..30; a one-pixel 3 sits inside the bulge. Cutting the bulge
    // (tolerance 5 px) would move the island into region 2: the arc is refined instead.
    cv::Mat labels(20, 40, CV_16UC1, cv::Scalar(2));
    labels(cv::Rect(0, 0, 40, 10)).setTo(1);
    labels(cv::Rect(10, 10, 21, 3)).setTo(1);
    labels.at<std::uint16_t>(11, 20) = 3;
    const RegionMap map = regionsOf(labels);
    ASSERT_EQ(map.regionCount(), 3);
    // The straight chord across the bulge is flagged.
    ArcPoints straight;
    int bulge = -1;
    for (std::size_t a = 0; a < map.graph.arcs.size(); ++a) {
        const auto& p = map.graph.arcs[a].points;
        if (p.size() == 6) {
            bulge = static_cast<int>(a);
            straight.push_back({p.front(), p.back()});
        } else {
            straight.push_back(p);
        }
    }
    ASSERT_GE(bulge, 0);
    EXPECT_EQ(findTopologyConflicts(map.graph, straight), std::vector<int>{bulge});
    for (ApproximationMethod method : {ApproximationMethod::Thickness, ApproximationMethod::DouglasPeucker}) {
        ApproximationOptions options;
        options.method = method;
        options.tolerancePx = 5.0;
        ApproximatedBoundaries details;
        const std::vector<Region> polygons = approximateRegions(map, options, &details);
        EXPECT_GT(details.arcsRefined, 0);
        expectValidCoverage(map, polygons, "bulge");
        // The island is still a hole of the region round it (coverage above: and nowhere else).
        EXPECT_EQ(polygons[map.regionAt(0, 0)].polygon.rings.size(), 2u);
    }
}

TEST(TopologyPreservation, ThinBandBetweenTwoRegionsDoesNotCollapse) {
    // A one-pixel diagonal band of 3 between 1 and 2: its two sides would cross or coincide when cut hard.
    cv::Mat labels(30, 30, CV_16UC1, cv::Scalar(1));
    for (int y = 0; y < 30; ++y)
        for (int x = 0; x < 30; ++x) {
            if (x + y / 2 > 20) labels.at<std::uint16_t>(y, x) = 2;
            if (x + y / 2 == 20 || x + y / 2 == 21) labels.at<std::uint16_t>(y, x) = 3;
        }
    const RegionMap map = regionsOf(labels);
    for (double tol : {1.0, 3.0, 12.0}) {
        ApproximationOptions options;
        options.tolerancePx = tol;
        const std::vector<Region> polygons = approximateRegions(map, options);
        expectValidCoverage(map, polygons, "band tol " + std::to_string(tol));
        for (const Region& r : polygons) EXPECT_GT(polygonArea2(r.polygon), 0);
    }
}

TEST(PolygonApproximation, SharedBoundariesAreIdenticalOnBothSides) {
    const RegionMap map = regionsOf(blobbyLabels(50, 40, 3, 4));
    ApproximationOptions options;
    options.tolerancePx = 2.0;
    ApproximatedBoundaries details;
    approximateRegions(map, options, &details);
    // Each arc's approximated geometry is used forwards by one region and backwards by the other.
    std::vector<int> uses(map.graph.arcs.size(), 0);
    for (const auto& rings : map.graph.regionRings)
        for (const auto& ring : rings)
            for (const ArcUse& use : ring.arcs) uses[use.arc] += use.reversed ? 10 : 1;
    for (std::size_t a = 0; a < uses.size(); ++a) {
        const auto& arc = map.graph.arcs[a];
        const int expected = (arc.leftRegion >= 0 ? 1 : 0) + (arc.rightRegion >= 0 ? 10 : 0);
        EXPECT_EQ(uses[a], expected);
        EXPECT_EQ(details.arcs[a].front(), arc.points.front());
        EXPECT_EQ(details.arcs[a].back(), arc.points.back());
    }
}

TEST(PolygonApproximation, ReportCountsVerticesAreaAndHausdorff) {
    cv::Mat labels(50, 50, CV_16UC1, cv::Scalar(0));
    cv::circle(labels, {25, 25}, 18, cv::Scalar(1), cv::FILLED);
    const RegionMap map = regionsOf(labels);
    ApproximationOptions options;
    options.tolerancePx = 1.5;
    const std::vector<Region> exact = map.toRegions();
    const std::vector<Region> approx = approximateRegions(map, options);
    const ApproximationReport report = compareApproximation(exact, approx);
    ASSERT_EQ(report.polygons.size(), 2u);
    const int disc = map.regionAt(25, 25);
    const PolygonStats& s = report.polygons[disc];
    EXPECT_EQ(s.verticesBefore, exact[disc].polygon.vertexCount());
    EXPECT_LT(s.verticesAfter, s.verticesBefore / 2);
    EXPECT_DOUBLE_EQ(s.areaBeforePx, static_cast<double>(map.regions[disc].pixelArea));
    EXPECT_NEAR(s.areaAfterPx, s.areaBeforePx, 0.05 * s.areaBeforePx);
    EXPECT_GT(s.hausdorffPx, 0.5);
    EXPECT_LE(s.hausdorffPx, 1.5 + 1e-9);
    // The background's hole is the disc's outline: the same changes, mirrored.
    const int bg = 1 - disc;
    EXPECT_NEAR(report.polygons[bg].areaAfterPx - report.polygons[bg].areaBeforePx,
                -(s.areaAfterPx - s.areaBeforePx), 1e-9);
    EXPECT_NEAR(report.areaChangePx, 2 * std::abs(s.areaAfterPx - s.areaBeforePx), 1e-9);
    EXPECT_EQ(report.verticesBefore, exact[0].polygon.vertexCount() + exact[1].polygon.vertexCount());
}

TEST(PolygonApproximation, GridHausdorffMatchesBruteForce) {
    const RegionMap map = regionsOf(blobbyLabels(40, 30, 3, 2));
    ApproximationOptions options;
    options.tolerancePx = 3.0;
    const std::vector<Region> exact = map.toRegions();
    const std::vector<Region> approx = approximateRegions(map, options);
    for (std::size_t i = 0; i < exact.size(); ++i)
        EXPECT_DOUBLE_EQ(hausdorffDistance(exact[i].polygon, approx[i].polygon),
                         hausdorffDistanceNaive(exact[i].polygon, approx[i].polygon));
}
