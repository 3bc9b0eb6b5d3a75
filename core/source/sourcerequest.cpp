#include "source/sourcerequest.h"

namespace spectramap {

std::string cameraProcessingName(CameraProcessing mode) {
    switch (mode) {
        case CameraProcessing::Raw:
            return "raw";
        case CameraProcessing::DarkSubtract:
            return "dark";
        case CameraProcessing::Reflectance:
            return "reflectance";
        case CameraProcessing::SpectralRadiance:
            return "radiance";
    }
    return "?";
}

std::optional<CameraProcessing> cameraProcessingFromName(const std::string& name) {
    for (CameraProcessing mode : {CameraProcessing::Raw, CameraProcessing::DarkSubtract,
                                  CameraProcessing::Reflectance, CameraProcessing::SpectralRadiance})
        if (cameraProcessingName(mode) == name) return mode;
    return std::nullopt;
}

std::string sourceTargetName(SourceRequest::Target target) {
    switch (target) {
        case SourceRequest::Target::Recording:
            return "recording";
        case SourceRequest::Target::Camera:
            return "camera";
        case SourceRequest::Target::SimulatedCamera:
            return "simulated-camera";
    }
    return "?";
}

}  // namespace spectramap
