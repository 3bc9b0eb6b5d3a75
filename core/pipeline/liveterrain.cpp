#include "pipeline/liveterrain.h"

#include "geo/terrain.h"
#include "pipeline/flightprocessor.h"
#include "source/recording.h"

namespace spectramap {

std::optional<Flight> replayedRecording(const std::string& sourceId, const SourceRequest& request) {
    if (sourceId != kReplaySourcePluginId || request.target != SourceRequest::Target::Recording ||
        !detectRecording(request.path))
        return std::nullopt;
    return loadRecording(request.path, request.pose, request.fovDeg);
}

std::filesystem::path liveDemPath(const std::filesystem::path& demPath, const Flight* recording) {
    if (!demPath.empty() || !recording || recording->dem.empty()) return demPath;
    return recording->resolve(recording->dem);
}

void setLiveTerrain(LiveOptions& options, const std::filesystem::path& demPath, const Flight* recording) {
    if (demPath.empty()) return;
    const UtmZone zone =
        recording && !recording->frames.empty() ? processingZone(*recording) : demCentreZone(demPath);
    options.terrain = std::make_shared<DemTerrain>(demPath, zone);
    options.mapZone = zone;
}

}  // namespace spectramap
