#pragma once
// Builds a flight's radiometric calibration from what the field team recorded: a dark cube (or none), a
// white-reference cube recorded on a panel before the flight, and/or reference panels seen in the flight's
// frames (panelsfile.h). One panel (or the white cube alone): a white reference, offset 0; two or more: the
// empirical line by least squares, with per-band residuals. Used by `spectramap-cli calibrate` and the
// workstation's Calibration dialog, so both make the same calibration.
//
// Light: the reference is the white cube, or else the panels of the first frame that shows any; panels in
// later frames (the same panels flown over again, or others) measure the light there against it
// (RadiometricCalibration::illumination), so frames under a passing cloud come out right too.
//
// Exposure: a panel's counts are scaled to the reference exposure (the first panel's frame, or the white
// cube's) by its frame's integrationMs; the calibration then scales each frame by its own. A white cube's
// exposure comes from whiteIntegrationMs.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/panelsfile.h"
#include "calibrate/radiometry.h"
#include "source/flight.h"
#include "source/sessionframes.h"

namespace spectramap {

struct CalibrationInputs {
    std::filesystem::path darkCube;              // lens cap / dark session; empty: no dark subtraction
    std::filesystem::path whiteCube;             // white reference recorded on a panel; may be empty
    std::optional<double> whiteIntegrationMs;    // its exposure time
    double whiteReflectance = 0.99;              // the white panel's reflectance (fraction) ...
    std::filesystem::path whiteReflectanceFile;  // ... or its spectrum (any library format)
    PanelsFile panels;                           // panels in the frames; may be empty
    // Reads the panels' frames that live in a camera session (source/sessionframes.h); may be null.
    std::shared_ptr<SessionFrameReader> sessionFrames;
};

struct PanelReport {
    std::string name;
    int frameId = -1;  // -1: the white-reference cube
    int pixels = 0;
    int saturatedPixels = 0;
    std::vector<double> meanDn;       // per band, raw
    std::vector<double> reflectance;  // per band, the panel's known reflectance
    bool reference = false;           // fitted the calibration (else: measured the light of its frame)
};

struct CalibrationBuild {
    StoredCalibration calibration;
    std::vector<PanelReport> panels;
    std::vector<std::string> warnings;  // saturated pixels left out, a dark cube of another size, ...
};

// Throws Error naming the file (cube, panels file, spectrum) and the problem: no white cube and no panel, a
// panel outside its frame or on a frame the flight does not have, every pixel saturated, white at or below
// dark in some bands (named), a dark cube with another band count, a spectrum not covering the bands.
CalibrationBuild buildCalibration(const Flight& flight, const CalibrationInputs& inputs);

// The flight with its cubes declared raw counts and this calibration.
Flight withCalibration(Flight flight, StoredCalibration calibration);

}  // namespace spectramap
