#include "spectral/resample.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "spectral/import/importcommon.h"
#include "util/error.h"

namespace spectramap {

namespace {

constexpr double kFwhmPerSigma = 2.354820045030949;  // 2 sqrt(2 ln 2)
// The response is summed out to this many sigma: the weight left beyond it (2e-9 of the total) is immaterial.
constexpr double kGaussianReachSigma = 6.0;
// A band whose response falls mostly on bad values says nothing about the spectrum there.
constexpr double kMinValidResponseFraction = 0.5;

double nanValue() {
    return std::numeric_limits<double>::quiet_NaN();
}

std::string nm(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g nm", value);
    return buffer;
}

void checkSource(std::span<const double> wl, std::span<const double> values) {
    if (wl.size() != values.size())
        throw Error("the source spectrum has " + std::to_string(wl.size()) + " wavelengths but " +
                    std::to_string(values.size()) + " values");
    for (std::size_t i = 0; i < wl.size(); ++i)
        if (!std::isfinite(wl[i]))
            throw Error("the source spectrum's wavelength " + std::to_string(i + 1) + " is not a number");
}

bool strictlyIncreasing(std::span<const double> wl) {
    for (std::size_t i = 1; i < wl.size(); ++i)
        if (!(wl[i] > wl[i - 1])) return false;
    return true;
}

bool sameWavelength(double a, double b) {
    return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(a));
}

// Where the source samples exactly the target band centres, in any order (a pixel of a cube whose bands
// overlap, exported and read back in wavelength order): the source sample of each target band.
std::optional<std::vector<std::size_t>> sameBands(std::span<const double> source,
                                                  std::span<const double> target) {
    if (source.size() != target.size()) return std::nullopt;
    std::vector<std::size_t> identity(source.size());
    std::iota(identity.begin(), identity.end(), std::size_t{0});
    if (std::equal(source.begin(), source.end(), target.begin(), sameWavelength)) return identity;
    const auto byWavelength = [](std::span<const double> wl) {
        std::vector<std::size_t> order(wl.size());
        std::iota(order.begin(), order.end(), std::size_t{0});
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return wl[a] < wl[b]; });
        return order;
    };
    const std::vector<std::size_t> s = byWavelength(source), t = byWavelength(target);
    std::vector<std::size_t> sourceOf(target.size());
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (!sameWavelength(source[s[k]], target[t[k]])) return std::nullopt;
        // Two target bands at one wavelength could take either sample: not a plain copy.
        if (k > 0 && sameWavelength(target[t[k]], target[t[k - 1]])) return std::nullopt;
        sourceOf[t[k]] = s[k];
    }
    return sourceOf;
}

// Linear interpolation between the nearest valid samples either side of c; at the ends of the range (within
// the half-step tolerance) the end sample is used.
double linearAt(std::span<const double> wl, std::span<const double> v, double c) {
    const std::size_t n = wl.size();
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(wl.begin(), wl.end(), c) - wl.begin());
    std::ptrdiff_t left = static_cast<std::ptrdiff_t>(k) - 1;  // last sample with wl <= c
    while (left >= 0 && std::isnan(v[static_cast<std::size_t>(left)])) --left;
    std::size_t right = k;  // first sample with wl > c
    while (right < n && std::isnan(v[right])) ++right;

    const bool hasLeft = left >= 0, hasRight = right < n;
    if (hasLeft && wl[static_cast<std::size_t>(left)] == c) return v[static_cast<std::size_t>(left)];
    if (hasLeft && hasRight) {
        const std::size_t l = static_cast<std::size_t>(left);
        const double t = (c - wl[l]) / (wl[right] - wl[l]);
        return v[l] + t * (v[right] - v[l]);
    }
    // One side only: accept the nearest valid sample if it is within half a source step of c.
    const std::size_t nearest = hasLeft ? static_cast<std::size_t>(left) : right;
    if (!hasLeft && !hasRight) return nanValue();
    const double step = nearest + 1 < n ? wl[nearest + 1] - wl[nearest] : wl[nearest] - wl[nearest - 1];
    return std::fabs(c - wl[nearest]) <= 0.5 * step ? v[nearest] : nanValue();
}

double gaussianAt(std::span<const double> wl, std::span<const double> v, double c, double fwhm) {
    const std::size_t n = wl.size();
    const double sigma = fwhm / kFwhmPerSigma;
    const double reach = kGaussianReachSigma * sigma;
    const auto first =
        static_cast<std::size_t>(std::lower_bound(wl.begin(), wl.end(), c - reach) - wl.begin());
    const auto last =
        static_cast<std::size_t>(std::upper_bound(wl.begin(), wl.end(), c + reach) - wl.begin());
    double weighted = 0, validWeight = 0, totalWeight = 0;
    for (std::size_t i = first; i < last; ++i) {
        // Trapezoid rule on an uneven grid: each sample stands for half of each neighbouring interval.
        const double width = 0.5 * (wl[std::min(i + 1, n - 1)] - wl[i == 0 ? 0 : i - 1]);
        const double z = (wl[i] - c) / sigma;
        const double w = std::exp(-0.5 * z * z) * width;
        totalWeight += w;
        if (std::isnan(v[i])) continue;
        weighted += w * v[i];
        validWeight += w;
    }
    if (!(validWeight > 0) || validWeight < kMinValidResponseFraction * totalWeight) return nanValue();
    return weighted / validWeight;
}

}  // namespace

ResampledSpectrum resampleSpectrum(std::span<const double> sourceWavelengthsNm,
                                   std::span<const double> sourceValues,
                                   std::span<const double> targetWavelengthsNm,
                                   std::span<const double> targetFwhmNm) {
    checkSource(sourceWavelengthsNm, sourceValues);
    if (!targetFwhmNm.empty() && targetFwhmNm.size() != targetWavelengthsNm.size())
        throw Error("the target has " + std::to_string(targetWavelengthsNm.size()) + " band centres but " +
                    std::to_string(targetFwhmNm.size()) + " FWHM entries");

    ResampledSpectrum result;
    result.values.assign(targetWavelengthsNm.size(), nanValue());
    // Before any reordering: a pixel of a cube whose bands overlap, put back on that cube, stays as it was.
    if (const auto sourceOf = sameBands(sourceWavelengthsNm, targetWavelengthsNm)) {
        for (std::size_t b = 0; b < sourceOf->size(); ++b) {
            result.values[b] = sourceValues[(*sourceOf)[b]];
            if (std::isnan(result.values[b])) result.noDataBands.push_back(static_cast<int>(b));
        }
        return result;
    }
    // A spectrum from overlapping spectrometers (VNIR then SWIR) or one running from long to short: in
    // wavelength order, with samples at one wavelength averaged, as the importers store spectra.
    std::vector<double> sortedWl, sortedValues, noFwhm;
    if (!strictlyIncreasing(sourceWavelengthsNm)) {
        sortedWl.assign(sourceWavelengthsNm.begin(), sourceWavelengthsNm.end());
        sortedValues.assign(sourceValues.begin(), sourceValues.end());
        sortByWavelength(sortedWl, noFwhm, sortedValues);
        sourceWavelengthsNm = sortedWl;
        sourceValues = sortedValues;
    }
    if (sourceWavelengthsNm.size() < 2)
        throw Error("a spectrum needs at least two samples (at distinct wavelengths) to be resampled");

    const auto& wl = sourceWavelengthsNm;
    const std::size_t n = wl.size();

    const double lowest = wl[0] - 0.5 * (wl[1] - wl[0]);
    const double highest = wl[n - 1] + 0.5 * (wl[n - 1] - wl[n - 2]);
    for (std::size_t b = 0; b < targetWavelengthsNm.size(); ++b) {
        const double c = targetWavelengthsNm[b];
        if (!std::isfinite(c) || c < lowest || c > highest) {
            result.outOfRangeBands.push_back(static_cast<int>(b));
            continue;
        }
        // The source step where the band sits: a Gaussian narrower than it would fall between samples.
        const auto k = static_cast<std::size_t>(std::upper_bound(wl.begin(), wl.end(), c) - wl.begin());
        const std::size_t hi = std::clamp<std::size_t>(k, 1, n - 1);
        const double localStep = wl[hi] - wl[hi - 1];
        const double fwhm = targetFwhmNm.empty() ? 0.0 : targetFwhmNm[b];
        const bool gaussian = std::isfinite(fwhm) && fwhm > 0 && fwhm >= localStep;
        const double value = gaussian ? gaussianAt(wl, sourceValues, c, fwhm) : linearAt(wl, sourceValues, c);
        result.values[b] = value;
        if (std::isnan(value)) result.noDataBands.push_back(static_cast<int>(b));
    }
    return result;
}

ResampledSpectrum resampleSpectrum(const ReferenceSpectrum& source,
                                   const std::vector<double>& targetWavelengthsNm,
                                   const std::vector<double>& targetFwhmNm) {
    if (source.wavelengthsNm.empty())
        throw Error("the spectrum has no wavelengths, so it cannot be resampled");
    return resampleSpectrum(source.wavelengthsNm, source.values, targetWavelengthsNm, targetFwhmNm);
}

ResampledLibrary resampleLibrary(const SpectralLibrary& library,
                                 const std::vector<double>& targetWavelengthsNm,
                                 const std::vector<double>& targetFwhmNm) {
    ResampledLibrary out;
    out.wavelengthsNm = targetWavelengthsNm;
    const std::size_t bands = targetWavelengthsNm.size();
    for (const SpectralClass& cls : library.classes()) {
        ResampledClass rc;
        rc.id = cls.id;
        rc.name = cls.name;
        rc.colour = cls.colour;
        std::vector<bool> outOfRange(bands, false);
        for (std::size_t s = 0; s < cls.spectra.size(); ++s) {
            const ReferenceSpectrum& spectrum = cls.spectra[s];
            if (s == 0) {
                rc.valueUnit = spectrum.valueUnit;
            } else if (spectrum.valueUnit != rc.valueUnit) {
                // Averaging reflectance with raw DN would give a reference that matches nothing.
                throw Error("class \"" + cls.name + "\" mixes value units \"" + rc.valueUnit + "\" and \"" +
                            spectrum.valueUnit + "\"");
            }
            ResampledSpectrum r;
            try {
                r = resampleSpectrum(spectrum, targetWavelengthsNm, targetFwhmNm);
            } catch (const Error& e) {
                throw Error("class \"" + cls.name + "\", spectrum " + std::to_string(s + 1) + ": " +
                            e.what());
            }
            for (int b : r.outOfRangeBands) outOfRange[static_cast<std::size_t>(b)] = true;
            rc.spectra.push_back(std::move(r.values));
        }

        rc.mean.assign(bands, nanValue());
        for (std::size_t b = 0; b < bands; ++b) {
            double sum = 0;
            int count = 0;
            for (const auto& values : rc.spectra)
                if (!std::isnan(values[b])) {
                    sum += values[b];
                    ++count;
                }
            if (count > 0) rc.mean[b] = sum / count;
            if (outOfRange[b]) rc.outOfRangeBands.push_back(static_cast<int>(b));
            if (count == 0) rc.noDataBands.push_back(static_cast<int>(b));
        }
        out.classes.push_back(std::move(rc));
    }
    return out;
}

}  // namespace spectramap
