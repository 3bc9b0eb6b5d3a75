#include "cube/falsergb.h"

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace spectramap {

int nearestBand(const std::vector<double>& wavelengthsNm, double wavelengthNm) {
    if (wavelengthsNm.empty()) throw Error("the cube has no wavelengths to choose a band by");
    int best = 0;
    for (int b = 1; b < static_cast<int>(wavelengthsNm.size()); ++b)
        if (std::abs(wavelengthsNm[b] - wavelengthNm) < std::abs(wavelengthsNm[best] - wavelengthNm))
            best = b;
    return best;
}

std::array<int, 3> falseRgbBands(const Cube& cube, const FalseRgbOptions& options) {
    if (options.bandIndices) {
        for (int b : *options.bandIndices)
            if (b < 0 || b >= cube.bands())
                throw Error("band " + std::to_string(b) + " does not exist (the cube has " +
                            std::to_string(cube.bands()) + " bands)");
        return *options.bandIndices;
    }
    if (cube.hasWavelengths()) {
        const auto& wl = cube.metadata().wavelengthsNm;
        return {nearestBand(wl, options.wavelengthsNm[0]), nearestBand(wl, options.wavelengthsNm[1]),
                nearestBand(wl, options.wavelengthsNm[2])};
    }
    const int last = cube.bands() - 1;
    return {last * 3 / 4, last / 2, last / 4};
}

namespace {

bool isValid(double v, const std::optional<double>& ignore) {
    return std::isfinite(v) && !(ignore && v == *ignore);
}

// Percentile bounds of one band over valid samples (exact, via nth_element on a copy of the band).
std::pair<double, double> stretchBounds(const Cube& cube, int band, double lowPercent, double highPercent) {
    std::vector<double> values;
    values.reserve(cube.pixelCount());
    const auto& ignore = cube.metadata().dataIgnoreValue;
    dispatchSampleType(cube.sampleType(), [&](auto tag) {
        using T = decltype(tag);
        const T* p = cube.samples<T>() + band;
        for (std::size_t i = 0; i < cube.pixelCount(); ++i, p += cube.bands())
            if (isValid(static_cast<double>(*p), ignore)) values.push_back(static_cast<double>(*p));
    });
    if (values.empty()) return {0.0, 1.0};
    auto at = [&](double percent) {
        const std::size_t k =
            static_cast<std::size_t>(std::clamp(percent / 100.0, 0.0, 1.0) * (values.size() - 1));
        std::nth_element(values.begin(), values.begin() + k, values.end());
        return values[k];
    };
    const double lo = at(lowPercent);
    const double hi = at(highPercent);
    return {lo, hi > lo ? hi : lo + 1.0};
}

}  // namespace

RgbImage renderFalseRgb(const Cube& cube, const FalseRgbOptions& options) {
    if (cube.empty()) throw Error("cannot render an empty cube");
    RgbImage image;
    image.width = cube.width();
    image.height = cube.height();
    image.bands = falseRgbBands(cube, options);
    image.rgb.resize(cube.pixelCount() * 3);
    const auto& ignore = cube.metadata().dataIgnoreValue;
    for (int channel = 0; channel < 3; ++channel) {
        const int band = image.bands[channel];
        // Not a structured binding: clang 14 (the sanitizer and fuzz builds) cannot capture those in lambdas.
        const std::pair<double, double> bounds =
            stretchBounds(cube, band, options.lowPercent, options.highPercent);
        const double lo = bounds.first, hi = bounds.second;
        const double scale = 255.0 / (hi - lo);
        dispatchSampleType(cube.sampleType(), [&](auto tag) {
            using T = decltype(tag);
            const T* p = cube.samples<T>() + band;
            std::uint8_t* out = image.rgb.data() + channel;
            for (std::size_t i = 0; i < cube.pixelCount(); ++i, p += cube.bands(), out += 3) {
                const double v = static_cast<double>(*p);
                *out = isValid(v, ignore)
                           ? static_cast<std::uint8_t>(std::clamp((v - lo) * scale, 0.0, 255.0) + 0.5)
                           : 0;
            }
        });
    }
    return image;
}

}  // namespace spectramap
