#pragma once
// Where a cube's band centres run back: instruments with two spectrometers (EnMAP: VNIR to 1000 nm, then SWIR
// from 900 nm) list each one's bands in turn, so the wavelengths rise, drop at the overlap and rise again.
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace spectramap {

// Index ranges [first, last) over which the wavelengths do not fall: one for a single spectrometer, one per
// spectrometer where they overlap. Empty for no bands.
std::vector<std::pair<std::size_t, std::size_t>> increasingRuns(std::span<const double> wavelengthsNm);

// The pieces of one curve a plot draws as lines: each increasing run, cut where a value is not finite (a band
// left out, shown as a gap; the NaN points are in no piece) and where the wavelength step is more than three
// times both neighbouring steps (bands dropped from a library spectrum: no straight line across the
// water-vapour window). Without wavelengths (empty), the band index is the x axis and only the values cut.
std::vector<std::pair<std::size_t, std::size_t>> drawnRuns(std::span<const double> wavelengthsNm,
                                                           std::span<const double> values);

}  // namespace spectramap
