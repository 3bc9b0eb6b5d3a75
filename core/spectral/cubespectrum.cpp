#include "spectral/cubespectrum.h"

#include <cmath>
#include <limits>

#include "util/error.h"

namespace spectramap {

namespace {
void checkBands(std::size_t values, const BandMask& mask) {
    if (static_cast<int>(values) != mask.bands())
        throw Error("a spectrum of " + std::to_string(values) + " values for a band mask of " +
                    std::to_string(mask.bands()) + " bands");
}
}  // namespace

bool holdsDataInKeptBands(const std::vector<double>& values, const Cube& cube, const BandMask& mask) {
    checkBands(values.size(), mask);
    const std::optional<double> ignore = cube.metadata().dataIgnoreValue;
    for (int b = 0; b < mask.bands(); ++b)
        if (mask.kept(b) && (!std::isfinite(values[b]) || (ignore && values[b] == *ignore))) return false;
    return true;
}

std::vector<double> withLeftOutBandsAsNan(std::vector<double> values, const BandMask& mask) {
    checkBands(values.size(), mask);
    for (int b = 0; b < mask.bands(); ++b)
        if (!mask.kept(b)) values[b] = std::numeric_limits<double>::quiet_NaN();
    return values;
}

ReferenceSpectrum spectrumOfKeptBands(const Cube& cube, const BandMask& mask,
                                      const std::vector<double>& values) {
    checkBands(values.size(), mask);
    const auto& wavelengths = cube.metadata().wavelengthsNm;
    const auto& fwhm = cube.metadata().fwhmNm;
    const bool haveWavelengths = static_cast<int>(wavelengths.size()) == mask.bands();
    const bool haveFwhm = haveWavelengths && fwhm.size() == wavelengths.size();
    ReferenceSpectrum spectrum;
    for (int b = 0; b < mask.bands(); ++b) {
        if (!mask.kept(b)) continue;
        if (haveWavelengths) spectrum.wavelengthsNm.push_back(wavelengths[b]);
        if (haveFwhm) spectrum.fwhmNm.push_back(fwhm[b]);
        spectrum.values.push_back(values[b]);
    }
    spectrum.valueUnit = cube.sampleType() == SampleType::Float32 ? "data" : "DN";
    return spectrum;
}

}  // namespace spectramap
