#pragma once
// What to open, as one typed value that the CLI and the GUI fill in the same way and any source plugin
// reads the fields it understands from (a replay ignores the camera settings, a camera ignores the replay
// timing).
#include <filesystem>
#include <optional>
#include <string>

#include "source/flight.h"

namespace spectramap {

// When a recorded source hands out its frames.
enum class ReplayTiming {
    Recorded,         // at the recorded capture times (the flight as it was flown)
    FixedRate,        // at rateHz, whatever the recorded times
    AsFastAsPossible  // no waiting at all (benchmarks, batch runs)
};

// The processing a camera applies before we see the cube (Cuvis processing modes).
enum class CameraProcessing { Raw, DarkSubtract, Reflectance, SpectralRadiance };
std::string cameraProcessingName(CameraProcessing mode);  // "raw", "dark", "reflectance", "radiance"
std::optional<CameraProcessing> cameraProcessingFromName(const std::string& name);

// The sample depth cubes are delivered in when the camera gives more (12-bit raw data).
enum class CubeDepth { Bits8, Bits16 };

struct LiveCameraSettings {
    std::filesystem::path settingsDir;       // SDK settings folder (Cuvis: /etc/cuvis/user/settings)
    std::filesystem::path factoryDir;        // factory calibration folder (Cuvis: /etc/cuvis/factory)
    std::string operationMode = "internal";  // "software" (triggered), "internal" (free running), "external"
    double integrationTimeMs = 10;
    double fpsHz = 4;  // capture rate in internal mode (Ultris X20 Plus: 4 Hz)
    CameraProcessing processing = CameraProcessing::Raw;
    // Reference measurements the processing mode needs (dark for dark-subtract; dark + white for
    // reflectance; dark + spectral radiance for radiance), as recorded session files.
    std::filesystem::path darkReference, whiteReference, whiteDarkReference, radianceReference;
    int captureTimeoutMs = 1000;  // one frame's wait before a timeout is reported
    double heightAglM = 0;        // height above ground when the camera has no distance estimate (> 0)
};

struct SourceRequest {
    enum class Target {
        Recording,        // a file or folder of recorded frames (flight, cubes + telemetry, cube, session)
        Camera,           // live hardware
        SimulatedCamera,  // the SDK's camera simulation, fed from a recording
    };
    Target target = Target::Recording;
    std::filesystem::path path;  // the recording (Recording, SimulatedCamera)

    ReplayTiming timing = ReplayTiming::Recorded;
    double rateHz = 0;  // FixedRate only, > 0
    bool loop = false;  // start again at the first frame after the last (ids keep counting up)

    // Where a recording knows too little: a single cube's pose, a session's field of view.
    std::optional<FramePose> pose;
    std::optional<double> fovDeg;

    CubeDepth depth = CubeDepth::Bits8;  // for cameras that deliver 12-bit raw data
    LiveCameraSettings camera;           // Camera and SimulatedCamera
};

// "recording", "camera", "simulated-camera".
std::string sourceTargetName(SourceRequest::Target target);

}  // namespace spectramap
