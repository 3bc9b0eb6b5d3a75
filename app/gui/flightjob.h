#pragma once
// Processing a flight for the workstation, run on a BackgroundJob: progress per frame, and a map scene after
// every frame so the canvas grows while it runs (both handed to the GUI thread only while the run is
// current); a cancel (the job's Feedback) returns the frames done so far.
#include <functional>
#include <memory>

#include "mapscene.h"
#include "pipeline/flightprocessor.h"

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

class JobContext;

struct FlightJobRequest {
    Flight flight;
    SpectralLibrary library;
    PipelineOptions options;  // the run reports through, and is canceled by, the job's feedback
};

struct FlightJobProgress {
    std::function<void(int index, int total, int frameId)> frameStarted;      // GUI thread
    std::function<void(int index, int total, const MapScene& scene)> frameDone;  // GUI thread
};

// Throws Error when the flight cannot be processed at all; a failed frame is in the result.
std::shared_ptr<const ProcessResult> runFlightJob(const FlightJobRequest& request, const PluginRegistry& registry,
                                                  JobContext& context, const FlightJobProgress& progress);

}  // namespace spectramap::gui
