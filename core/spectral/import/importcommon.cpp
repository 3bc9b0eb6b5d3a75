#include "spectral/import/importcommon.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numeric>

namespace spectramap {

std::optional<double> nanometresPerUnit(const std::string& unitText) {
    std::string unit = lowerCase(trimmed(unitText));
    // "wavelength (micrometers)" in ECOSTRESS headers: look at what is inside the parentheses.
    if (auto open = unit.find('('); open != std::string::npos) {
        auto close = unit.find(')', open);
        unit =
            trimmed(unit.substr(open + 1, close == std::string::npos ? std::string::npos : close - open - 1));
    }
    if (unit == "nm" || unit == "nanometer" || unit == "nanometers" || unit == "nanometre" ||
        unit == "nanometres")
        return 1.0;
    if (unit == "um" || unit == "\xc2\xb5m" || unit == "\xce\xbcm" || unit == "micrometer" ||
        unit == "micrometers" || unit == "micrometre" || unit == "micrometres" || unit == "micron" ||
        unit == "microns")
        return 1000.0;
    if (unit == "mm" || unit == "millimeter" || unit == "millimeters") return 1.0e6;
    return std::nullopt;
}

double guessNanometresPerUnit(const std::vector<double>& wavelengths) {
    const bool allSmall = std::all_of(wavelengths.begin(), wavelengths.end(),
                                      [](double w) { return !std::isfinite(w) || std::fabs(w) < 30.0; });
    return allSmall ? 1000.0 : 1.0;
}

double nanometresPerUnit(WavelengthUnit unit, const std::vector<double>& wavelengths) {
    switch (unit) {
        case WavelengthUnit::Nanometres:
            return 1.0;
        case WavelengthUnit::Micrometres:
            return 1000.0;
        case WavelengthUnit::Guess:
            break;
    }
    return guessNanometresPerUnit(wavelengths);
}

double toNanometres(double value, double factor) {
    if (factor == 1.0 || !std::isfinite(value)) return value;
    const double scaled = value * factor;
    const double rounded = std::round(scaled * 1e9) / 1e9;
    return std::fabs(rounded) < 1e6 ? rounded : scaled;  // beyond 1 mm the rounding would lose precision
}

void toNanometres(std::vector<double>& values, double factor) {
    for (double& v : values) v = toNanometres(v, factor);
}

double guessReflectanceScale(double maxAbsValue) {
    if (maxAbsValue > 200.0) return 1.0e-4;
    if (maxAbsValue > 2.5) return 0.01;
    return 1.0;
}

double maxAbsFinite(const std::vector<double>& values) {
    double maxAbs = 0;
    for (double v : values)
        if (std::isfinite(v)) maxAbs = std::max(maxAbs, std::fabs(v));
    return maxAbs;
}

ImportedSpectrum makeImportedSpectrum(std::string name, std::vector<double> wavelengthsNm,
                                      std::vector<double> fwhmNm, std::vector<double> values, double scale,
                                      const std::string& file, const std::string& valueUnit) {
    ImportedSpectrum imported;
    imported.name = std::move(name);
    ReferenceSpectrum& sp = imported.spectrum;
    if (scale != 1.0)
        for (double& v : values) v *= scale;
    sortByWavelength(wavelengthsNm, fwhmNm, values);
    sp.wavelengthsNm = std::move(wavelengthsNm);
    sp.fwhmNm = std::move(fwhmNm);
    sp.values = std::move(values);
    sp.valueUnit = valueUnit;
    sp.provenance.kind = Provenance::Kind::ImportedFile;
    sp.provenance.file = file;
    sp.provenance.record = imported.name;
    sp.provenance.scaleApplied = scale;
    return imported;
}

void sortByWavelength(std::vector<double>& wavelengthsNm, std::vector<double>& fwhmNm,
                      std::vector<double>& values) {
    bool hasFwhm = fwhmNm.size() == wavelengthsNm.size() && !fwhmNm.empty();
    // A sample without a wavelength cannot be placed anywhere: drop it.
    for (std::size_t i = wavelengthsNm.size(); i-- > 0;) {
        if (std::isfinite(wavelengthsNm[i])) continue;
        wavelengthsNm.erase(wavelengthsNm.begin() + static_cast<std::ptrdiff_t>(i));
        values.erase(values.begin() + static_cast<std::ptrdiff_t>(i));
        if (hasFwhm) fwhmNm.erase(fwhmNm.begin() + static_cast<std::ptrdiff_t>(i));
    }
    const std::size_t n = wavelengthsNm.size();
    hasFwhm = hasFwhm && n > 0;
    bool increasing = true;
    for (std::size_t i = 1; i < n && increasing; ++i) increasing = wavelengthsNm[i] > wavelengthsNm[i - 1];
    if (increasing) return;

    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return wavelengthsNm[a] < wavelengthsNm[b]; });
    std::vector<double> wl, fw, val;
    for (std::size_t k = 0; k < n;) {
        std::size_t end = k;
        double sum = 0, fwhmSum = 0;
        int valid = 0;
        while (end < n && wavelengthsNm[order[end]] == wavelengthsNm[order[k]]) {
            const double v = values[order[end]];
            if (!std::isnan(v)) {
                sum += v;
                ++valid;
            }
            if (hasFwhm) fwhmSum += fwhmNm[order[end]];
            ++end;
        }
        wl.push_back(wavelengthsNm[order[k]]);
        val.push_back(valid > 0 ? sum / valid : std::nan(""));
        if (hasFwhm) fw.push_back(fwhmSum / static_cast<double>(end - k));
        k = end;
    }
    wavelengthsNm = std::move(wl);
    values = std::move(val);
    if (hasFwhm) fwhmNm = std::move(fw);
}

}  // namespace spectramap
