#include "cuvissettings.h"

#include "plugin/sourceoptions.h"
#include "util/error.h"

namespace spectramap::cuvis {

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
    return "raw";
}

std::optional<CameraProcessing> cameraProcessingFromName(const std::string& name) {
    for (CameraProcessing mode : {CameraProcessing::Raw, CameraProcessing::DarkSubtract,
                                  CameraProcessing::Reflectance, CameraProcessing::SpectralRadiance})
        if (cameraProcessingName(mode) == name) return mode;
    return std::nullopt;
}

LiveCameraSettings cameraSettingsFrom(const SourceOptions& options) {
    LiveCameraSettings s;
    const auto path = [&](const char* key) {
        return sourceOptionIsSet(options, key) ? std::filesystem::path(sourceOptionText(options, key))
                                               : std::filesystem::path();
    };
    const auto number = [&](const char* key, double fallback) {
        return sourceOptionIsSet(options, key) ? sourceOptionNumber(options, key) : fallback;
    };
    s.settingsDir = path("settings-dir");
    s.factoryDir = path("factory-dir");
    if (sourceOptionIsSet(options, "operation-mode"))
        s.operationMode = sourceOptionText(options, "operation-mode");
    s.integrationTimeMs = number("integration-ms", s.integrationTimeMs);
    s.fpsHz = number("fps", s.fpsHz);
    if (sourceOptionIsSet(options, "processing")) {
        const auto processing = cameraProcessingFromName(sourceOptionText(options, "processing"));
        if (!processing)
            throw Error("Cuvis: the option 'processing' is raw, dark, reflectance or radiance, not '" +
                        sourceOptionText(options, "processing") + "'");
        s.processing = *processing;
    }
    s.darkReference = path("dark");
    s.whiteReference = path("white");
    s.whiteDarkReference = path("white-dark");
    s.radianceReference = path("radiance-ref");
    s.captureTimeoutMs = static_cast<int>(number("capture-timeout-ms", s.captureTimeoutMs));
    s.heightAglM = number("height-agl", s.heightAglM);
    return s;
}

}  // namespace spectramap::cuvis
