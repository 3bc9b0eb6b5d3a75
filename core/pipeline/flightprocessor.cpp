#include "pipeline/flightprocessor.h"

#include "geo/terrain.h"
#include "pipeline/frameprocessor.h"
#include "pipeline/liverunner.h"
#include "pipeline/pluginsessionframes.h"
#include "source/replaysource.h"
#include "util/error.h"

namespace spectramap {

int ProcessResult::failedFrames() const {
    int n = 0;
    for (const FrameOutcome& f : frames) n += f.ok ? 0 : 1;
    return n;
}

UtmZone processingZone(const Flight& flight) {
    const FramePose& first = flight.frames.front().pose;
    return UtmZone::forPoint(first.latitudeDeg, first.longitudeDeg);
}

std::shared_ptr<const Terrain> processingTerrain(const Flight& flight, const UtmZone& zone) {
    if (flight.dem.empty()) return nullptr;
    return std::make_shared<DemTerrain>(flight.resolve(flight.dem), zone);
}

ProcessResult processFlight(const Flight& flight, const SpectralLibrary& library,
                            const PluginRegistry& registry, const PipelineOptions& options,
                            RunFeedback* feedback) {
    if (flight.frames.empty()) throw Error("the flight has no frames");
    ReplayOptions replay;
    replay.timing = ReplayTiming::AsFastAsPossible;
    replay.prepareBuffers = false;  // one buffer circulates (lockstep below): nothing to prepare
    replay.sessionFrames = std::make_shared<PluginSessionFrames>(registry, options.sessionSourceOptions);
    ReplaySource source(flight, replay);
    LiveOptions live;
    live.pipeline = options;
    // Nothing is dropped, and a frame is read once the one before is done: one frame in memory.
    live.queueCapacity = 1;
    live.overflow = QueueOverflow::WaitForRoom;
    live.lockstep = true;
    live.stopAtFirstError = !options.keepGoing;
    live.mapZone = processingZone(flight);
    live.terrain = processingTerrain(flight, *live.mapZone);
    LiveRunner runner(source, library, registry, live, feedback);
    LiveResult run = runner.run();

    ProcessResult result{run.map ? std::move(*run.map) : SemanticMap(*live.mapZone, mapClassesFor(library)),
                         run.times,
                         std::move(run.frames),
                         run.stats,
                         run.thresholdUsed,
                         run.canceled,
                         std::move(run.radiometry)};
    return result;
}

}  // namespace spectramap
