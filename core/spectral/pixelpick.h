#pragma once
// The spectrum a click gives: one pixel (the paper's pick) or the mean of the window of pixels around it.
// A window matters on calibrated frames: calibration scales each band by its gain, so the sensor's weak
// bands (the blue end, past 900 nm) carry noise many times that of the rest, and one pixel's spectrum carries
// it into the library (a 3 x 3 mean has a third of it).
#include <vector>

#include "cube/cube.h"
#include "spectral/bandmask.h"

namespace spectramap {

struct PixelPick {
    std::vector<double> values;  // per band, the mean over the pixels used; NaN in the bands left out
    int pixelsUsed = 0;          // pixels of the window inside the cube and holding data in every kept band
    BandMask mask;               // the bands the pick holds (spectrumOfKeptBands makes a reference of them)
};

// windowPx: odd, >= 1 (1: the pixel itself); the window is clipped to the cube. The cube's own band mask
// (its bbl and its empty bands: cubeDataBands) decides which bands count, or `mask` where the caller has it;
// pixels with a NaN, an infinite value or the data ignore value in a kept band are left out. Throws Error
// for an even or non-positive window, a pixel outside the cube, and a window without any pixel holding data.
PixelPick pickSpectrum(const Cube& cube, int x, int y, int windowPx = 1, const BandMask* mask = nullptr);

}  // namespace spectramap
