#include "demo/rawcamera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "demo/demonoise.h"

namespace spectramap::demo_raw {

namespace {

constexpr std::uint64_t kCameraSeed = 0xc0ffee5ull;  // the dark signal belongs to the camera, not the scene
constexpr double kCloudTiltExponent = -0.35;         // under a cloud the light is bluer: (lambda / 600)^-0.35

double sigmoid(double z) {
    return 1.0 / (1.0 + std::exp(-z));
}

// Sun (a 5800 K black body, relative) times the silicon detector's quantum efficiency (rising through the
// blue, falling steeply past 860 nm where silicon turns transparent), unnormalised.
double rawResponse(double nm) {
    const double um = nm / 1000.0;
    const double sun = 1.0 / (std::pow(um, 5) * (std::exp(2.48 / um) - 1.0));  // hc / (k 5800 K) = 2.48 um
    const double silicon = 0.16 + 0.84 * sigmoid((nm - 475.0) / 14.0) * sigmoid((855.0 - nm) / 30.0) *
                                      (0.75 + 0.25 * std::clamp((nm - 450.0) / 350.0, 0.0, 1.0));
    return sun * silicon;
}

double peakResponse() {
    static const double peak = [] {
        double best = 0;
        for (double nm = 300; nm <= 1100; nm += 0.5) best = std::max(best, rawResponse(nm));
        return best;
    }();
    return peak;
}

}  // namespace

double sensorResponse(double wavelengthNm) {
    return rawResponse(wavelengthNm) / peakResponse();
}

std::vector<double> darkLevelDn(const std::vector<double>& wavelengthsNm) {
    std::vector<double> dark(wavelengthsNm.size());
    for (std::size_t b = 0; b < dark.size(); ++b) {
        // A smooth pattern over the detector's columns plus a per-band offset of its readout: 8-16 DN.
        const double smooth = 2.5 * std::sin(2 * std::numbers::pi * (wavelengthsNm[b] - 350.0) / 260.0 + 0.6);
        const double jitter = 1.4 * (2 * demo_noise::unit(demo_noise::hash(kCameraSeed, b)) - 1);
        dark[b] = std::clamp(12.0 + smooth + jitter, 8.0, 16.0);
    }
    return dark;
}

FrameLight planFrameLight(std::uint64_t seed, int frameIndex, int frameCount, double illumination) {
    FrameLight light;
    light.illumination = illumination;
    // i >= n/3 and i < 2n/3, in integers.
    if (3 * frameIndex >= frameCount && 3 * frameIndex < 2 * frameCount)
        light.cloudTransmittance = 0.45 + 0.15 * demo_noise::unit(demo_noise::hash(seed, 0xc10d, frameIndex));
    // The auto exposure keeps the scene's level where the light allows it.
    const double wantedMs = kReferenceIntegrationMs / (illumination * light.cloudTransmittance);
    light.integrationMs = std::round(std::min(wantedMs, kLongestIntegrationMs) * 10.0) / 10.0;
    return light;
}

std::vector<float> rawBandScale(const std::vector<double>& wavelengthsNm, const FrameLight& light) {
    std::vector<float> scale(wavelengthsNm.size());
    const double exposure = light.integrationMs / kReferenceIntegrationMs;
    for (std::size_t b = 0; b < scale.size(); ++b) {
        const double nm = wavelengthsNm[b];
        const double cloud =
            light.cloudy() ? light.cloudTransmittance * std::pow(nm / 600.0, kCloudTiltExponent) : 1.0;
        scale[b] =
            static_cast<float>(kFullScaleDn * sensorResponse(nm) * light.illumination * cloud * exposure);
    }
    return scale;
}

}  // namespace spectramap::demo_raw
