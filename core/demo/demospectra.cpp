#include "demo/demospectra.h"

#include <cmath>
#include <numbers>

#include "demo/demoflight.h"
#include "demo/demonoise.h"
#include "demo/demopanels.h"
#include "demo/materialmodels.h"

namespace spectramap::demo_spectra {

namespace {

constexpr double kGainDn = 400.0;      // DN of a white reflector at the brightest band, nominal sun
constexpr float kNoiseSigmaDn = 1.5f;  // sensor noise (read + shot, lumped)

// Sun spectrum times sensor response, relative: peaks in the red, falls toward the UV and the silicon NIR
// edge.
double illuminationShape(double wavelengthNm) {
    const double z = (wavelengthNm - 620.0) / 260.0;
    return 0.55 + 0.45 * std::exp(-z * z);
}

}  // namespace

const std::vector<float>& noiseTable() {
    static const std::vector<float> table = [] {
        std::vector<float> values(kGaussianTableSize + kMaxBands);
        for (std::size_t i = 0; i < values.size(); i += 2) {
            // Box-Muller on hashed uniforms (never 0, so the log is finite).
            const double u1 = (demo_noise::unit(demo_noise::hash(0x6a09e667ull, i)) * (1.0 - 1e-12)) + 1e-12;
            const double u2 = demo_noise::unit(demo_noise::hash(0xbb67ae85ull, i));
            const double r = kNoiseSigmaDn * std::sqrt(-2.0 * std::log(u1));
            values[i] = static_cast<float>(r * std::cos(2 * std::numbers::pi * u2));
            values[i + 1] = static_cast<float>(r * std::sin(2 * std::numbers::pi * u2));
        }
        return values;
    }();
    return table;
}

std::vector<float> skyLightFactor(int bands) {
    std::vector<float> factor(bands);
    const std::vector<double> centres = demoBandCentresNm(bands);
    for (int b = 0; b < bands; ++b) factor[b] = static_cast<float>(0.3 * std::pow(centres[b] / 500.0, -1.5));
    return factor;
}

namespace {

SpectralTables materialTables(int bands, int rows, double (*scaleAt)(double wavelengthNm)) {
    SpectralTables t;
    t.bands = bands;
    t.base.assign(static_cast<std::size_t>(rows) * bands, 0.f);
    t.delta.assign(t.base.size(), 0.f);
    const auto centres = demoBandCentresNm(bands);
    const double fwhm = demoBandFwhmNm(bands);
    for (const MaterialModel& m : demoMaterials()) {
        for (int b = 0; b < bands; ++b) {
            const double scale = scaleAt(centres[b]);
            const double r0 = m.bandReflectance(centres[b], fwhm, 0.0);
            const double r1 = m.bandReflectance(centres[b], fwhm, 1.0);
            t.base[static_cast<std::size_t>(m.classId) * bands + b] = static_cast<float>(r0 * scale);
            t.delta[static_cast<std::size_t>(m.classId) * bands + b] = static_cast<float>((r1 - r0) * scale);
        }
    }
    return t;
}

}  // namespace

SpectralTables buildTables(int bands) {
    return materialTables(bands, kDemoMaterialCount + 1,
                          [](double nm) { return kGainDn * illuminationShape(nm); });
}

SpectralTables buildReflectanceTables(int bands) {
    SpectralTables t = materialTables(bands, kDemoTableRows, [](double) { return 1.0; });
    // The panels seen through the same band responses (their spectra are flat or nearly).
    const MaterialModel white{kDemoWhitePanel, "white panel", "", {}, [](double nm, double) {
                                  return demoPanelReflectance(kDemoWhitePanel, nm);
                              }};
    const MaterialModel grey{kDemoGreyPanel, "grey panel", "", {}, [](double nm, double) {
                                 return demoPanelReflectance(kDemoGreyPanel, nm);
                             }};
    const auto centres = demoBandCentresNm(bands);
    const double fwhm = demoBandFwhmNm(bands);
    for (const MaterialModel* m : {&white, &grey})
        for (int b = 0; b < bands; ++b)
            t.base[static_cast<std::size_t>(m->classId) * bands + b] =
                static_cast<float>(m->bandReflectance(centres[b], fwhm));
    return t;
}

}  // namespace spectramap::demo_spectra
