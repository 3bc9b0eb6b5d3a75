#pragma once
// A quaternion back to Euler angles, for the gimbal that PX4 logs as a quaternion (the other way,
// attitudeFromEuler, is the camera mounting's: flightlog/cameramounting.h).
#include "flightlog/flighttrack.h"

namespace spectramap {

struct EulerDeg {
    double yawDeg = 0, pitchDeg = 0, rollDeg = 0;
};

// ZYX (aerospace: yaw, then pitch, then roll) of a body-to-NED quaternion. Yaw in [0, 360), pitch in
// [-90, 90], roll in (-180, 180].
EulerDeg eulerDegFromQuaternion(const AttitudeQuaternion& q);

}  // namespace spectramap
