#include "pipeline/sessionimport.h"

#include "pipeline/pluginsessionframes.h"
#include "plugin/pluginregistry.h"
#include "source/telemetrycsv.h"
#include "util/error.h"
#include "util/fileerror.h"

namespace spectramap {

namespace fs = std::filesystem;

FramesInputKind framesInputKind(const fs::path& frames) {
    if (frames.extension() == kSessionFileSuffix) return FramesInputKind::Session;
    std::error_code ec;
    return fs::is_regular_file(frames, ec) ? FramesInputKind::NotFrames : FramesInputKind::Folder;
}

std::string notFramesProblem() {
    return std::string("neither a folder of frames (with ") + kTelemetryFileName +
           ") nor a camera session file (" + kSessionFileSuffix + ")";
}

fs::path framesFolder(const fs::path& frames) {
    return framesInputKind(frames) == FramesInputKind::Folder ? frames : frames.parent_path();
}

FlightImport importFramesFlight(const PluginRegistry& registry, const fs::path& frames,
                                const SourceOptions& sessionOptions, const fs::path& logPath,
                                const FlightImportOptions& options) {
    switch (framesInputKind(frames)) {
        case FramesInputKind::Folder:
            return importFlight(frames, logPath, options);
        case FramesInputKind::NotFrames:
            throwFileError(frames, notFramesProblem());
        case FramesInputKind::Session:
            break;
    }
    SourceRequest request;
    request.path = frames;
    request.fovDeg = options.fovDeg;
    request.options = sessionOptions;
    CameraRecord record;
    try {
        record = registry.readCameraRecord(kSessionSourcePluginId, request);
    } catch (const Error& e) {
        throwFileError(frames, std::string("reading its camera record through ") + kSessionSourcePluginId +
                                   ": " + problemWithout(e, frames));  // the file named once
    }
    // The record names the session as it was given: relative to here.
    return importFlight(record, frames, fs::current_path(), logPath, options);
}

}  // namespace spectramap
