#pragma once
// What a flight's (or a source's) cube values are, and how raw counts become reflectance: the part of a
// recording that says which radiometric processing was done and which is still to do. Stored in the flight
// file (schema version 2, "radiometry"; source/flightradiometryjson.h) and applied as the pipeline's first
// stage, so process, live, evaluate and the workstation classify the same reflectance.
#include <optional>
#include <string>
#include <vector>

#include "calibrate/radiometriccalibration.h"

namespace spectramap {

enum class CubeValues {
    Unknown,      // not said (a version 1 flight): classified as stored
    RawCounts,    // the sensor's digital numbers: a calibration turns them into reflectance
    Reflectance,  // already reflectance (the camera's SDK did it, or `calibrate --write-cubes`)
};
const char* cubeValuesName(CubeValues values);  // "unknown", "raw", "reflectance"
std::optional<CubeValues> cubeValuesFromName(const std::string& name);

enum class CalibrationMethod { WhiteReference, EmpiricalLine };
const char* calibrationMethodName(CalibrationMethod method);  // "white-reference", "empirical-line"
std::optional<CalibrationMethod> calibrationMethodFromName(const std::string& name);

struct StoredCalibration {
    CalibrationMethod method = CalibrationMethod::WhiteReference;
    RadiometricCalibration calibration;
    std::vector<double> rmsResidual;  // per band, reflectance units; empty for a white reference
    std::string source;               // where it came from, for people: "white.img, dark dark.img"
};

struct Radiometry {
    CubeValues cubeValues = CubeValues::Unknown;
    // Who produced reflectance cubes ("Cuvis SDK, reflectance processing"); with Reflectance only.
    std::string reflectanceBy;
    // Raw counts to reflectance; only with RawCounts (a calibration on reflectance cubes would apply twice).
    std::optional<StoredCalibration> calibration;

    bool empty() const { return cubeValues == CubeValues::Unknown && !calibration; }
    // Throws Error for a calibration that does not fit `bands` or contradicts cubeValues.
    void validate(int bands) const;
};

// One line for people: "raw counts, calibrated (empirical-line: ...)", "raw counts, not calibrated",
// "reflectance (Cuvis SDK)", "as stored (the recording does not say what the values are)".
std::string describeRadiometry(const Radiometry& radiometry);

}  // namespace spectramap
