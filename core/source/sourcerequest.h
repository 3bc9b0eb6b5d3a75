#pragma once
// What to open, as one typed value that the CLI and the GUI fill in the same way and any source plugin
// reads the fields it understands from (a camera ignores the replay timing); what only one plugin knows
// (a camera's settings folder, integration time, processing mode) is in its declared options.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "source/flight.h"
#include "source/sessionframes.h"

namespace spectramap {

// When a recorded source hands out its frames.
enum class ReplayTiming {
    Recorded,         // at the recorded capture times (the flight as it was flown)
    FixedRate,        // at rateHz, whatever the recorded times
    AsFastAsPossible  // no waiting at all (benchmarks, batch runs)
};

// The sample depth cubes are delivered in when the camera gives more (12-bit raw data).
enum class CubeDepth { Bits8, Bits16 };

// A source plugin's own settings by key ("integration-ms" -> "12.5"), as text. The plugin declares them in
// its metadata (plugin/sourceoptions.h); PluginRegistry::openSource checks the given ones against that
// declaration and adds the defaults before the plugin sees the request.
using SourceOptions = std::map<std::string, std::string>;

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
    // Cubes only, the poses come from elsewhere (an imported flight's session frames: the drone's log): a
    // frame without a position or height of its own is no error, its pose is left unset.
    bool cubesOnly = false;

    CubeDepth depth = CubeDepth::Bits8;  // for cameras that deliver 12-bit raw data
    SourceOptions options;               // the plugin's declared settings

    // A replayed flight whose frames live in a camera session (FlightFrame::sessionFrame) reads them
    // through this (the host holds the camera's plugin, pipeline/pluginsessionframes.h); null: such a frame
    // is an error naming the plugin.
    std::shared_ptr<SessionFrameReader> sessionFrames;
};

// "recording", "camera", "simulated-camera".
std::string sourceTargetName(SourceRequest::Target target);

}  // namespace spectramap
