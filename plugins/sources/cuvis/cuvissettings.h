#pragma once
// The Cuvis plugin's own settings, read from the options its metadata declares (cuvis.json: keys, types,
// units, defaults, allowed values) and the registry has already checked and completed with the defaults.
#include <filesystem>
#include <optional>
#include <string>

#include "source/sourcerequest.h"

namespace spectramap::cuvis {

// The processing the camera applies before we see the cube (Cuvis processing modes).
enum class CameraProcessing { Raw, DarkSubtract, Reflectance, SpectralRadiance };
std::string cameraProcessingName(CameraProcessing mode);  // "raw", "dark", "reflectance", "radiance"
std::optional<CameraProcessing> cameraProcessingFromName(const std::string& name);

struct LiveCameraSettings {
    std::filesystem::path settingsDir;       // "settings-dir": SDK settings folder (/etc/cuvis/user/settings)
    std::filesystem::path factoryDir;        // "factory-dir": factory calibration folder (/etc/cuvis/factory)
    std::string operationMode = "internal";  // "operation-mode": software (triggered), internal, external
    double integrationTimeMs = 10;           // "integration-ms"
    double fpsHz = 4;                        // "fps": capture rate in internal mode (Ultris X20 Plus: 4 Hz)
    CameraProcessing processing = CameraProcessing::Raw;  // "processing"
    // Reference measurements the processing mode needs (dark for dark-subtract; dark + white for
    // reflectance; dark + spectral radiance for radiance), as recorded session files: "dark", "white",
    // "white-dark", "radiance-ref".
    std::filesystem::path darkReference, whiteReference, whiteDarkReference, radianceReference;
    int captureTimeoutMs = 1000;  // "capture-timeout-ms": one frame's wait before a timeout is reported
    double heightAglM = 0;  // "height-agl": height above ground when the camera gives no distance estimate
};

// The settings from resolved options (every declared key with a default is present). Throws Error naming
// the key for a value it cannot use.
LiveCameraSettings cameraSettingsFrom(const SourceOptions& options);

// A request with its Cuvis settings read once.
struct CuvisRequest : SourceRequest {
    explicit CuvisRequest(const SourceRequest& request)
        : SourceRequest(request), camera(cameraSettingsFrom(request.options)) {}
    LiveCameraSettings camera;
};

}  // namespace spectramap::cuvis
