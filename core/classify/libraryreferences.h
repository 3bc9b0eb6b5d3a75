#pragma once
// Turns a spectral library into the per-class references a classifier compares against, on a cube's bands.
#include <map>
#include <string>
#include <vector>

#include "classify/spectralclassifier.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

struct ReferenceReport {
    std::vector<std::string> warnings;  // unit mismatches, bands filled from neighbours, ...
};

// One reference per class: the mean of its spectra, each first put on the cube's bands (taken as they are
// when they already match the cube band for band; resampled by wavelength otherwise). Throws Error naming the
// class when that is impossible (no wavelengths on one side and a different band count, bands outside the
// spectrum's range, a class without spectra).
std::vector<ClassReference> referencesForCube(const SpectralLibrary& library, const Cube& cube,
                                              ReferenceReport* report = nullptr);

// Gives the references of the listed classes (by id) their own threshold.
void applyClassThresholds(std::vector<ClassReference>& references, const std::map<int, double>& thresholds);

}  // namespace spectramap
