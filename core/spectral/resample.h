#pragma once
// Puts reference spectra onto a cube's bands. Where a target band's FWHM is known, its value is the source
// spectrum weighted by the band's Gaussian spectral response function
//     w(λ) = exp(-0.5 ((λ - c) / σ)^2),  σ = FWHM / (2 sqrt(2 ln 2)) = FWHM / 2.3548,
// integrated over the source samples with trapezoid weights and normalised by the integrated response;
// elsewhere (no FWHM, or a band narrower than the source sampling there) it is linearly interpolated.
//
// Rules, so nothing is ever silently invented:
//  - target bands outside the source range (before the first or past the last source wavelength by more than
//    half the end source step) are listed in outOfRangeBands and their values are NaN, never zero;
//  - NaN source values (bad values) are skipped: the Gaussian is normalised over the valid samples, linear
//    interpolation bridges to the nearest valid neighbours; a band with no valid sample near it is NaN and
//    listed in noDataBands;
//  - a spectrum already sampled at exactly the target band centres, in any order, is copied unchanged (a
//    pixel picked from the same cube must not be smoothed a second time);
//  - source wavelengths need not be in order: a spectrum from overlapping spectrometers (VNIR then SWIR, as
//    picked from an EnMAP cube) is put in wavelength order first, samples at one wavelength averaged; a
//    wavelength that is not a number is an Error. Target bands may come in any order (each is resampled on
//    its own), so spectra go onto such a cube's bands in the cube's band order.
#include <span>
#include <string>
#include <vector>

#include "spectral/spectrallibrary.h"

namespace spectramap {

struct ResampledSpectrum {
    std::vector<double> values;        // one per target band; NaN in the bands listed below
    std::vector<int> outOfRangeBands;  // target band indices outside the source wavelength range, increasing
    std::vector<int> noDataBands;      // inside the range, but only bad (NaN) source values there, increasing
};

// targetFwhmNm: empty, or one per target band (entries <= 0 or NaN: that band is interpolated linearly).
ResampledSpectrum resampleSpectrum(std::span<const double> sourceWavelengthsNm,
                                   std::span<const double> sourceValues,
                                   std::span<const double> targetWavelengthsNm,
                                   std::span<const double> targetFwhmNm = {});
ResampledSpectrum resampleSpectrum(const ReferenceSpectrum& source,
                                   const std::vector<double>& targetWavelengthsNm,
                                   const std::vector<double>& targetFwhmNm = {});

// One library class on the target bands.
struct ResampledClass {
    int id = 0;
    std::string name;
    Rgb8 colour;
    std::string valueUnit;                     // shared by all the class's spectra (mixing units is an Error)
    std::vector<std::vector<double>> spectra;  // one per reference spectrum, each one value per target band
    // Per band, the mean of the spectra that have a value there (NaN where none has); all NaN for a class
    // without spectra.
    std::vector<double> mean;
    std::vector<int> outOfRangeBands;  // bands where at least one of the class's spectra is out of range
    std::vector<int> noDataBands;      // bands where the mean is NaN for any reason
};

struct ResampledLibrary {
    std::vector<double> wavelengthsNm;    // the target band centres
    std::vector<ResampledClass> classes;  // in library order
};

// Resamples every spectrum of every class; an Error names the class and spectrum that failed.
ResampledLibrary resampleLibrary(const SpectralLibrary& library,
                                 const std::vector<double>& targetWavelengthsNm,
                                 const std::vector<double>& targetFwhmNm = {});

}  // namespace spectramap
