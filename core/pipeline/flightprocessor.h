#pragma once
// The whole pipeline over a recorded flight (the paper's Fig. 1), in batch: the live loop (liverunner.h) over
// a replay of the flight read as fast as possible that never drops a frame, one frame in memory at a time, so
// batch and live make the same map. Per frame: read the cube, calibrate it (the flight's radiometry),
// classify it, extract the class regions, absorb regions under the minimum area, approximate their
// boundaries, put them on the ground and stitch them into the semantic map.
#include <memory>
#include <vector>

#include "geo/terrain.h"
#include "map/semanticmap.h"
#include "pipeline/frameoutcome.h"
#include "pipeline/pipelineoptions.h"
#include "pipeline/runfeedback.h"
#include "source/flight.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

class PluginRegistry;

struct ProcessResult {
    SemanticMap map;
    StageTimes times;
    std::vector<FrameOutcome> frames;
    LiveStats stats;
    double thresholdUsed = 0;
    bool canceled = false;  // stopped through the feedback before the last frame
    Radiometry radiometry;  // the flight's: what was applied as the first stage
    int failedFrames() const;
};

// The map CRS is the UTM zone of the first frame. With the flight's DEM (Flight::dem) every frame is
// georeferenced on it (framegeoreferencer.h: heights above ground from altitudeM minus the terrain, the
// frames' heightAglM not read); without, on flat ground heightAglM below each camera. Throws Error naming
// the DEM when it cannot be read. Throws Error("frame <id> (<cube>): ...") for the first bad
// frame unless options.keepGoing; throws for an empty flight. The feedback (may be null) sees every frame
// start and finish, and a cancel returns the frames done so far (result.canceled; the frame in progress is
// left out).
// The map CRS a flight is processed in: the first frame's zone for the whole flight, so a flight across a
// zone edge stays in one CRS, whichever frames can be read. The flight must have frames.
UtmZone processingZone(const Flight& flight);
// The terrain the flight is georeferenced on, queried in `zone`: its DEM, or null for flat ground. Throws
// Error naming the DEM when it cannot be read.
std::shared_ptr<const Terrain> processingTerrain(const Flight& flight, const UtmZone& zone);

ProcessResult processFlight(const Flight& flight, const SpectralLibrary& library,
                            const PluginRegistry& registry, const PipelineOptions& options,
                            RunFeedback* feedback = nullptr);

}  // namespace spectramap
