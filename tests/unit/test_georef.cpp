// Camera model and georeferencing: against the demo generator's own pixel -> ground mapping (an independent
// implementation), hand formulas, heading, tilt, UTM zone edges and the southern hemisphere.
#include <gtest/gtest.h>

#include <cmath>

#include "demo/demoflight.h"
#include "demo/demoscene.h"
#include "geo/cameramodel.h"
#include "geo/framegeoreferencer.h"
#include "geo/utmzone.h"
#include "util/error.h"

using namespace spectramap;

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kCm = 0.01;
}  // namespace

TEST(CameraModel, FocalLengthsFromFov) {
    const CameraModel square = CameraModel::fromFov(200, 200, 35);
    EXPECT_NEAR(square.focalXPx(), 100 / std::tan(17.5 * kDeg), 1e-9);
    EXPECT_NEAR(square.fovYDeg, 35, 1e-12);
    EXPECT_DOUBLE_EQ(square.cxPx(), 100);
    // One FOV on a 2:1 image: square pixels, so the focal lengths agree and fovY is narrower.
    const CameraModel wide = CameraModel::fromFov(200, 100, 35);
    EXPECT_NEAR(wide.focalYPx(), wide.focalXPx(), 1e-9);
    EXPECT_NEAR(std::tan(wide.fovYDeg * kDeg / 2), 0.5 * std::tan(17.5 * kDeg), 1e-12);
    EXPECT_THROW(CameraModel::fromFov(0, 10, 35).validate(), Error);
    EXPECT_THROW(CameraModel::fromFovXY(10, 10, 35, 180).validate(), Error);
}

TEST(Georef, MatchesTheDemoGeneratorToTheCentimetre) {
    DemoFlightOptions options;  // 6 frames, lines heading 0 and 180
    const DemoUtmOrigin& origin = DemoScene::origin();
    const UtmZone zone{origin.zone, origin.northernHemisphere};
    const CameraModel camera = CameraModel::fromFov(options.widthPx, options.heightPx, options.fovDeg);
    int checked = 0;
    for (const DemoFramePlan& frame : planDemoFlight(options)) {
        // The flight records true-north headings; the georeferencer turns them to the grid.
        const FrameGeoreferencer georef(camera, CameraPose::fromFrame(frame.pose), zone,
                                        HeadingReference::TrueNorth);
        for (double y : {0.0, 0.5, 37.25, 100.0, 199.5, 200.0})
            for (double x : {0.0, 13.0, 100.0, 150.75, 200.0}) {
                const LocalPointM expected = demoImageToGround(options, frame, x, y);
                const UtmPoint got = georef.toMap(x, y);
                EXPECT_NEAR(got.eastingM, origin.eastingM + expected.eastM, kCm)
                    << frame.id << " " << x << "," << y;
                EXPECT_NEAR(got.northingM, origin.northingM + expected.northM, kCm)
                    << frame.id << " " << x << "," << y;
                ++checked;
            }
    }
    EXPECT_EQ(checked, 6 * 30);
}

TEST(Georef, NadirFootprintByHand) {
    // 40 m up, 35 deg: side 2 * 40 * tan(17.5 deg) = 25.2245 m, GSD 0.126 m at 200 px.
    const UtmZone zone = UtmZone::forPoint(30.63, -96.48);
    ASSERT_EQ(zone.epsg(), 32614);
    const CameraPose pose{30.63, -96.48, 40, 0, 0, 0};
    const FrameGeoreferencer georef(CameraModel::fromFov(200, 200, 35), pose, zone,
                                    HeadingReference::GridNorth);
    const double half = 40 * std::tan(17.5 * kDeg);
    const UtmPoint n = georef.nadir();
    const auto corners = georef.footprint();
    EXPECT_NEAR(corners[0].eastingM, n.eastingM - half, 1e-6);  // top-left: north-west
    EXPECT_NEAR(corners[0].northingM, n.northingM + half, 1e-6);
    EXPECT_NEAR(corners[2].eastingM, n.eastingM + half, 1e-6);  // bottom-right: south-east
    EXPECT_NEAR(corners[2].northingM, n.northingM - half, 1e-6);
    EXPECT_NEAR(georef.gsdM(), 2 * half / 200, 1e-9);
}

TEST(Georef, HeadingRotatesTheFootprintClockwise) {
    const UtmZone zone{14, true};
    const CameraModel camera = CameraModel::fromFov(200, 100, 35);
    const FrameGeoreferencer north(camera, {30.63, -96.48, 40, 0, 0, 0}, zone, HeadingReference::GridNorth);
    for (double headingDeg : {30.0, 90.0, 180.0, 271.5}) {
        const FrameGeoreferencer turned(camera, {30.63, -96.48, 40, headingDeg, 0, 0}, zone,
                                        HeadingReference::GridNorth);
        const UtmPoint c = north.nadir();
        const double h = headingDeg * kDeg;
        const auto a = north.footprint(), b = turned.footprint();
        for (int i = 0; i < 4; ++i) {
            const double de = a[i].eastingM - c.eastingM, dn = a[i].northingM - c.northingM;
            // Clockwise by h: (e, n) -> (e cos h + n sin h, -e sin h + n cos h).
            EXPECT_NEAR(b[i].eastingM - c.eastingM, de * std::cos(h) + dn * std::sin(h), 1e-6) << headingDeg;
            EXPECT_NEAR(b[i].northingM - c.northingM, -de * std::sin(h) + dn * std::cos(h), 1e-6)
                << headingDeg;
        }
    }
    // Heading 90: the image top (middle of the top edge) lies east of the nadir.
    const FrameGeoreferencer east(camera, {30.63, -96.48, 40, 90, 0, 0}, zone, HeadingReference::GridNorth);
    const UtmPoint top = east.toMap(100, 0);
    EXPECT_GT(top.eastingM - east.nadir().eastingM, 5.0);
    EXPECT_NEAR(top.northingM, east.nadir().northingM, 1e-6);
}

TEST(Georef, TrueNorthHeadingsCorrectForMeridianConvergence) {
    const UtmZone zone{14, true};
    const CameraPose pose{30.63, -96.48, 40, 0, 0, 0};
    const FrameGeoreferencer georef(CameraModel::fromFov(200, 200, 35), pose, zone,
                                    HeadingReference::TrueNorth);
    // Convergence east of the central meridian (-99): gamma = atan(tan(dlon) sin(lat)) ~ 1.28 deg.
    const double gammaDeg = std::atan(std::tan(2.52 * kDeg) * std::sin(30.63 * kDeg)) / kDeg;
    EXPECT_NEAR(georef.gridHeadingDeg(), -gammaDeg, 0.01);
    // The image top points at true north: its point has (nearly) the nadir's longitude.
    double lat = 0, lon = 0;
    zone.reverse(georef.toMap(100, 0), lat, lon);
    EXPECT_NEAR(lon, -96.48, 1e-7);
    EXPECT_GT(lat, 30.63);
}

TEST(Georef, PitchAndRollMoveTheViewForwardAndRight) {
    const UtmZone zone{14, true};
    const CameraModel camera = CameraModel::fromFov(200, 200, 35);
    const FrameGeoreferencer pitched(camera, {30.63, -96.48, 40, 0, 10, 0}, zone,
                                     HeadingReference::GridNorth);
    EXPECT_NEAR(pitched.centre().northingM - pitched.nadir().northingM, 40 * std::tan(10 * kDeg), 1e-6);
    EXPECT_NEAR(pitched.centre().eastingM, pitched.nadir().eastingM, 1e-6);
    const FrameGeoreferencer rolled(camera, {30.63, -96.48, 40, 90, 0, 10}, zone,
                                    HeadingReference::GridNorth);
    // Heading east, rolled right: the view moves south.
    EXPECT_NEAR(rolled.centre().northingM - rolled.nadir().northingM, -40 * std::tan(10 * kDeg), 1e-6);
    const FrameGeoreferencer horizon(camera, {30.63, -96.48, 40, 0, 80, 0}, zone,
                                     HeadingReference::GridNorth);
    EXPECT_THROW(horizon.toMap(100, 0), Error);  // 80 + 17.5 deg: above the horizon
}

TEST(UtmZoneEpsg, OnlyWgs84UtmCodesGiveAZoneAndRoundTrip) {
    for (int zone = 1; zone <= 60; ++zone)
        for (const bool north : {true, false}) {
            const auto back = UtmZone::fromEpsg(UtmZone{zone, north}.epsg());
            ASSERT_TRUE(back.has_value());
            EXPECT_EQ(back->zone, zone);
            EXPECT_EQ(back->northernHemisphere, north);
        }
    for (const int notUtm : {0, 4326, 32600, 32661, 32700, 32761, 3857, 25832})
        EXPECT_FALSE(UtmZone::fromEpsg(notUtm));
}

TEST(Georef, ZoneEdgeKeepsTheFirstFramesZone) {
    EXPECT_EQ(UtmZone::forPoint(30, -96.0001).zone, 14);
    EXPECT_EQ(UtmZone::forPoint(30, -95.9999).zone, 15);
    EXPECT_EQ(UtmZone::forPoint(60, 5).zone, 32);  // south-west Norway's exception
    const UtmZone zone = UtmZone::forPoint(30, -96.0001);
    const UtmPoint a = zone.forward(30, -96.0001), b = zone.forward(30, -95.9999);
    // 0.0002 deg of longitude at 30 deg: 19.29 m on the ground, times the scale k ~ 1.00063 at the zone edge.
    double k = 0;
    zone.forward(30, -96, nullptr, &k);
    EXPECT_GT(k, 1.0006);
    const double groundM = 0.0002 * kDeg * 6378137.0 * std::cos(30 * kDeg) / std::sqrt(1 - 0.00669438 * 0.25);
    EXPECT_NEAR(std::hypot(b.eastingM - a.eastingM, b.northingM - a.northingM), groundM * k, 0.01);
    // A point well beyond the edge still projects into the forced zone, continuous with the rest.
    const UtmPoint c = zone.forward(30, -95.5);
    EXPECT_GT(c.eastingM, b.eastingM + 40000);
}

TEST(Georef, SouthernHemisphere) {
    const UtmZone zone = UtmZone::forPoint(-33.8568, 151.2153);  // Sydney
    EXPECT_EQ(zone.zone, 56);
    EXPECT_FALSE(zone.northernHemisphere);
    EXPECT_EQ(zone.epsg(), 32756);
    const UtmPoint p = zone.forward(-33.8568, 151.2153);
    EXPECT_NEAR(p.eastingM, 334850, 1000);
    EXPECT_NEAR(p.northingM, 6252300, 1000);
    double lat = 0, lon = 0;
    zone.reverse(p, lat, lon);
    EXPECT_NEAR(lat, -33.8568, 1e-9);
    EXPECT_NEAR(lon, 151.2153, 1e-9);
    const FrameGeoreferencer georef(CameraModel::fromFov(100, 100, 35), {-33.8568, 151.2153, 40, 0, 0, 0},
                                    zone, HeadingReference::GridNorth);
    const auto corners = georef.footprint();
    EXPECT_GT(corners[0].northingM, corners[3].northingM);  // north up in the southern hemisphere too
    // A southern flight crossing the equator keeps its false northing (continuous, > 10 000 km).
    EXPECT_GT((UtmZone{33, false}.forward(0.001, 15.0).northingM), 10000000.0);
    EXPECT_THROW(UtmZone::forPoint(85, 0), Error);
}
