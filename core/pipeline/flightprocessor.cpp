#include "pipeline/flightprocessor.h"

#include "cube/cubereader.h"
#include "pipeline/frameprocessor.h"
#include "util/error.h"
#include "util/feedback.h"
#include "util/timing.h"

namespace spectramap {

int ProcessResult::failedFrames() const {
    int n = 0;
    for (const FrameOutcome& f : frames) n += f.ok ? 0 : 1;
    return n;
}

std::vector<MapClass> mapClassesFor(const SpectralLibrary& library) {
    std::vector<MapClass> classes;
    for (const SpectralClass& c : library.classes())
        classes.push_back(
            {c.id, c.name, c.instanceLabel.empty() ? "things/" + c.name : c.instanceLabel, c.colour});
    return classes;
}

ProcessResult processFlight(const Flight& flight, const SpectralLibrary& library,
                            const PluginRegistry& registry, const ProcessOptions& options,
                            const ProcessProgress& progress, const FrameDone& frameDone) {
    if (flight.frames.empty()) throw Error("the flight has no frames");
    Stopwatch total;
    const FramePose& first = flight.frames.front().pose;
    // The first frame's zone for the whole flight, so a flight across a zone edge stays in one CRS.
    ProcessResult result{
        SemanticMap(UtmZone::forPoint(first.latitudeDeg, first.longitudeDeg), mapClassesFor(library)),
        {},
        {},
        0,
        false};
    const FrameProcessor processor(library, registry, options);
    result.thresholdUsed = processor.thresholdUsed();
    StageTimes& t = result.times;

    const int count = static_cast<int>(flight.frames.size());
    for (int index = 0; index < count; ++index) {
        const FlightFrame& frame = flight.frames[index];
        if (options.feedback && options.feedback->isCanceled()) {
            result.canceled = true;
            break;
        }
        if (progress) progress(index, count, frame);
        FrameOutcome outcome;
        outcome.frameId = frame.id;
        try {
            Stopwatch watch;
            const Cube cube = readCube(flight.cubePath(frame));
            t.readMs += watch.elapsedMs();
            checkFrameBands(flight, frame, cube.bands());
            throwIfCanceled(options.feedback);
            outcome =
                processor.process(cube, flight.camera, frame.id, frame.timeUtcMs, frame.pose, result.map, t);
        } catch (const Canceled&) {
            result.canceled = true;
            break;
        } catch (const std::exception& e) {
            const std::string message = "frame " + std::to_string(frame.id) + " (" +
                                        flight.cubePath(frame).string() + "): " + e.what();
            if (!options.keepGoing) throw Error(message);
            outcome.error = message;
        }
        result.frames.push_back(outcome);
        if (frameDone) frameDone(outcome, result.map);
    }
    t.totalMs = total.elapsedMs();
    return result;
}

}  // namespace spectramap
