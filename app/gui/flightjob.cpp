#include "flightjob.h"

#include "backgroundjob.h"
#include "plugin/pluginregistry.h"

namespace spectramap::gui {

std::shared_ptr<const ProcessResult> runFlightJob(const FlightJobRequest& request, const PluginRegistry& registry,
                                                  JobContext& context, const FlightJobProgress& progress) {
    ProcessOptions options = request.options;
    options.feedback = &context.feedback();
    const int total = static_cast<int>(request.flight.frames.size());
    int done = 0;
    return std::make_shared<const ProcessResult>(processFlight(
        request.flight, request.library, registry, options,
        [&context, &progress](int index, int count, const FlightFrame& frame) {
            const int frameId = frame.id;
            if (progress.frameStarted)
                context.post([started = progress.frameStarted, index, count, frameId] { started(index, count, frameId); });
        },
        [&context, &progress, &done, total](const FrameOutcome&, const SemanticMap& map) {
            const int index = done++;
            if (progress.frameDone)
                context.post([frameDone = progress.frameDone, index, total, scene = MapScene::fromMap(map)] {
                    frameDone(index, total, scene);
                });
        }));
}

}  // namespace spectramap::gui
