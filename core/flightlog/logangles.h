#pragma once
// Euler angles (yaw, pitch, roll: ZYX, aerospace, body to NED) to a quaternion and back, for the readers
// whose logs hold angles (ArduPilot ATT) or whose gimbal logs a quaternion (PX4).
namespace spectramap {

struct Quaternion {
    double w = 1, x = 0, y = 0, z = 0;
};
struct EulerDeg {
    double yawDeg = 0, pitchDeg = 0, rollDeg = 0;
};

Quaternion quaternionFromEulerDeg(double rollDeg, double pitchDeg, double yawDeg);
// Yaw in [0, 360), pitch in [-90, 90], roll in (-180, 180].
EulerDeg eulerDegFromQuaternion(const Quaternion& q);

}  // namespace spectramap
