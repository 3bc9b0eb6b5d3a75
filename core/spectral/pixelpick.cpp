#include "spectral/pixelpick.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "spectral/cubespectrum.h"
#include "util/error.h"

namespace spectramap {

PixelPick pickSpectrum(const Cube& cube, int x, int y, int windowPx, const BandMask* mask) {
    if (windowPx < 1 || windowPx % 2 == 0)
        throw Error("the pick window must be an odd number of pixels (1, 3, 5, ...), not " +
                    std::to_string(windowPx));
    if (x < 0 || y < 0 || x >= cube.width() || y >= cube.height())
        throw Error("pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                    std::to_string(cube.width()) + " x " + std::to_string(cube.height()) + " cube");
    const int half = windowPx / 2;
    PixelPick pick;
    pick.mask = mask ? *mask : cubeDataBands(cube);
    pick.values.assign(cube.bands(), 0.0);
    for (int py = std::max(0, y - half); py <= std::min(cube.height() - 1, y + half); ++py)
        for (int px = std::max(0, x - half); px <= std::min(cube.width() - 1, x + half); ++px) {
            const std::vector<double> s = cube.spectrumAsDouble(px, py);
            if (!holdsDataInKeptBands(s, cube, pick.mask)) continue;
            for (int b = 0; b < cube.bands(); ++b) pick.values[b] += s[b];
            ++pick.pixelsUsed;
        }
    if (pick.pixelsUsed == 0)
        throw Error("no pixel of the " + std::to_string(windowPx) + " x " + std::to_string(windowPx) +
                    " window around " + std::to_string(x) + "," + std::to_string(y) + " holds data");
    for (double& v : pick.values) v /= pick.pixelsUsed;
    pick.values = withLeftOutBandsAsNan(std::move(pick.values), pick.mask);
    return pick;
}

}  // namespace spectramap
