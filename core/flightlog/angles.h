#pragma once
// Angles as the track handles them: degrees, headings clockwise from north in [0, 360), and interpolation
// along the shorter arc (359 -> 1 passes 0, never 180).
#include <cmath>

namespace spectramap {

constexpr double kTrackDegToRad = M_PI / 180.0;
constexpr double kTrackRadToDeg = 180.0 / M_PI;

// [0, 360)
inline double wrap360Deg(double angleDeg) {
    double a = std::fmod(angleDeg, 360.0);
    if (a < 0) a += 360.0;
    return a >= 360.0 ? 0.0 : a;
}

// (-180, 180]
inline double wrap180Deg(double angleDeg) {
    double a = wrap360Deg(angleDeg);
    return a > 180.0 ? a - 360.0 : a;
}

// a + f * (b - a) along the shorter arc, in [0, 360). f in [0, 1].
inline double interpolateHeadingDeg(double aDeg, double bDeg, double f) {
    return wrap360Deg(aDeg + f * wrap180Deg(bDeg - aDeg));
}

// The same for signed angles (gimbal pitch and roll): the shorter arc, in (-180, 180].
inline double interpolateSignedAngleDeg(double aDeg, double bDeg, double f) {
    return wrap180Deg(aDeg + f * wrap180Deg(bDeg - aDeg));
}

}  // namespace spectramap
