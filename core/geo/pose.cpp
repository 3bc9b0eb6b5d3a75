#include "geo/pose.h"

#include <cmath>
#include <numbers>

namespace spectramap {

double footprintSideM(double heightAglM, double fovDeg) {
    return 2.0 * heightAglM * std::tan(fovDeg * std::numbers::pi / 360.0);
}

}  // namespace spectramap
