// Frame poses from the track: the frames the log covers are posed, the others left out by id with the
// reason (an error with --strict); the heading falls back to the course over ground when nothing else has a
// yaw, with a named warning, and a hover keeps the last good course.
#include <gtest/gtest.h>

#include <cmath>

#include "flightlog/angles.h"
#include "flightlog/framepose.h"
#include "flightlog/timesync.h"
#include "geo/framegeoreferencer.h"
#include "synthetic_flight.h"
#include "util/error.h"

using namespace spectramap;
using namespace spectramap::synthetic;

namespace {

bool hasWarning(const FlightTrack& track, const std::string& text) {
    for (const std::string& w : track.warnings())
        if (w.find(text) != std::string::npos) return true;
    return false;
}

// True north over the origin is this many degrees clockwise of grid north... as a grid bearing: -gamma.
double gammaDeg() {
    double lat = 0, lon = 0, gamma = 0;
    kZone.reverse({kOriginEastM, kOriginNorthM}, lat, lon);
    kZone.forward(lat, lon, &gamma);
    return gamma;
}

// 10 s still, 40 s flying grid east at 5 m/s, 10 s hovering, positions only at 10 Hz.
FlightLog stillFlyHover() {
    FlightLog log;
    for (int i = 0; i <= 600; ++i) {
        const double t = i / 10.0;
        const double e = t < 10 ? 0 : t < 50 ? 5 * (t - 10) : 200;
        log.positions.push_back(fixAt({e, 0}, t, 420 + 0.1 * t));
    }
    return log;
}

}  // namespace

TEST(FramePose, PoseCarriesPositionAltitudesAndAngles) {
    FlightLog log;
    for (int i = 0; i <= 20; ++i) {
        LogPositionSample s = fixAt({0, i * 0.5}, i * 0.1, 400 + i);
        s.heightAboveTakeoffM = 30 + i;
        log.positions.push_back(s);
        const AttitudeQuaternion q = attitudeFromEuler(10, -4, 0);
        log.attitudes.push_back({utcUs(i * 0.1), q.w, q.x, q.y, q.z});
    }
    const FlightTrack track(log);
    const FramePoseResult r = poseForFrame(track, utcUs(1.05), {});
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_NEAR(r.altitudeMslM, 410.5, 1e-9);
    ASSERT_TRUE(r.heightAboveTakeoffM);
    EXPECT_NEAR(*r.heightAboveTakeoffM, 40.5, 1e-9);
    EXPECT_EQ(r.pose.heightAglM, 0);  // the caller's, from the terrain
    EXPECT_NEAR(r.pose.headingDeg, 10, 1e-9);
    EXPECT_NEAR(r.pose.pitchDeg, -4, 1e-9);
    EXPECT_NEAR(r.pose.rollDeg, 0, 1e-9);
    EXPECT_EQ(r.angleSource, AngleSource::Body);
    const Point p = gridOf(r.pose.latitudeDeg, r.pose.longitudeDeg);
    EXPECT_NEAR(p.northM, 5.25, 1e-4);
}

TEST(FramePose, GimbalAnglesReplaceTheBodys) {
    FlightLog log;
    for (int i = 0; i <= 10; ++i) {
        log.positions.push_back(fixAt({0, 0}, i * 0.1));
        const AttitudeQuaternion q = attitudeFromEuler(30, -6, 3);
        log.attitudes.push_back({utcUs(i * 0.1), q.w, q.x, q.y, q.z});
        log.gimbal.push_back({utcUs(i * 0.1), std::nullopt, -90, 0});  // yaw follows the body
    }
    const FlightTrack track(log);
    const FramePoseResult g = poseForFrame(track, utcUs(0.5), {});
    ASSERT_TRUE(g.ok);
    EXPECT_EQ(g.angleSource, AngleSource::Gimbal);
    EXPECT_EQ(g.headingSource, HeadingSource::Attitude);
    EXPECT_NEAR(g.pose.headingDeg, 30, 1e-6);
    EXPECT_NEAR(g.pose.pitchDeg, 0, 1e-9);
    EXPECT_NEAR(g.pose.rollDeg, 0, 1e-9);
    // A camera fixed to the frame ignores the gimbal: the body's tilt shows.
    CameraMounting fixed;
    fixed.useGimbal = false;
    const FramePoseResult b = poseForFrame(track, utcUs(0.5), fixed);
    EXPECT_EQ(b.angleSource, AngleSource::Body);
    EXPECT_GT(std::abs(b.pose.pitchDeg), 5);
}

TEST(FramePose, LeftOutFramesHaveIdsAndReasonsAndStrictMakesThemAnError) {
    FlightLog log;
    for (int i = 0; i <= 50; ++i)
        if (i < 20 || i > 40) {  // a 2.2 s gap
            log.positions.push_back(fixAt({0, 0.5 * i}, 0.1 * i));
            log.headings.push_back({utcUs(0.1 * i), 0});
        }
    const FlightTrack track(log);
    // Camera clock 2 s behind GPS time.
    const std::vector<FrameTime> frames = {
        {"f0", utcUs(-1)}, {"f1", utcUs(-0.5)}, {"f2", utcUs(1.0)}, {"f3", utcUs(0.5)}, {"f4", utcUs(4)}};
    const FramePoseSet set = poseFrames(track, frames, 2.0, {});
    ASSERT_EQ(set.kept.size(), 2u);
    EXPECT_EQ(set.kept[0].id, "f0");
    EXPECT_EQ(set.kept[0].utcUs, utcUs(1));
    EXPECT_EQ(set.kept[1].id, "f1");
    ASSERT_EQ(set.leftOut.size(), 3u);
    EXPECT_EQ(set.leftOut[0].id, "f2");
    EXPECT_NE(set.leftOut[0].reason.find("in a gap of 2.2 s"), std::string::npos) << set.leftOut[0].reason;
    EXPECT_EQ(set.leftOut[2].id, "f4");
    EXPECT_NE(set.leftOut[2].reason.find("after the log: 1 s after"), std::string::npos)
        << set.leftOut[2].reason;
    FramePosePolicy strict;
    strict.strict = true;
    try {
        poseFrames(track, frames, 2.0, {}, strict);
        FAIL();
    } catch (const Error& e) {
        const std::string text = e.what();
        EXPECT_EQ(text.rfind("3 of 5 frames are not covered by the flight log (--strict):", 0), 0u) << text;
        EXPECT_NE(text.find("frame f4: after the log"), std::string::npos) << text;
    }
    // No frame covered at all: an error either way (a wrong log or offset).
    EXPECT_THROW(poseFrames(track, frames, 3600.0, {}), Error);
    EXPECT_EQ(frameUtcUs(1000000, 0.0000015), 1000002);
}

TEST(FramePose, HeadingFallsBackToTheCourseOverGround) {
    const FlightTrack track(stillFlyHover());
    EXPECT_TRUE(
        hasWarning(track, "no yaw in the log: heading from course over ground; wind crab is not corrected"));
    // Flying grid east: the true course is 90 + gamma (grid north is gamma clockwise of true north).
    const FramePoseResult flying = poseForFrame(track, utcUs(30), {});
    ASSERT_TRUE(flying.ok) << flying.reason;
    EXPECT_EQ(flying.headingSource, HeadingSource::CourseOverGround);
    EXPECT_EQ(flying.angleSource, AngleSource::Level);
    EXPECT_NEAR(flying.pose.headingDeg, 90 + gammaDeg(), 0.01);
    EXPECT_TRUE(flying.notes.empty());
    // Hovering from 50 s: the last good course is kept, and said.
    const FramePoseResult hovering = poseForFrame(track, utcUs(55), {});
    ASSERT_TRUE(hovering.ok) << hovering.reason;
    EXPECT_NEAR(hovering.pose.headingDeg, 90 + gammaDeg(), 0.01);
    ASSERT_EQ(hovering.notes.size(), 1u);
    EXPECT_EQ(hovering.notes[0].rfind("hovering (0.00 m/s): course over ground kept from ", 0), 0u)
        << hovering.notes[0];
    // Before the first movement: no heading (left out), unless the first course is taken.
    const FramePoseResult still = poseForFrame(track, utcUs(3), {});
    EXPECT_FALSE(still.ok);
    EXPECT_NE(still.reason.find("the drone has not yet moved"), std::string::npos) << still.reason;
    TrackOptions first;
    first.firstCourseBeforeMovement = true;
    const FramePoseResult guessed = poseForFrame(FlightTrack(stillFlyHover(), first), utcUs(3), {});
    ASSERT_TRUE(guessed.ok) << guessed.reason;
    EXPECT_NEAR(guessed.pose.headingDeg, 90 + gammaDeg(), 0.01);
    EXPECT_NE(guessed.notes.at(0).find("before the first movement"), std::string::npos);
}

TEST(FramePose, CourseOverGroundIsFromTrueNorth) {
    // Along a meridian, northwards: true course 0, although the grid bearing is -gamma (~ -1.1 degrees).
    ASSERT_GT(std::abs(gammaDeg()), 0.5);
    FlightLog log;
    double lat0 = 0, lon0 = 0;
    kZone.reverse({kOriginEastM, kOriginNorthM}, lat0, lon0);
    for (int i = 0; i <= 100; ++i) {
        LogPositionSample s;
        s.timeUtcUs = utcUs(i * 0.1);
        s.latitudeDeg = lat0 + i * 0.5 / 111200.0;
        s.longitudeDeg = lon0;
        log.positions.push_back(s);
    }
    const FramePoseResult r = poseForFrame(FlightTrack(log), utcUs(5), {});
    ASSERT_TRUE(r.ok) << r.reason;
    EXPECT_NEAR(wrap180Deg(r.pose.headingDeg), 0, 0.01);
}

TEST(FramePose, CircleCourseFollowsTheTangentThroughNorth) {
    const CirclePath circle(40, 5, 120);
    const FlightTrack track(logOf(circle, 10));
    double worst = 0;
    for (double t = 3; t < 117; t += 0.53) {
        const FramePoseResult r = poseForFrame(track, utcUs(t), {});
        ASSERT_TRUE(r.ok) << r.reason;
        worst = std::max(worst,
                         std::abs(wrap180Deg(r.pose.headingDeg - (circle.gridHeadingDeg(t) + gammaDeg()))));
    }
    // A window centred on the time: its chord is parallel to the tangent (up to the 10 Hz sampling).
    EXPECT_LT(worst, 0.05);
}

TEST(FramePose, LoggedCourseIsPreferredToTheDifferencedOne) {
    FlightLog log = stillFlyHover();
    for (LogPositionSample& s : log.positions) {
        s.courseDeg = 93.0;  // a crab-free receiver course that the positions do not show
        s.groundSpeedMps = 5.0;
    }
    const FramePoseResult r = poseForFrame(FlightTrack(log), utcUs(30), {});
    ASSERT_TRUE(r.ok);
    EXPECT_NEAR(r.pose.headingDeg, 93, 1e-9);
}

TEST(FramePose, EstimatedOffsetPutsEveryFrameWhereItWasTaken) {
    // The whole chain on a lawnmower at 5 m/s: attitudes at 50 Hz (nose 3 degrees down in forward flight),
    // the camera's noisy GPS on a clock 3.217 s behind, frames at 2 Hz; estimate the offset, pose the frames
    // and map each image centre: it must land where the tilted optical axis met the ground then.
    constexpr double kOffsetS = 3.217, kHeightM = 40, kPitchDeg = -3;
    const PolylinePath path = lawnmower(200, 20, 6, 5);
    FlightLog log = logOf(path, 10);
    auto gridDirectionDeg = [&path](double t) {
        const Point a = path.at(t - 0.05), b = path.at(t + 0.05);
        return std::atan2(b.eastM - a.eastM, b.northM - a.northM) * kTrackRadToDeg;
    };
    for (int i = 0; i <= static_cast<int>(path.durationS() * 50); ++i) {
        const double t = i / 50.0;
        const AttitudeQuaternion q = attitudeFromEuler(gridDirectionDeg(t) + gammaDeg(), kPitchDeg, 0);
        log.attitudes.push_back({utcUs(t), q.w, q.x, q.y, q.z});
    }
    const FlightTrack track(log);
    const auto fixes = cameraFixesOf(path, 5, kOffsetS, 0.5, 12, 5, path.durationS() - 5);
    const TimeOffsetEstimate offset = estimateTimeOffset(track, fixes, 10);
    ASSERT_TRUE(offset.ok) << offset.reason;
    EXPECT_NEAR(offset.offsetS, kOffsetS, 0.005);

    std::vector<FrameTime> frames;
    for (int i = 0; i < 2 * static_cast<int>(path.durationS()) + 20; ++i)
        frames.push_back({"frame_" + std::to_string(i), utcUs(i * 0.5 - 5) - std::llround(kOffsetS * 1e6)});
    const FramePoseSet set = poseFrames(track, frames, offset.offsetS, {});
    EXPECT_FALSE(set.leftOut.empty());  // those before take-off and after landing
    EXPECT_EQ(describeFramePoses(set).rfind(std::to_string(set.kept.size()) + " frames kept, ", 0), 0u);
    const CameraModel camera = CameraModel::fromFov(100, 100, 40);
    double worstM = 0;
    int checked = 0;
    for (const PosedFrame& f : set.kept) {
        const double t = static_cast<double>(f.utcUs - kStartUtcUs) * 1e-6 - (offset.offsetS - kOffsetS);
        if (std::abs(wrap180Deg(gridDirectionDeg(t - 0.1) - gridDirectionDeg(t + 0.1))) > 1e-6)
            continue;  // a corner
        CameraPose pose = f.result.pose;
        pose.heightAglM = kHeightM;
        EXPECT_NEAR(pose.pitchDeg, kPitchDeg, 1e-6);
        const UtmPoint centre = FrameGeoreferencer(camera, pose, kZone).centre();
        // Behind the drone by h tan 3 along its grid direction of flight.
        const Point at = path.at(t);
        const double back = kHeightM * std::tan(kPitchDeg * kTrackDegToRad),
                     dir = gridDirectionDeg(t) * kTrackDegToRad;
        const double e = kOriginEastM + at.eastM + back * std::sin(dir);
        const double n = kOriginNorthM + at.northM + back * std::cos(dir);
        worstM = std::max(worstM, std::hypot(centre.eastingM - e, centre.northingM - n));
        ++checked;
    }
    EXPECT_GT(checked, 400);
    // What is left: the offset's error (a millisecond or two, at 5 m/s).
    EXPECT_LT(worstM, 0.025);
}
