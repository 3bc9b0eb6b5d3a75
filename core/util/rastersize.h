#pragma once
// The bound on grids whose size follows from numbers in the input (a mosaic from the map's extent and a cell
// size, a rasterized map, a label raster's declared size): memory follows the work, not a typo.
#include <string>

namespace spectramap {

// The most cells such a grid may have: 2^30, 2 GiB of 16-bit labels.
inline constexpr double kMaxRasterCells = 1073741824.0;

// Throws Error("<what>: W x H cells, more than the 1074 million a grid may have") unless width and height
// are at least 1 and width * height is within the limit. In doubles, so a size computed from a huge extent
// is checked before it is cast to int.
void checkRasterCells(double width, double height, const std::string& what);

}  // namespace spectramap
