#pragma once
// What every synthetic frame is made of: the materials' band spectra under the demo's illumination and
// gain, in DN, and the sensor's noise and 8-bit quantisation. Shared by the demo flight and the textured
// benchmark scene, so both look like the same camera.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace spectramap::demo_spectra {

constexpr int kMaxBands = 2000;
constexpr std::size_t kGaussianTableSize = 1u << 16;

// Per-material band tables, already multiplied by the illumination shape and gain: DN of material m in band b
// at variant v is base[m][b] + v * delta[m][b].
struct SpectralTables {
    int bands = 0;
    // [material 0..7][band]; material 0 unused.
    std::vector<float> base, delta;
    const float* baseOf(int m) const { return base.data() + static_cast<std::size_t>(m) * bands; }
    const float* deltaOf(int m) const { return delta.data() + static_cast<std::size_t>(m) * bands; }
};
SpectralTables buildTables(int bands);
// The same rows in reflectance (no light, no gain), with the reference panels after the materials
// (demopanels.h: kDemoTableRows rows): what a raw frame's ground reflects before the camera sees it.
SpectralTables buildReflectanceTables(int bands);

// Sensor noise samples (N(0, 1.5 DN)) to read as a contiguous run of `bands` from a hashed start below
// kGaussianTableSize: far cheaper per sample than a random engine, independent of rendering order, and the
// band loop stays vectorisable. Padded so a run of up to kMaxBands never wraps.
const std::vector<float>& noiseTable();

inline std::uint8_t toDn(float value) {
    return static_cast<std::uint8_t>(static_cast<int>(std::min(std::max(value + 0.5f, 0.f), 255.f)));
}

// A shadowed pixel is lit by the sky alone: darker, and bluer than the sun (Rayleigh-like, relative to
// 500 nm). Per band, the factor on its sunlit DN.
std::vector<float> skyLightFactor(int bands);

// One pure pixel of material m: DN = brightness * (base + variant * delta) (times the sky-light factor when
// `sky` is given) + noise, quantised. The loop the compiler vectorises.
inline void writePixel(const SpectralTables& tables, int m, float brightness, float variant, const float* sky,
                       const float* noise, std::uint8_t* pixel) {
    const float* base = tables.baseOf(m);
    const float* delta = tables.deltaOf(m);
    const float c = brightness * variant;
    if (sky) {
        for (int b = 0; b < tables.bands; ++b)
            pixel[b] = toDn((brightness * base[b] + c * delta[b]) * sky[b] + noise[b]);
    } else {
        for (int b = 0; b < tables.bands; ++b)
            pixel[b] = toDn(brightness * base[b] + c * delta[b] + noise[b]);
    }
}

}  // namespace spectramap::demo_spectra
