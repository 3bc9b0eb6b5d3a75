#pragma once
// The terrain of a live run (a replayed recording or a camera): the DEM given, or a replayed flight's own
// "dem", read in the map's zone. The zone is where the recording starts, as processFlight picks it, so a
// replay and `process` make maps in the same zone; a camera has no frame yet, so the DEM's centre decides.
#include <filesystem>
#include <optional>

#include "pipeline/liverunner.h"
#include "source/flight.h"
#include "source/sourcerequest.h"

namespace spectramap {

inline constexpr const char* kReplaySourcePluginId = "sources.replay";

// The recording the replay plugin opens for this request, read as a flight (what it names: its library, its
// DEM; where it starts); nullopt for another source or target. Throws Error naming the file.
std::optional<Flight> replayedRecording(const std::string& sourceId, const SourceRequest& request);

// The DEM a live run uses: demPath when given, else the recording's own (a flight file's "dem"), else empty.
std::filesystem::path liveDemPath(const std::filesystem::path& demPath, const Flight* recording);

// Sets options.mapZone and options.terrain for the DEM (nothing when demPath is empty). recording: the
// replayed recording, or null for a camera. Throws Error naming the DEM.
void setLiveTerrain(LiveOptions& options, const std::filesystem::path& demPath, const Flight* recording);

}  // namespace spectramap
