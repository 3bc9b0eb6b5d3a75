#pragma once
// `flight import`'s frames as either form it takes, for the CLI and the workstation's Import Flight dialog
// alike: a folder of cubes with its telemetry.csv, or a camera session file (.cu3s) whose camera record is
// read through its source plugin (kSessionSourcePluginId); the flight's frames then name the session's
// measurements. Which one is decided by the path's suffix, as the flight file's own frames are.
#include <filesystem>
#include <string>

#include "source/flightimport.h"
#include "source/sourcerequest.h"

namespace spectramap {

class PluginRegistry;

enum class FramesInputKind {
    Folder,     // cubes + telemetry.csv (a missing folder too: the import names what it lacks)
    Session,    // the session suffix, whether or not the file exists (the plugin says so)
    NotFrames,  // an existing file of any other kind
};
FramesInputKind framesInputKind(const std::filesystem::path& frames);
// What is wrong with a NotFrames path, without the path: "neither a folder of frames (with telemetry.csv)
// nor a camera session file (.cu3s)".
std::string notFramesProblem();
// Where the flight file goes by default: the folder itself, or the session file's folder.
std::filesystem::path framesFolder(const std::filesystem::path& frames);

// The import of either form. sessionOptions: the session plugin's settings (Cuvis: settings-dir), checked
// by the registry; unused for a folder. A session given by a relative path stays relative to the current
// directory in the flight's record, as it was given. Throws Error naming the path: not frames, the session
// plugin not loaded or not reading the session (naming the plugin), and importFlight's errors.
FlightImport importFramesFlight(const PluginRegistry& registry, const std::filesystem::path& frames,
                                const SourceOptions& sessionOptions, const std::filesystem::path& logPath,
                                const FlightImportOptions& options);

}  // namespace spectramap
