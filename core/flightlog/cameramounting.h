#pragma once
// How the camera sits on the drone, and the camera pose (CameraPose's heading, pitch, roll) that follows
// from the drone's attitude or the gimbal's angles.
//
// Conventions (docs/flight-track.md):
// - CameraPose (geo/cameramodel.h, applied by FrameGeoreferencer): the ray in camera axes (right, forward =
//   image top, down = optical axis) is pitched (positive: the optical axis tilts forward, along the image
//   top), then rolled (positive: it tilts to the image right), then turned by the heading (clockwise from
//   true north). As a rotation of the camera frame (forward, right, down) to NED:
//       R_cam->NED = Rz(heading) * Rx(-roll) * Ry(pitch)
// - The mounting's boresight angles are the same three angles of the camera relative to a perfect nadir
//   mounting (image top along the body's nose, or along the gimbal's yaw): pitch +2 tilts the optical axis
//   2 degrees forward, roll +2 tilts it 2 degrees to the image right, yaw +2 turns the image top 2 degrees
//   clockwise.
// - The drone's attitude: body (x forward, y right, z down) -> NED, aerospace angles (nose up, right wing
//   down positive). A nadir camera on a body pitched 5 degrees nose down looks 5 degrees backwards.
// - The gimbal's angles (DJI): yaw clockwise from true north, pitch 0 = horizontal forward and -90 = nadir,
//   roll positive right side down, all absolute (the gimbal stabilises against the body); yaw missing: the
//   body's heading.
//
//   R_cam->NED = R_body->NED * R_mount                      (camera on the body)
//   R_cam->NED = R_gimbal->NED * R_nadir * R_mount          (camera on a gimbal; R_nadir = Ry(+90) turns the
//                                                            gimbal's forward-looking frame to nadir)
#include <optional>

#include "flightlog/flighttrack.h"

namespace spectramap {

struct CameraMounting {
    double boresightYawDeg = 0;
    double boresightPitchDeg = 0;
    double boresightRollDeg = 0;
    // With gimbal angles in the log, the boresight is relative to the gimbal and the gimbal's angles replace
    // the body's; false ignores the gimbal (a camera fixed to the frame on a drone that also has a gimbal).
    bool useGimbal = true;
};

// Heading (true north, [0, 360)), pitch, roll in CameraPose's conventions.
struct CameraAngles {
    double headingDeg = 0;
    double pitchDeg = 0;
    double rollDeg = 0;
};

CameraAngles cameraAnglesOnBody(const AttitudeQuaternion& bodyToNed, const CameraMounting& mounting);
CameraAngles cameraAnglesOnGimbal(double gimbalYawDeg, double gimbalPitchDeg, double gimbalRollDeg,
                                  const CameraMounting& mounting);
// The body -> NED quaternion of a drone with these aerospace angles (ZYX: yaw, then pitch, then roll).
AttitudeQuaternion attitudeFromEuler(double yawDeg, double pitchDeg, double rollDeg);

}  // namespace spectramap
