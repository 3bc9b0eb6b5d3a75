// The track on GPS time: interpolation against analytic flights (a circle whose heading wraps 359 -> 0),
// slerp on the shorter path, angles on the shorter arc, and the reasons a time is not covered.
#include <gtest/gtest.h>

#include <cmath>

#include "flightlog/angles.h"
#include "flightlog/cameramounting.h"
#include "flightlog/flighttrack.h"
#include "synthetic_flight.h"
#include "util/error.h"

using namespace spectramap;
using namespace spectramap::synthetic;

namespace {

LogAttitudeSample attitudeAt(double tS, double yawDeg, double pitchDeg = 0, double rollDeg = 0) {
    const AttitudeQuaternion q = attitudeFromEuler(yawDeg, pitchDeg, rollDeg);
    return {utcUs(tS), q.w, q.x, q.y, q.z};
}

double gammaAtOriginDeg() {
    double lat = 0, lon = 0, gamma = 0;
    kZone.reverse({kOriginEastM, kOriginNorthM}, lat, lon);
    kZone.forward(lat, lon, &gamma);
    return gamma;
}

}  // namespace

TEST(FlightTrack, InterpolatesPositionLinearlyInMetres) {
    FlightLog log;
    LogPositionSample a = fixAt({0, 0}, 0, 400), b = fixAt({30, 40}, 1, 410);
    a.heightAboveTakeoffM = 20;
    b.heightAboveTakeoffM = 30;
    log.positions = {a, b};
    const FlightTrack track(log);
    const auto s = track.at(utcUs(0.25));
    ASSERT_TRUE(s);
    const Point p = gridOf(s->latitudeDeg, s->longitudeDeg);
    EXPECT_NEAR(p.eastM, 7.5, 1e-4);
    EXPECT_NEAR(p.northM, 10, 1e-4);
    EXPECT_NEAR(s->altitudeMslM, 402.5, 1e-9);
    ASSERT_TRUE(s->heightAboveTakeoffM);
    EXPECT_NEAR(*s->heightAboveTakeoffM, 22.5, 1e-9);
    // A fix without the height: none in between.
    log.positions[1].heightAboveTakeoffM.reset();
    EXPECT_FALSE(FlightTrack(log).at(utcUs(0.5))->heightAboveTakeoffM);
}

TEST(FlightTrack, CircleFlightPositionAndHeadingWrapThroughNorth) {
    // Radius 40 m at 5 m/s: one turn in 50 s; positions at 10 Hz, attitudes at 50 Hz with the tangent's
    // true heading, so the heading passes 359 -> 0 once per turn.
    const CirclePath circle(40, 5, 120);
    const double gamma = gammaAtOriginDeg();
    FlightLog log = logOf(circle, 10);
    for (int i = 0; i <= 120 * 50; ++i)
        log.attitudes.push_back(attitudeAt(i / 50.0, circle.gridHeadingDeg(i / 50.0) + gamma));
    const FlightTrack track(log);
    int nearNorth = 0;
    double worstPositionM = 0, worstHeadingDeg = 0;
    for (double t = 0.013; t < 119.9; t += 0.0371) {
        const auto s = track.at(utcUs(t));
        ASSERT_TRUE(s) << t;
        const Point p = gridOf(s->latitudeDeg, s->longitudeDeg), truth = circle.at(t);
        worstPositionM = std::max(worstPositionM, std::hypot(p.eastM - truth.eastM, p.northM - truth.northM));
        const double truthDeg = wrap360Deg(circle.gridHeadingDeg(t) + gamma);
        worstHeadingDeg = std::max(worstHeadingDeg, std::abs(wrap180Deg(s->headingDeg - truthDeg)));
        EXPECT_EQ(s->headingSource, HeadingSource::Attitude);
        if (std::abs(wrap180Deg(truthDeg)) < 1) ++nearNorth;
    }
    EXPECT_GT(nearNorth, 5);  // the sweep did cross north
    // Chord of a 0.5 m step on a 40 m circle: 40 * (1 - cos(0.00625)) = 0.8 mm.
    EXPECT_LT(worstPositionM, 0.002);
    EXPECT_LT(worstHeadingDeg, 1e-6);
}

TEST(FlightTrack, SlerpTakesTheShorterPathForEitherQuaternionSign) {
    FlightLog log;
    log.positions = {fixAt({0, 0}, 0), fixAt({0, 0}, 1)};
    LogAttitudeSample a = attitudeAt(0, 350), b = attitudeAt(1, 30, 10, 0);
    b.qw = -b.qw, b.qx = -b.qx, b.qy = -b.qy, b.qz = -b.qz;  // the same rotation
    a.qw *= 3, a.qx *= 3, a.qy *= 3, a.qz *= 3;              // not normalised by the reader
    log.attitudes = {a, b};
    const auto s = FlightTrack(log).at(utcUs(0.5));
    ASSERT_TRUE(s && s->attitude);
    const AttitudeQuaternion& q = *s->attitude;
    EXPECT_NEAR(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z, 1, 1e-12);
    // Halfway from 350 to 30 is 10 (through north), never 190.
    EXPECT_NEAR(wrap180Deg(s->headingDeg - 10), 0, 0.5);
    const CameraAngles mid = cameraAnglesOnBody(q, {});
    EXPECT_NEAR(mid.pitchDeg, 5, 0.3);
}

TEST(FlightTrack, HeadingSamplesInterpolateAcrossNorth) {
    FlightLog log;
    log.positions = {fixAt({0, 0}, 0), fixAt({0, 0}, 1)};
    log.headings = {{utcUs(0), 359}, {utcUs(1), 1}};
    const FlightTrack track(log);
    EXPECT_NEAR(track.at(utcUs(0.5))->headingDeg, 0, 1e-9);
    EXPECT_NEAR(track.at(utcUs(0.25))->headingDeg, 359.5, 1e-9);
    EXPECT_NEAR(track.at(utcUs(0.75))->headingDeg, 0.5, 1e-9);
    EXPECT_EQ(track.at(utcUs(0.5))->headingSource, HeadingSource::LoggedHeading);
    // No attitude and no gimbal: the body is taken as level, and the user is told.
    bool told = false;
    for (const std::string& w : track.warnings()) told |= w.find("taken as level") != std::string::npos;
    EXPECT_TRUE(told);
}

TEST(FlightTrack, GimbalAnglesInterpolateOnTheShorterArc) {
    FlightLog log;
    log.positions = {fixAt({0, 0}, 0), fixAt({0, 0}, 1)};
    log.headings = {{utcUs(0), 0}, {utcUs(1), 0}};
    log.gimbal = {{utcUs(0), 350.0, -90, -2}, {utcUs(1), 10.0, -80, 2}};
    const auto s = FlightTrack(log).at(utcUs(0.5));
    ASSERT_TRUE(s && s->gimbal && s->gimbal->yawDeg);
    EXPECT_NEAR(*s->gimbal->yawDeg, 0, 1e-9);
    EXPECT_NEAR(s->gimbal->pitchDeg, -85, 1e-9);
    EXPECT_NEAR(s->gimbal->rollDeg, 0, 1e-9);
    // A sample without yaw: none in between (the body's heading is used for it later).
    log.gimbal[1].yawDeg.reset();
    EXPECT_FALSE(FlightTrack(log).at(utcUs(0.5))->gimbal->yawDeg);
}

TEST(FlightTrack, TimesNotCoveredSayWhy) {
    FlightLog log;
    log.positions = {fixAt({0, 0}, 0), fixAt({1, 0}, 0.5), fixAt({2, 0}, 3.0), fixAt({3, 0}, 3.5)};
    const FlightTrack track(log);
    const TrackLookup before = track.lookup(utcUs(-2));
    EXPECT_FALSE(before.covered());
    EXPECT_NE(before.reason.find("before the log: 2 s before its first fix"), std::string::npos)
        << before.reason;
    const TrackLookup after = track.lookup(utcUs(4));
    EXPECT_NE(after.reason.find("after the log: 0.5 s after its last fix"), std::string::npos)
        << after.reason;
    const TrackLookup gap = track.lookup(utcUs(1.7));
    EXPECT_FALSE(gap.covered());
    EXPECT_NE(gap.reason.find("in a gap of 2.5 s between fixes at"), std::string::npos) << gap.reason;
    EXPECT_NE(gap.reason.find("(limit 1 s)"), std::string::npos) << gap.reason;
    // The ends of a gap are fixes, so covered; a wider limit covers the gap.
    EXPECT_TRUE(track.lookup(utcUs(3.0)).covered());
    TrackOptions wide;
    wide.maxPositionGapS = 3;
    EXPECT_TRUE(FlightTrack(log, wide).lookup(utcUs(1.7)).covered());
    EXPECT_FALSE(track.positionAt(utcUs(1.7)));
}

TEST(FlightTrack, AttitudeGapLeavesTheTimeUncovered) {
    FlightLog log;
    log.positions = {fixAt({0, 0}, 0), fixAt({0, 0}, 1), fixAt({0, 0}, 2), fixAt({0, 0}, 3)};
    log.attitudes = {attitudeAt(0, 0), attitudeAt(0.5, 0), attitudeAt(2.5, 0), attitudeAt(3, 0)};
    const TrackLookup l = FlightTrack(log).lookup(utcUs(1.5));
    EXPECT_FALSE(l.covered());
    EXPECT_EQ(l.reason.rfind("attitude in a gap of 2 s", 0), 0u) << l.reason;
}

TEST(FlightTrack, EmptyLogIsAnErrorNamingTheFile) {
    FlightLog log;
    log.path = "flight.ulg";
    try {
        FlightTrack track(log);
        FAIL();
    } catch (const Error& e) {
        EXPECT_STREQ(e.what(), "flight.ulg: the log has no position fixes");
    }
}

TEST(FlightTrack, FixesWithoutValidCoordinatesAreDroppedByName) {
    FlightLog log;
    log.positions = {fixAt({0, 0}, 0), fixAt({0, 1}, 0.2), fixAt({0, 2}, 0.4)};
    log.positions[1].latitudeDeg = std::nan("");
    const FlightTrack track(log);
    EXPECT_EQ(track.positions().size(), 2u);
    ASSERT_FALSE(track.warnings().empty());
    EXPECT_EQ(track.warnings().front().rfind("1 position fixes without valid coordinates", 0), 0u)
        << track.warnings().front();
    // The track goes straight from the first to the third.
    EXPECT_NEAR(gridOf(track.at(utcUs(0.2))->latitudeDeg, track.at(utcUs(0.2))->longitudeDeg).northM, 1,
                1e-4);
    // A course that is not a number is no course: the fix stays, the course comes from the positions.
    log.positions[2].courseDeg = std::nan("");
    log.positions[2].groundSpeedMps = 5.0;
    EXPECT_TRUE(std::isfinite(FlightTrack(log).at(utcUs(0.4))->headingDeg));
    for (LogPositionSample& p : log.positions) p.longitudeDeg = 200;
    log.path = "bad.csv";
    EXPECT_THROW(FlightTrack bad(log), Error);
}

TEST(FlightTrack, SamplesOutOfOrderAreSortedAndNonNumbersDropped) {
    FlightLog log;
    log.positions = {fixAt({0, 0}, 0), fixAt({0, 0}, 1)};
    log.headings = {{utcUs(1), 20}, {utcUs(0.5), std::nan("")}, {utcUs(0), 10}};
    const FlightTrack track(log);
    EXPECT_NEAR(track.at(utcUs(0.5))->headingDeg, 15, 1e-9);
    bool told = false;
    bool dropped = false;
    for (const std::string& w : track.warnings()) {
        told |= w == "heading samples out of time order: sorted";
        dropped |= w == "1 heading samples that are not numbers dropped";
    }
    EXPECT_TRUE(told);
    EXPECT_TRUE(dropped);
}
