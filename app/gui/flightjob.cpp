#include "flightjob.h"

#include "backgroundjob.h"
#include "plugin/pluginregistry.h"

namespace spectramap::gui {

std::shared_ptr<const ProcessResult> runFlightJob(const FlightJobRequest& request,
                                                  const PluginRegistry& registry, JobContext& context,
                                                  const FlightJobProgress& progress) {
    // The job's own feedback runs the flight: its Cancel reaches the frame in progress.
    RunFeedback& feedback = context.feedback();
    feedback.setFrameStartedCallback([&context, &progress](const FrameStartedEvent& e) {
        if (progress.frameStarted)
            context.post([started = progress.frameStarted, index = static_cast<int>(e.index),
                          total = e.total.value_or(0),
                          frameId = e.frameId] { started(index, total, frameId); });
    });
    feedback.setFrameDoneCallback([&context, &progress](const FrameDoneEvent& e) {
        if (progress.frameDone && e.map)
            context.post([frameDone = progress.frameDone, index = static_cast<int>(e.index),
                          total = e.total.value_or(0),
                          scene = MapScene::fromMap(*e.map)] { frameDone(index, total, scene); });
    });
    return std::make_shared<const ProcessResult>(
        processFlight(request.flight, request.library, registry, request.options, &feedback));
}

}  // namespace spectramap::gui
