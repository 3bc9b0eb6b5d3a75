// Camera angles from the drone's attitude, the boresight and the gimbal, checked on the ground through
// FrameGeoreferencer (the pose conventions are its conventions: whatever the angles read, the image centre
// must land where the optical axis hits the ground).
#include <gtest/gtest.h>

#include <cmath>

#include "flightlog/angles.h"
#include "flightlog/cameramounting.h"
#include "geo/cameramodel.h"
#include "geo/framegeoreferencer.h"

using namespace spectramap;

namespace {

constexpr double kHeightM = 40;
const UtmZone kZone32{32, true};
// On the zone's central meridian (9 E) grid and true north agree; GridNorth leaves out the UTM scale
// (0.9996 there), so the offsets are ground metres east and north.
constexpr double kLatDeg = 47.8, kLonDeg = 9.0;

struct GroundOffset {
    double eastM = 0, northM = 0;
};

// Where image point (x, y) of a 100 x 100 px, 60 degree camera at kHeightM lands, relative to the nadir.
GroundOffset ground(const CameraAngles& a, double xPx = 50, double yPx = 50) {
    const CameraPose pose{kLatDeg, kLonDeg, kHeightM, a.headingDeg, a.pitchDeg, a.rollDeg};
    const FrameGeoreferencer geo(CameraModel::fromFov(100, 100, 60), pose, kZone32,
                                 HeadingReference::GridNorth);
    const UtmPoint p = geo.toMap(xPx, yPx), n = geo.nadir();
    return {p.eastingM - n.eastingM, p.northingM - n.northingM};
}

// Where the body's down axis (a camera fixed looking straight down) meets the ground: R * (0, 0, 1) in NED.
GroundOffset bodyDownAxisOnGround(double yawDeg, double pitchDeg, double rollDeg) {
    const double y = yawDeg * kTrackDegToRad, p = pitchDeg * kTrackDegToRad, r = rollDeg * kTrackDegToRad;
    // Third column of Rz(y) Ry(p) Rx(r).
    const double n = std::cos(y) * std::sin(p) * std::cos(r) + std::sin(y) * std::sin(r);
    const double e = std::sin(y) * std::sin(p) * std::cos(r) - std::cos(y) * std::sin(r);
    const double d = std::cos(p) * std::cos(r);
    return {kHeightM * e / d, kHeightM * n / d};
}

}  // namespace

TEST(CameraMounting, LevelHoverGivesTheYawAsHeading) {
    const CameraAngles a = cameraAnglesOnBody(attitudeFromEuler(30, 0, 0), {});
    EXPECT_NEAR(a.headingDeg, 30, 1e-9);
    EXPECT_NEAR(a.pitchDeg, 0, 1e-9);
    EXPECT_NEAR(a.rollDeg, 0, 1e-9);
    const GroundOffset c = ground(a);
    EXPECT_NEAR(c.eastM, 0, 1e-6);
    EXPECT_NEAR(c.northM, 0, 1e-6);
}

TEST(CameraMounting, NoseDownBodyTiltsAFixedCameraBackwards) {
    // Heading north, nose 5 degrees down: the optical axis looks 5 degrees behind, 40 tan 5 = 3.50 m south.
    const CameraAngles a = cameraAnglesOnBody(attitudeFromEuler(0, -5, 0), {});
    EXPECT_NEAR(a.pitchDeg, -5, 1e-9);
    EXPECT_NEAR(a.rollDeg, 0, 1e-9);
    EXPECT_NEAR(a.headingDeg, 0, 1e-9);
    const GroundOffset c = ground(a);
    EXPECT_NEAR(c.northM, -kHeightM * std::tan(5 * kTrackDegToRad), 1e-4);
    EXPECT_NEAR(c.eastM, 0, 1e-6);
    // Heading east: behind is west.
    const GroundOffset east = ground(cameraAnglesOnBody(attitudeFromEuler(90, -5, 0), {}));
    EXPECT_NEAR(east.eastM, -3.4995, 1e-3);
    EXPECT_NEAR(east.northM, 0, 1e-6);
}

TEST(CameraMounting, RightWingDownTiltsAFixedCameraLeft) {
    const CameraAngles a = cameraAnglesOnBody(attitudeFromEuler(0, 0, 4), {});
    EXPECT_NEAR(a.rollDeg, -4, 1e-9);
    const GroundOffset c = ground(a);
    EXPECT_NEAR(c.eastM, -kHeightM * std::tan(4 * kTrackDegToRad), 1e-4);
}

TEST(CameraMounting, BoresightRollShiftsTheGroundPointRight) {
    CameraMounting m;
    m.boresightRollDeg = 2;
    const GroundOffset c = ground(cameraAnglesOnBody(attitudeFromEuler(0, 0, 0), m));
    EXPECT_NEAR(c.eastM, kHeightM * std::tan(2 * kTrackDegToRad), 1e-4);  // 1.397 m
    EXPECT_NEAR(c.northM, 0, 1e-6);
    // Flying south, the image right is west.
    const GroundOffset south = ground(cameraAnglesOnBody(attitudeFromEuler(180, 0, 0), m));
    EXPECT_NEAR(south.eastM, -1.3968, 1e-3);
}

TEST(CameraMounting, BoresightYawTurnsTheImage) {
    CameraMounting m;
    m.boresightYawDeg = 10;
    m.boresightPitchDeg = 3;
    const CameraAngles a = cameraAnglesOnBody(attitudeFromEuler(20, 0, 0), m);
    EXPECT_NEAR(a.headingDeg, 30, 1e-9);
    EXPECT_NEAR(a.pitchDeg, 3, 1e-9);
    EXPECT_NEAR(a.rollDeg, 0, 1e-9);
}

TEST(CameraMounting, AnyAttitudeMapsTheImageWhereTheRotationPoints) {
    // The pose's three angles reproduce the whole rotation: the centre lands where the body's down axis
    // hits the ground, and an off-centre pixel where its rotated ray does.
    const double attitudes[][3] = {{0, 0, 0}, {37, -8, 5}, {200, 12, -9}, {359, 25, 20}, {91, -30, -15}};
    for (const auto& t : attitudes) {
        const CameraAngles a = cameraAnglesOnBody(attitudeFromEuler(t[0], t[1], t[2]), {});
        const GroundOffset c = ground(a), truth = bodyDownAxisOnGround(t[0], t[1], t[2]);
        EXPECT_NEAR(c.eastM, truth.eastM, 1e-6) << t[0] << " " << t[1] << " " << t[2];
        EXPECT_NEAR(c.northM, truth.northM, 1e-6) << t[0] << " " << t[1] << " " << t[2];
        // The image's right edge centre (pixel 100, 50): the ray (forward 0, right tan 30, down 1) in body
        // axes.
        const GroundOffset edge = ground(a, 100, 50);
        const double y = t[0] * kTrackDegToRad, p = t[1] * kTrackDegToRad, r = t[2] * kTrackDegToRad;
        const double right = std::tan(30 * kTrackDegToRad);
        // Rz(y) Ry(p) Rx(r) * (0, right, 1).
        const double cy = std::cos(y), sy = std::sin(y), cp = std::cos(p), sp = std::sin(p), cr = std::cos(r),
                     sr = std::sin(r);
        const double n = (cy * sp * sr - sy * cr) * right + (cy * sp * cr + sy * sr);
        const double e = (sy * sp * sr + cy * cr) * right + (sy * sp * cr - cy * sr);
        const double d = cp * sr * right + cp * cr;
        EXPECT_NEAR(edge.eastM, kHeightM * e / d, 1e-6);
        EXPECT_NEAR(edge.northM, kHeightM * n / d, 1e-6);
    }
}

TEST(CameraMounting, GimbalAtNadirCancelsBodyPitchAndRoll) {
    // The body's tilt does not enter: the gimbal's angles are absolute.
    const CameraAngles a = cameraAnglesOnGimbal(40, -90, 0, {});
    EXPECT_NEAR(a.headingDeg, 40, 1e-9);
    EXPECT_NEAR(a.pitchDeg, 0, 1e-9);
    EXPECT_NEAR(a.rollDeg, 0, 1e-9);
    const GroundOffset c = ground(a);
    EXPECT_NEAR(std::hypot(c.eastM, c.northM), 0, 1e-6);
    // Pitch -80: 10 degrees ahead of nadir, along the gimbal's yaw.
    const CameraAngles ahead = cameraAnglesOnGimbal(90, -80, 0, {});
    EXPECT_NEAR(ahead.pitchDeg, 10, 1e-9);
    EXPECT_NEAR(ahead.headingDeg, 90, 1e-9);
    EXPECT_NEAR(ground(ahead).eastM, kHeightM * std::tan(10 * kTrackDegToRad), 1e-4);
    // A boresight roll on the gimbal shifts the ground point to the image right as on the body.
    CameraMounting m;
    m.boresightRollDeg = 2;
    EXPECT_NEAR(ground(cameraAnglesOnGimbal(0, -90, 0, m)).eastM, kHeightM * std::tan(2 * kTrackDegToRad),
                1e-4);
}

TEST(CameraMounting, AttitudeFromEulerIsTheAerospaceConvention) {
    // Yaw 90: the nose (body x) points east, the NED y axis.
    const AttitudeQuaternion q = attitudeFromEuler(90, 0, 0);
    EXPECT_NEAR(q.w, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(q.z, std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(q.x, 0, 1e-12);
}
