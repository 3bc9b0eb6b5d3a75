#include "flightlog/cameramounting.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "flightlog/angles.h"

namespace spectramap {

namespace {

using Eigen::AngleAxisd;
using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d rx(double deg) {
    return AngleAxisd(deg * kTrackDegToRad, Vector3d::UnitX()).toRotationMatrix();
}
Matrix3d ry(double deg) {
    return AngleAxisd(deg * kTrackDegToRad, Vector3d::UnitY()).toRotationMatrix();
}
Matrix3d rz(double deg) {
    return AngleAxisd(deg * kTrackDegToRad, Vector3d::UnitZ()).toRotationMatrix();
}

// CameraPose's rotation (forward, right, down -> NED): Rz(heading) * Rx(-roll) * Ry(pitch).
Matrix3d poseRotation(double headingDeg, double pitchDeg, double rollDeg) {
    return rz(headingDeg) * rx(-rollDeg) * ry(pitchDeg);
}

Matrix3d mountRotation(const CameraMounting& m) {
    return poseRotation(m.boresightYawDeg, m.boresightPitchDeg, m.boresightRollDeg);
}

// The inverse of poseRotation. Row 3 (down) of Rz*Rx(a)*Ry(p) is (-cos a sin p, sin a, cos a cos p); column 2
// is Rz * (0, cos a, sin a).
CameraAngles anglesOf(const Matrix3d& m) {
    CameraAngles a;
    const double sinA = std::clamp(m(2, 1), -1.0, 1.0);
    a.rollDeg = -std::asin(sinA) * kTrackRadToDeg;
    a.pitchDeg = std::atan2(-m(2, 0), m(2, 2)) * kTrackRadToDeg;
    a.headingDeg = wrap360Deg(std::atan2(-m(0, 1), m(1, 1)) * kTrackRadToDeg);
    return a;
}

}  // namespace

CameraAngles cameraAnglesOnBody(const AttitudeQuaternion& q, const CameraMounting& mounting) {
    const Matrix3d body = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
    return anglesOf(body * mountRotation(mounting));
}

CameraAngles cameraAnglesOnGimbal(double gimbalYawDeg, double gimbalPitchDeg, double gimbalRollDeg,
                                  const CameraMounting& mounting) {
    const Matrix3d gimbal = rz(gimbalYawDeg) * ry(gimbalPitchDeg) * rx(gimbalRollDeg);
    return anglesOf(gimbal * ry(90) * mountRotation(mounting));
}

AttitudeQuaternion attitudeFromEuler(double yawDeg, double pitchDeg, double rollDeg) {
    const Eigen::Quaterniond q(rz(yawDeg) * ry(pitchDeg) * rx(rollDeg));
    return {q.w(), q.x(), q.y(), q.z()};
}

}  // namespace spectramap
