#include "calibrate/radiometry.h"

#include "util/error.h"

namespace spectramap {

const char* cubeValuesName(CubeValues values) {
    switch (values) {
        case CubeValues::Unknown:
            return "unknown";
        case CubeValues::RawCounts:
            return "raw";
        case CubeValues::Reflectance:
            return "reflectance";
    }
    return "unknown";
}

std::optional<CubeValues> cubeValuesFromName(const std::string& name) {
    for (CubeValues v : {CubeValues::Unknown, CubeValues::RawCounts, CubeValues::Reflectance})
        if (name == cubeValuesName(v)) return v;
    return std::nullopt;
}

const char* calibrationMethodName(CalibrationMethod method) {
    return method == CalibrationMethod::EmpiricalLine ? "empirical-line" : "white-reference";
}

std::optional<CalibrationMethod> calibrationMethodFromName(const std::string& name) {
    for (CalibrationMethod m : {CalibrationMethod::WhiteReference, CalibrationMethod::EmpiricalLine})
        if (name == calibrationMethodName(m)) return m;
    return std::nullopt;
}

std::string describeRadiometry(const Radiometry& r) {
    switch (r.cubeValues) {
        case CubeValues::RawCounts:
            return r.calibration ? std::string("raw counts, calibrated to reflectance (") +
                                       calibrationMethodName(r.calibration->method) +
                                       (r.calibration->source.empty() ? "" : ": " + r.calibration->source) + ")"
                                 : "raw counts, not calibrated (spectramap-cli calibrate adds a calibration)";
        case CubeValues::Reflectance:
            return "reflectance" + (r.reflectanceBy.empty() ? std::string() : " (" + r.reflectanceBy + ")");
        case CubeValues::Unknown:
            break;
    }
    return "as stored (the recording does not say what its values are)";
}

void Radiometry::validate(int bands) const {
    if (!calibration) return;
    if (cubeValues == CubeValues::Reflectance)
        throw Error("the cubes are reflectance already" +
                    (reflectanceBy.empty() ? std::string() : " (" + reflectanceBy + ")") +
                    ": a calibration of raw counts would apply twice");
    calibration->calibration.validate();
    if (calibration->calibration.bands() != bands)
        throw Error("the calibration has " + std::to_string(calibration->calibration.bands()) +
                    " bands, the camera " + std::to_string(bands));
    if (!calibration->rmsResidual.empty() && static_cast<int>(calibration->rmsResidual.size()) != bands)
        throw Error("the calibration's residuals have " + std::to_string(calibration->rmsResidual.size()) +
                    " values for " + std::to_string(bands) + " bands");
}

}  // namespace spectramap
