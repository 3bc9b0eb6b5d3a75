#include "calibrate/radiometriccalibration.h"

#include <cmath>
#include <limits>

#include "util/error.h"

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
}

void RadiometricCalibration::checkBands(const Cube& cube, const std::string& what) const {
    if (cube.bands() != bands())
        throw Error(what + " has " + std::to_string(cube.bands()) + " bands, the calibration " +
                    std::to_string(bands()));
}

double RadiometricCalibration::reflectance(int band, double dn, std::optional<double> integrationMs) const {
    double scale = 1.0;
    if (referenceIntegrationMs) {
        if (!integrationMs || !(*integrationMs > 0))
            throw Error("the calibration scales by exposure, but the frame has no integration time");
        scale = *referenceIntegrationMs / *integrationMs;
    }
    return gain[band] * (dn - darkDn[band]) * scale + offset[band];
}

Cube RadiometricCalibration::apply(const Cube& raw, std::optional<double> integrationMs) const {
    validate();
    checkBands(raw, "the cube");
    double scale = 1.0;
    if (referenceIntegrationMs) {
        if (!integrationMs || !(*integrationMs > 0))
            throw Error("the calibration scales by exposure, but the frame has no integration time");
        scale = *referenceIntegrationMs / *integrationMs;
    }
    Cube out(raw.height(), raw.width(), raw.bands(), SampleType::Float32, false);
    out.metadata() = raw.metadata();
    out.metadata().dataIgnoreValue.reset();
    const int bands = raw.bands();
    std::vector<float> a(bands), c(bands);
    for (int b = 0; b < bands; ++b) {
        a[b] = static_cast<float>(gain[b] * scale);
        c[b] = static_cast<float>(offset[b] - gain[b] * scale * darkDn[b]);
    }
    const std::optional<double> ignore = raw.metadata().dataIgnoreValue;
    float* dst = out.samples<float>();
    for (int y = 0; y < raw.height(); ++y)
        for (int x = 0; x < raw.width(); ++x) {
            float* pixel = dst + (static_cast<std::size_t>(y) * raw.width() + x) * bands;
            for (int b = 0; b < bands; ++b) {
                const double v = raw.sample(x, y, b);
                pixel[b] = ignore && v == *ignore ? std::numeric_limits<float>::quiet_NaN()
                                                  : a[b] * static_cast<float>(v) + c[b];
            }
        }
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
