#pragma once
// From raw camera counts to reflectance, per band b:
//     rho_b = gain_b * (DN_b - dark_b) * (tRef / tFrame) + offset_b
// dark: the sensor's own signal (a dark cube's mean, or a per-band vector); gain and offset: from a white
// reference (offset 0) or an empirical line over panels of known reflectance (empiricalline.h); tRef /
// tFrame: the integration time the white reference or panels were recorded at over the frame's, so one
// reference serves a flight whose exposure changes. Each calibration is a per-band affine map of the raw
// counts.
//
// The light itself can change during a flight (a cloud): panels seen again in later frames measure it, as
// illumination samples (the irradiance per band relative to the reference's, by capture time); a frame is
// then divided by the light of the nearest sample in time:
//     rho_b = gain_b * (DN_b - dark_b) * (tRef / tFrame) / light_b(t) + offset_b
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "spectral/bandaffine.h"
#include "cube/cube.h"

namespace spectramap {

// The light at one time, relative to the reference's, measured on the panels of one frame.
struct IlluminationSample {
    int frameId = 0;
    std::int64_t timeUtcMs = 0;
    std::vector<double> relative;  // per band, > 0 (1: the reference's light)

    bool operator==(const IlluminationSample&) const = default;
};

struct RadiometricCalibration {
    std::vector<double> darkDn;  // per band
    std::vector<double> gain;    // reflectance per dark-subtracted DN, at the reference exposure
    std::vector<double> offset;  // reflectance
    // The integration time the gain was found at; unset: frames are not scaled by exposure.
    std::optional<double> referenceIntegrationMs;
    // In time order; empty: the light is taken as the reference's all flight.
    std::vector<IlluminationSample> illumination;

    int bands() const { return static_cast<int>(gain.size()); }
    // Throws Error unless dark, gain and offset have one finite value per band (and a reference exposure, if
    // set, is positive; illumination samples positive, one per band, in time order).
    void validate() const;
    // Throws Error naming both counts when the cube has another number of bands.
    void checkBands(const Cube& cube, const std::string& what) const;

    // The reflectance of one raw value in band b; integrationMs: the frame's (needed when the calibration has
    // a reference exposure, ignored otherwise).
    double reflectance(int band, double dn, std::optional<double> integrationMs = std::nullopt) const;
    // tRef / tFrame (1 without a reference exposure). Throws Error when the calibration has a reference
    // exposure and the frame no (positive) integration time.
    double exposureScale(std::optional<double> integrationMs) const;
    // The light at a capture time: the nearest illumination sample's (the earlier on a tie), all ones without
    // samples or without a time.
    std::vector<double> lightAt(std::optional<std::int64_t> timeUtcMs) const;
    // The calibration of a frame with this integration time (and capture time) as one affine map of its raw
    // values: scale_b = gain_b tRef/tFrame / light_b(t), shift_b = offset_b - scale_b dark_b. Throws as
    // exposureScale.
    BandAffine affineFor(std::optional<double> integrationMs = std::nullopt,
                         std::optional<std::int64_t> timeUtcMs = std::nullopt) const;
    // The whole cube as float32 reflectance (wavelengths and FWHM kept; the data ignore value, where the cube
    // has one, becomes NaN). Throws Error for a band-count mismatch or a missing frame exposure.
    Cube apply(const Cube& raw, std::optional<double> integrationMs = std::nullopt,
               std::optional<std::int64_t> timeUtcMs = std::nullopt) const;
};

// scale_b * x_b + shift_b of every sample, as float32 (metadata kept; a pixel with the data ignore value in any
// band becomes all NaN, no data). Throws Error when the map has another number of bands.
Cube applyBandAffine(const Cube& raw, const BandAffine& map);

// The per-band mean of a dark cube (lens cap, or the camera's dark session) over all its pixels. Throws Error
// for an empty cube.
std::vector<double> darkReference(const Cube& darkCube);

// A rectangle of pixels on a frame: a reference panel seen in the scene.
struct PixelRect {
    int x = 0, y = 0, width = 0, height = 0;
};

struct PanelMean {
    std::vector<double> meanDn;  // per band, over the panel's unsaturated pixels
    int pixels = 0;              // pixels averaged
    int saturatedPixels = 0;     // left out: some band at the sample type's largest value
};

// The mean raw spectrum over a rectangle. Pixels with any band at the sample type's largest value (saturated)
// are left out and counted; the data ignore value, where set, too. Throws Error when the rectangle is empty
// or not inside the frame, or when no pixel is left.
PanelMean panelMean(const Cube& frame, const PixelRect& rect);
// The mean over the whole cube (a white-reference cube recorded on a panel), as panelMean.
PanelMean cubeMean(const Cube& cube);

// A white reference: gain_b = reflectance_b / (white_b - dark_b), offset 0. Throws Error naming the bands
// where the white reference is at or below the dark level (or a value is missing), and for mismatched sizes.
RadiometricCalibration whiteReferenceCalibration(const std::vector<double>& darkDn,
                                                 const std::vector<double>& whiteMeanDn,
                                                 const std::vector<double>& panelReflectance,
                                                 std::optional<double> referenceIntegrationMs = std::nullopt);

// "bands 3, 4, 17" (0-based band indices), at most `limit` named then "and N more", for error messages.
std::string bandList(const std::vector<int>& bands, std::size_t limit = 12);

}  // namespace spectramap
