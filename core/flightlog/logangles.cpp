#include "flightlog/logangles.h"

#include <algorithm>
#include <cmath>

#include "flightlog/angles.h"

namespace spectramap {

EulerDeg eulerDegFromQuaternion(const AttitudeQuaternion& q) {
    const double roll = std::atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y));
    const double pitch = std::asin(std::clamp(2 * (q.w * q.y - q.z * q.x), -1.0, 1.0));
    const double yaw = std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
    return {wrap360Deg(yaw * kTrackRadToDeg), pitch * kTrackRadToDeg, roll * kTrackRadToDeg};
}

}  // namespace spectramap
