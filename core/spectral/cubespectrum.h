#pragma once
// A reference spectrum taken from a cube (a picked pixel, a window's mean, a class mean) holds the bands the
// cube has data in: the bands its bad band list marks bad and those without data in any pixel are dropped
// with their wavelengths, so a library picked on an EnMAP scene (six empty water-vapour bands) is usable
// and resamples onto any cube. The user's own exclusions (--exclude-nm, --bands) are not applied here: they
// are a choice of the classification, and the library keeps what was measured.
#include <string>
#include <vector>

#include "cube/cube.h"
#include "spectral/bandmask.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

// Whether a pixel's values hold data in every band the mask keeps (finite, not the data ignore value).
bool holdsDataInKeptBands(const std::vector<double>& values, const Cube& cube, const BandMask& mask);

// values (one per cube band) with the bands the mask leaves out set to NaN: what the spectral plot shows, a
// gap where the cube has no data.
std::vector<double> withLeftOutBandsAsNan(std::vector<double> values, const BandMask& mask);

// A spectrum of the kept bands: their wavelengths, FWHM (where the cube has one per band) and values;
// valueUnit "data" for a float cube, "DN" otherwise.
ReferenceSpectrum spectrumOfKeptBands(const Cube& cube, const BandMask& mask,
                                      const std::vector<double>& values);

}  // namespace spectramap
