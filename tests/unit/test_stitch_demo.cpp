// The stitched map of demo flights of 6, 12 and 24 frames against the user's report (thin lines through
// uniform grass along cell boundaries, strips like "bare soil 60.5 m x 2.5 cm" that are not on the ground):
// no part narrower than a GSD, no crack inside a feature, no two same-class features along one boundary,
// and per class as many features as the truth has connected regions inside the footprints.
#include <gtest/gtest.h>

#include <ogr_api.h>
#include <ogr_geometry.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "demo/demoflight.h"
#include "demo/materialmodels.h"
#include "pipeline/flightprocessor.h"
#include "plugin/pluginregistry.h"
#include "testdata.h"

using namespace spectramap;

namespace {

using GeometryPtr = std::unique_ptr<OGRGeometry>;

constexpr double kMinAreaM2 = 0.1;  // the report's --min-area-m2
// Regions under this are not counted on either side: the footprint edge cuts truth regions into crumbs of
// any size, and the map keeps what passes the 0.1 m^2 area filter.
constexpr double kCountAreaM2 = 1.0;

double lengthOf(const OGRGeometry* g) {
    return g ? OGR_G_Length(OGRGeometry::ToHandle(const_cast<OGRGeometry*>(g))) : 0.0;
}

double perimeterOf(const OGRGeometry& g) {
    GeometryPtr boundary(g.Boundary());
    return lengthOf(boundary.get());
}

struct MapFigures {
    int features = 0;
    int slivers = 0;  // polygon parts whose 2 area / perimeter (a strip's width) is under one GSD
    int cracks = 0;   // features with more than a GSD of cracks (gaps under 2 mm inside them)
    int seams = 0;    // same-class feature pairs that share more than a GSD of boundary
    std::map<int, int> countedPerClass;  // features of at least kCountAreaM2
    std::string worst;                   // the thinnest part, for the failure message
};

MapFigures measure(const SemanticMap& map, double gsdM) {
    MapFigures m;
    m.features = static_cast<int>(map.features().size());
    double thinnest = 1e9;
    for (const auto& [id, f] : map.features()) {
        if (f.areaM2 >= kCountAreaM2) ++m.countedPerClass[f.classId];
        for (const OGRPolygon* part : f.geometry) {
            const double widthM = 2 * part->get_Area() / perimeterOf(*part);
            if (widthM < gsdM) ++m.slivers;
            if (widthM < thinnest) {
                OGREnvelope e;
                part->getEnvelope(&e);
                char text[160];
                std::snprintf(text, sizeof text, "%s %.3f m x %.3f m, 2A/P %.4f m", f.className.c_str(),
                              e.MaxX - e.MinX, e.MaxY - e.MinY, widthM);
                thinnest = widthM, m.worst = text;
            }
        }
        // A crack (an inlet or a hole of near-zero width, drawn as a line through uniform ground) adds twice
        // its length to the outline; a closing by 2 mm takes it out again and leaves the rest as it was.
        GeometryPtr grown(f.geometry.Buffer(0.002, 8));
        GeometryPtr closed(grown->Buffer(-0.002, 8));
        const double crackM = (perimeterOf(f.geometry) - perimeterOf(*closed)) / 2;
        if (crackM > gsdM) {
            ++m.cracks;
            std::printf("  crack in %s: %.3f m\n", f.className.c_str(), crackM);
        }
    }
    for (auto a = map.features().begin(); a != map.features().end(); ++a)
        for (auto b = std::next(a); b != map.features().end(); ++b) {
            if (a->second.classId != b->second.classId) continue;
            if (a->second.geometry.Distance(&b->second.geometry) > 0.002) continue;
            GeometryPtr nearB(b->second.geometry.Buffer(0.002, 2));
            GeometryPtr boundaryA(a->second.geometry.Boundary());
            GeometryPtr shared(boundaryA->Intersection(nearB.get()));
            if (lengthOf(shared.get()) > gsdM) ++m.seams;
        }
    return m;
}

// Connected regions (8-neighbours, as the map merges features that touch at a corner) of each class of the
// truth raster inside the union of the footprints, those of at least kCountAreaM2.
std::map<int, int> truthRegions(const LabelRaster& truth, const SemanticMap& map) {
    const auto& t = truth.geo.geoTransform;
    const double originE = t[0];  // truth and map are both in EPSG:32614
    cv::Mat inside(truth.height, truth.width, CV_8U, cv::Scalar(0));
    constexpr int kShift = 8;  // sub-cell corners
    for (const MapFootprint& fp : map.footprints()) {
        std::vector<cv::Point> corners;
        for (const UtmPoint& p : fp.outline)
            corners.emplace_back(static_cast<int>(std::lround((p.eastingM - originE) / t[1] * (1 << kShift) -
                                                              0.5 * (1 << kShift))),
                                 static_cast<int>(std::lround((p.northingM - t[3]) / t[5] * (1 << kShift) -
                                                              0.5 * (1 << kShift))));
        cv::fillConvexPoly(inside, corners, cv::Scalar(255), cv::LINE_8, kShift);
    }
    std::map<int, int> counts;
    const double cellM2 = std::abs(t[1] * t[5]);
    for (int c = 1; c <= kDemoMaterialCount; ++c) {
        cv::Mat mask(truth.height, truth.width, CV_8U, cv::Scalar(0));
        for (int y = 0; y < truth.height; ++y)
            for (int x = 0; x < truth.width; ++x)
                if (truth.at(x, y) == c && inside.at<std::uint8_t>(y, x)) mask.at<std::uint8_t>(y, x) = 255;
        cv::Mat labels, stats, centroids;
        const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
        for (int i = 1; i < n; ++i)
            if (stats.at<int>(i, cv::CC_STAT_AREA) * cellM2 >= kCountAreaM2) ++counts[c];
    }
    return counts;
}

class StitchedDemo : public ::testing::TestWithParam<int> {};

}  // namespace

TEST_P(StitchedDemo, NoSliversNoSeamsOneFeaturePerTruthRegion) {
    test::TempDir dir;
    DemoFlightOptions demo;
    demo.frames = GetParam();
    demo.widthPx = demo.heightPx = 200;  // the smallest that shows it: 100 px frames do not resolve the rows
    const DemoFlightResult flight = generateDemoFlight(demo, dir / "demo");
    const PluginRegistry registry;
    PipelineOptions options;
    options.segment.minAreaM2 = kMinAreaM2;
    const ProcessResult result = processFlight(flight.flight, flight.library, registry, options);
    ASSERT_EQ(result.failedFrames(), 0);
    const double gsdM = result.map.footprints().front().gsdM;

    const MapFigures m = measure(result.map, gsdM);
    const std::map<int, int> truth = truthRegions(readLabelRaster(flight.truthFile), result.map);
    std::printf("%d frames: %d features, %d slivers, %d cracks, %d seams; thinnest: %s\n", demo.frames,
                m.features, m.slivers, m.cracks, m.seams, m.worst.c_str());
    // One class may be one region off: at 200 px (GSD 12.6 cm) the 0.4 m soil strip along the crop field's
    // west edge is 3 pixels of mixtures to the classifier, which finds under one pixel of soil in it (a
    // matter of resolution: 400 px frames map all 12 soil regions). Before the fix (12 frames): 7 slivers,
    // cracks in grass, water and concrete, 3 seams, soil 16 (strips along the road, gaps between crop rows
    // cut at a seam), wood pile 3 (strips along the field), crop 11.
    int classesOff = 0;
    for (int c = 1; c <= kDemoMaterialCount; ++c) {
        const auto counted = m.countedPerClass.find(c);
        const auto expected = truth.find(c);
        const int mapCount = counted == m.countedPerClass.end() ? 0 : counted->second;
        const int truthCount = expected == truth.end() ? 0 : expected->second;
        std::printf("  %-10s map %3d truth %3d\n", demoMaterial(c).name.c_str(), mapCount, truthCount);
        EXPECT_LE(std::abs(mapCount - truthCount), 1) << demoMaterial(c).name;
        classesOff += mapCount != truthCount;
    }
    EXPECT_LE(classesOff, 1);
    EXPECT_EQ(m.slivers, 0) << m.worst;
    EXPECT_EQ(m.cracks, 0);
    EXPECT_EQ(m.seams, 0);
}

INSTANTIATE_TEST_SUITE_P(Frames, StitchedDemo, ::testing::Values(6, 12, 24));
