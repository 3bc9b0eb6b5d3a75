#include "util/rastersize.h"

#include <cstdio>

#include "util/error.h"

namespace spectramap {

void checkRasterCells(double width, double height, const std::string& what) {
    if (!(width >= 1 && height >= 1)) throw Error(what + ": the grid is empty");
    if (width * height > kMaxRasterCells) {
        char text[200];
        std::snprintf(text, sizeof text, ": %.0f x %.0f cells, more than the %.0f million a grid may have",
                      width, height, kMaxRasterCells / 1e6);
        throw Error(what + text);
    }
}

}  // namespace spectramap
