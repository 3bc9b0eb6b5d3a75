#include "calibrate/radiometriccalibration.h"

#include <cmath>
#include <limits>

#include "util/error.h"
#include "util/jsontext.h"

namespace spectramap {

namespace {

double saturationDn(SampleType type) {
    switch (type) {
        case SampleType::UInt8:
            return 255.0;
        case SampleType::UInt16:
            return 65535.0;
        case SampleType::Int16:
            return 32767.0;
        case SampleType::Float32:
            return std::numeric_limits<double>::infinity();
    }
    return std::numeric_limits<double>::infinity();
}

// Accumulates the mean over pixels, leaving out saturated and no-data pixels.
PanelMean meanOver(const Cube& cube, int x0, int y0, int width, int height) {
    const int bands = cube.bands();
    const double saturated = saturationDn(cube.sampleType());
    const std::optional<double> ignore = cube.metadata().dataIgnoreValue;
    PanelMean out;
    out.meanDn.assign(bands, 0.0);
    std::vector<double> spectrum(bands);
    for (int y = y0; y < y0 + height; ++y)
        for (int x = x0; x < x0 + width; ++x) {
            bool isSaturated = false, noData = false;
            for (int b = 0; b < bands; ++b) {
                spectrum[b] = cube.sample(x, y, b);
                isSaturated |= spectrum[b] >= saturated;
                noData |= !std::isfinite(spectrum[b]) || (ignore && spectrum[b] == *ignore);
            }
            if (noData) continue;
            if (isSaturated) {
                ++out.saturatedPixels;
                continue;
            }
            for (int b = 0; b < bands; ++b) out.meanDn[b] += spectrum[b];
            ++out.pixels;
        }
    if (out.pixels == 0)
        throw Error("no usable pixel to average (" + std::to_string(out.saturatedPixels) + " saturated of " +
                    std::to_string(static_cast<long long>(width) * height) + ")");
    for (double& v : out.meanDn) v /= out.pixels;
    return out;
}

void checkPerBand(const std::vector<double>& values, std::size_t bands, const char* what) {
    if (values.size() != bands)
        throw Error(std::string("the calibration's ") + what + " has " + std::to_string(values.size()) +
                    " values for " + std::to_string(bands) + " bands");
    std::vector<int> bad;
    for (std::size_t b = 0; b < values.size(); ++b)
        if (!std::isfinite(values[b])) bad.push_back(static_cast<int>(b));
    if (!bad.empty())
        throw Error(std::string("the calibration's ") + what + " is not finite in " + bandList(bad));
}

}  // namespace

std::string bandList(const std::vector<int>& bands, std::size_t limit) {
    std::string text = bands.size() == 1 ? "band " : "bands ";
    for (std::size_t i = 0; i < bands.size() && i < limit; ++i)
        text += (i ? ", " : "") + std::to_string(bands[i]);
    if (bands.size() > limit) text += " and " + std::to_string(bands.size() - limit) + " more";
    return text;
}

void RadiometricCalibration::validate() const {
    if (gain.empty()) throw Error("the calibration has no bands");
    checkPerBand(darkDn, gain.size(), "dark level");
    checkPerBand(gain, gain.size(), "gain");
    checkPerBand(offset, gain.size(), "offset");
    if (referenceIntegrationMs && !(*referenceIntegrationMs > 0 && std::isfinite(*referenceIntegrationMs)))
        throw Error("the calibration's reference integration time must be a positive number of milliseconds");
    for (std::size_t i = 0; i < illumination.size(); ++i) {
        const IlluminationSample& sample = illumination[i];
        const std::string where = "the illumination of frame " + std::to_string(sample.frameId);
        checkPerBand(sample.relative, gain.size(), where.c_str());
        for (double v : sample.relative)
            if (!(v > 0)) throw Error("the calibration's " + where + " is not positive in every band");
        if (i > 0 && sample.timeUtcMs < illumination[i - 1].timeUtcMs)
            throw Error("the calibration's illumination samples are not in time order");
    }
}

std::vector<double> RadiometricCalibration::lightAt(std::optional<std::int64_t> timeUtcMs) const {
    if (illumination.empty() || !timeUtcMs) return std::vector<double>(gain.size(), 1.0);
    const IlluminationSample* nearest = &illumination.front();
    for (const IlluminationSample& sample : illumination)
        if (std::llabs(sample.timeUtcMs - *timeUtcMs) < std::llabs(nearest->timeUtcMs - *timeUtcMs))
            nearest = &sample;
    return nearest->relative;
}

void RadiometricCalibration::checkBands(const Cube& cube, const std::string& what) const {
    if (cube.bands() != bands())
        throw Error(what + " has " + std::to_string(cube.bands()) + " bands, the calibration " +
                    std::to_string(bands()));
}

double RadiometricCalibration::exposureScale(std::optional<double> integrationMs) const {
    if (!referenceIntegrationMs) return 1.0;
    if (!integrationMs || !(*integrationMs > 0) || !std::isfinite(*integrationMs))
        throw Error("the calibration scales by exposure (reference " + json::number(*referenceIntegrationMs) +
                    " ms), but the frame has no integration time");
    return *referenceIntegrationMs / *integrationMs;
}

double RadiometricCalibration::reflectance(int band, double dn, std::optional<double> integrationMs) const {
    return gain[band] * (dn - darkDn[band]) * exposureScale(integrationMs) + offset[band];
}


BandAffine RadiometricCalibration::affineFor(std::optional<double> integrationMs,
                                             std::optional<std::int64_t> timeUtcMs) const {
    const double scale = exposureScale(integrationMs);
    const std::vector<double> light = lightAt(timeUtcMs);
    BandAffine map;
    map.scale.resize(gain.size());
    map.shift.resize(gain.size());
    for (std::size_t b = 0; b < gain.size(); ++b) {
        map.scale[b] = gain[b] * scale / light[b];
        map.shift[b] = offset[b] - map.scale[b] * darkDn[b];
    }
    return map;
}

Cube RadiometricCalibration::apply(const Cube& raw, std::optional<double> integrationMs,
                                   std::optional<std::int64_t> timeUtcMs) const {
    validate();
    checkBands(raw, "the cube");
    return applyBandAffine(raw, affineFor(integrationMs, timeUtcMs));
}

Cube applyBandAffine(const Cube& raw, const BandAffine& map) {
    const int bands = raw.bands();
    if (map.bands() != bands || static_cast<int>(map.shift.size()) != bands)
        throw Error("the calibration has " + std::to_string(map.bands()) + " bands, the cube " +
                    std::to_string(bands));
    Cube out(raw.height(), raw.width(), bands, SampleType::Float32, false);
    out.metadata() = raw.metadata();
    out.metadata().dataIgnoreValue.reset();
    std::vector<float> a(bands), c(bands);
    for (int b = 0; b < bands; ++b) {
        a[b] = static_cast<float>(map.scale[b]);
        c[b] = static_cast<float>(map.shift[b]);
    }
    const std::optional<double> ignore = raw.metadata().dataIgnoreValue;
    constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
    float* dst = out.samples<float>();
    dispatchSampleType(raw.sampleType(), [&](auto tag) {
        using T = decltype(tag);
        const T* src = raw.samples<T>();
        for (std::size_t i = 0; i < raw.pixelCount(); ++i) {
            const T* in = src + i * bands;
            float* pixel = dst + i * bands;
            // A no-data pixel stays no data (all NaN), as a classifier skips a pixel with any NaN.
            bool noData = false;
            if (ignore)
                for (int b = 0; b < bands; ++b) noData |= static_cast<double>(in[b]) == *ignore;
            for (int b = 0; b < bands; ++b)
                pixel[b] = noData ? kNaN : a[b] * static_cast<float>(in[b]) + c[b];
        }
    });
    return out;
}

std::vector<double> darkReference(const Cube& darkCube) {
    if (darkCube.empty()) throw Error("the dark reference has no pixels");
    return cubeMean(darkCube).meanDn;
}

PanelMean panelMean(const Cube& frame, const PixelRect& r) {
    if (r.width <= 0 || r.height <= 0) throw Error("the panel rectangle is empty");
    if (r.x < 0 || r.y < 0 || r.x + r.width > frame.width() || r.y + r.height > frame.height())
        throw Error("the panel rectangle " + std::to_string(r.x) + "," + std::to_string(r.y) + " " +
                    std::to_string(r.width) + " x " + std::to_string(r.height) + " px is not inside the " +
                    std::to_string(frame.width()) + " x " + std::to_string(frame.height()) + " px frame");
    try {
        return meanOver(frame, r.x, r.y, r.width, r.height);
    } catch (const Error& e) {
        throw Error(std::string("the panel: ") + e.what());
    }
}

PanelMean cubeMean(const Cube& cube) {
    if (cube.empty()) throw Error("the cube has no pixels");
    return meanOver(cube, 0, 0, cube.width(), cube.height());
}

RadiometricCalibration whiteReferenceCalibration(const std::vector<double>& darkDn,
                                                 const std::vector<double>& whiteMeanDn,
                                                 const std::vector<double>& panelReflectance,
                                                 std::optional<double> referenceIntegrationMs) {
    const std::size_t bands = whiteMeanDn.size();
    if (darkDn.size() != bands || panelReflectance.size() != bands)
        throw Error("the white reference has " + std::to_string(bands) + " bands, the dark reference " +
                    std::to_string(darkDn.size()) + " and the panel reflectance " +
                    std::to_string(panelReflectance.size()));
    std::vector<int> notAboveDark, noReflectance;
    RadiometricCalibration c;
    c.darkDn = darkDn;
    c.gain.resize(bands);
    c.offset.assign(bands, 0.0);
    c.referenceIntegrationMs = referenceIntegrationMs;
    for (std::size_t b = 0; b < bands; ++b) {
        const double signal = whiteMeanDn[b] - darkDn[b];
        if (!(signal > 0)) notAboveDark.push_back(static_cast<int>(b));
        if (!(panelReflectance[b] > 0) || !std::isfinite(panelReflectance[b]))
            noReflectance.push_back(static_cast<int>(b));
        c.gain[b] = signal > 0 ? panelReflectance[b] / signal : 0.0;
    }
    if (!notAboveDark.empty())
        throw Error("the white reference is at or below the dark level in " + bandList(notAboveDark));
    if (!noReflectance.empty())
        throw Error("the panel's reflectance is not a positive number in " + bandList(noReflectance));
    c.validate();
    return c;
}

}  // namespace spectramap
