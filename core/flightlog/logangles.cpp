#include "flightlog/logangles.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace spectramap {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}

Quaternion quaternionFromEulerDeg(double rollDeg, double pitchDeg, double yawDeg) {
    const double cr = std::cos(rollDeg / kDegPerRad / 2), sr = std::sin(rollDeg / kDegPerRad / 2);
    const double cp = std::cos(pitchDeg / kDegPerRad / 2), sp = std::sin(pitchDeg / kDegPerRad / 2);
    const double cy = std::cos(yawDeg / kDegPerRad / 2), sy = std::sin(yawDeg / kDegPerRad / 2);
    return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy};
}

EulerDeg eulerDegFromQuaternion(const Quaternion& q) {
    const double roll = std::atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y));
    const double pitch = std::asin(std::clamp(2 * (q.w * q.y - q.z * q.x), -1.0, 1.0));
    double yawDeg = std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)) * kDegPerRad;
    if (yawDeg < 0) yawDeg += 360;
    if (yawDeg >= 360) yawDeg -= 360;
    return {yawDeg, pitch * kDegPerRad, roll * kDegPerRad};
}

}  // namespace spectramap
