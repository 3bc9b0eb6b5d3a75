#pragma once
// The demo camera's raw output (`demo-data --raw`): what an 8-bit camera records before any calibration,
//     DN_b = rho_b * E_b(frame) * irradiance(x, y) * sensor_b * (t_int / t0) + dark_b + noise,   clipped
//     0..255
// rho: the ground's reflectance; E: the light of the frame (the sun, a frame-wide level, a passing cloud that
// dims it and tilts it bluer); irradiance(x, y): the vignetting and slight gradient every demo frame has;
// sensor: the silicon response times the sun's spectrum, weak in the UV-blue and past 900 nm; t_int: the auto
// exposure's integration time (longer under the cloud, up to its longest); dark: the sensor's own signal,
// 8-16 DN per band, what a lens-cap frame shows.
#include <cstdint>
#include <vector>

namespace spectramap::demo_raw {

inline constexpr double kReferenceIntegrationMs = 8.0;  // t0: the exposure of a frame under nominal sun
inline constexpr double kLongestIntegrationMs = 12.0;   // the auto exposure's limit at the frame rate
// DN of a perfect white reflector (rho 1) at the most sensitive band, nominal sun, t0, before dark. A 0.95
// white panel stays below 255 with the frame-level and across-frame light changes and the noise.
inline constexpr double kFullScaleDn = 215.0;

// Relative response of sun x silicon x optics at a wavelength: 1 at its peak, 5-12 x lower at 350-420 nm
// and past 900 nm.
double sensorResponse(double wavelengthNm);
// The dark signal per band (DN): the same camera whatever the scene seed.
std::vector<double> darkLevelDn(const std::vector<double>& wavelengthsNm);

// The light of one frame: the sun's level and a cloud over it (transmittance 1: clear).
struct FrameLight {
    double illumination = 1.0;        // the frame-wide level without the cloud (sun angle, haze)
    double cloudTransmittance = 1.0;  // 0.45-0.6 under the cloud
    double integrationMs = kReferenceIntegrationMs;
    bool cloudy() const { return cloudTransmittance < 1.0; }
};

// The cloud passes over the middle third of the flight (frames n/3 <= i < 2n/3: 2 and 3 of 6, 1 of 2); the
// auto exposure then sets each frame's integration time for its light, in 0.1 ms steps, at most
// kLongestIntegrationMs.
FrameLight planFrameLight(std::uint64_t seed, int frameIndex, int frameCount, double illumination);

// Per band, the DN one unit of reflectance gives in this frame at full irradiance(x, y) (before dark and
// noise): kFullScaleDn * sensor * E * t_int / t0.
std::vector<float> rawBandScale(const std::vector<double>& wavelengthsNm, const FrameLight& light);

}  // namespace spectramap::demo_raw
