#pragma once
// `bench --calibrated`: the radiometric calibration a frame gets as the pipeline's first stage, made up for
// the generated frame the way a flight's would be (a white reference over a dark reference), and the
// references in the calibrated unit.
#include <vector>

#include "classify/spectralclassifier.h"
#include "spectral/bandaffine.h"

namespace spectramap::cli {

// The affine map of a white-reference calibration (whiteReferenceCalibration) for a uint8 camera with
// `bands` bands: dark levels of 4-14 DN (so every shift is negative) and gains ten times apart across the
// bands.
BandAffine benchCalibration(int bands);

// The references as they look calibrated: y_b = scale_b r_b + shift_b.
std::vector<ClassReference> calibratedReferences(std::vector<ClassReference> references,
                                                 const BandAffine& map);

}  // namespace spectramap::cli
