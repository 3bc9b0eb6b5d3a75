#pragma once
// The one loop that maps frames: frames from a FrameSource go through the pipeline as they arrive (classify,
// vectorize, georeference, stitch into the growing map). Live mode runs it over a camera or a timed replay;
// processFlight runs it over a replay read as fast as possible that never drops a frame.
//
// Two threads: a reader thread owns the source (start, next, stop) and hands frames over through a bounded
// queue; the thread that calls run() takes them out and processes them one at a time. When processing falls
// behind, a live run drops the oldest waiting frames (counted), so memory stays at capacity + 2 frames and
// the map only ever receives whole frames; a batch run (QueueOverflow::WaitForRoom) holds the reader instead,
// so it reads one frame ahead and drops none. A frame the source cannot read is a failed frame: in a batch
// run it passes through the queue, so every frame is reported once and in order; a live run counts and names
// it at once, so it never takes a good frame's place in the queue. The run reports and is stopped through its
// RunFeedback (runfeedback.h); stop() ends it after the frame in progress, the feedback's cancel() at the
// next stage boundary. No Qt objects: a GUI worker calls run() on its own thread and turns the callbacks into
// signals.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geo/terrain.h"
#include "map/semanticmap.h"
#include "pipeline/frameoutcome.h"
#include "pipeline/pipelineoptions.h"
#include "pipeline/runfeedback.h"
#include "source/framesource.h"
#include "spectral/spectrallibrary.h"
#include "util/handoverqueue.h"

namespace spectramap {

class PluginRegistry;

struct LiveOptions {
    PipelineOptions pipeline;       // keepGoing is not read: a run keeps going unless stopAtFirstError
    std::size_t queueCapacity = 2;  // frames waiting between the source and the pipeline, >= 1
    QueueOverflow overflow = QueueOverflow::DropOldest;
    int pollTimeoutMs = 200;     // how long one source.next() waits; also how fast a stop is noticed
    std::int64_t maxFrames = 0;  // stop after receiving this many frames; 0: until the source ends
    // End the run at the first frame that fails, and have run() throw its error (processFlight without
    // keepGoing).
    bool stopAtFirstError = false;
    // Read the next frame only once the one before has been processed: one frame in memory, one buffer
    // circulating (processFlight: on two cores reading and classifying both need the CPU, so reading ahead
    // gains nothing and costs a second frame-sized buffer).
    bool lockstep = false;
    // The map's CRS; default: the UTM zone of the first frame read.
    std::optional<UtmZone> mapZone;
    // What the frames' values are and their calibration (the pipeline's first stage); default: the
    // source's own (FrameSource::radiometry).
    std::optional<Radiometry> radiometry;
    // The ground the frames are georeferenced on, in mapZone (which must then be set); null: flat ground
    // heightAglM below each camera.
    std::shared_ptr<const Terrain> terrain;
};

struct LiveResult {
    std::optional<SemanticMap> map;  // empty when no frame was processed (its CRS comes from the first frame)
    LiveStats stats;
    StageTimes times;  // summed: readMs over every frame received, the other stages over frames processed
    std::vector<FrameOutcome> frames;  // processed and failed frames, in processing order
    std::vector<std::string> errors;   // one per failed frame, naming it
    double thresholdUsed = 0;
    Radiometry radiometry;  // what the run took the frames' values to be, and the calibration it applied
    bool canceled = false;  // ended by the feedback's cancel() before the source ended
    std::string sourceDescription;
};

class LiveRunner {
  public:
    // Creates the classifier (throws Error when its plugin is missing). The source, registry and feedback
    // must outlive the runner; the library is copied. Without a feedback the runner keeps its own.
    LiveRunner(FrameSource& source, const SpectralLibrary& library, const PluginRegistry& registry,
               LiveOptions options, RunFeedback* feedback = nullptr);
    ~LiveRunner();
    LiveRunner(const LiveRunner&) = delete;
    LiveRunner& operator=(const LiveRunner&) = delete;

    // Runs until the source ends, maxFrames were received, or the feedback stops or cancels it, and returns
    // the map of every processed frame. Throws Error when the source cannot start, and for the first failed
    // frame with stopAtFirstError. Call once.
    LiveResult run();
    // Ends the run after the frame in progress: thread-safe, callable from any thread and from the
    // callbacks (the feedback's stopAfterFrame()).
    void stop() { feedback_->stopAfterFrame(); }
    bool stopRequested() const { return feedback_->stopRequested(); }
    RunFeedback& feedback() const { return *feedback_; }
    // A new library (a class added during the run): used from the next frame on. Thread-safe.
    void updateLibrary(SpectralLibrary library);
    // Counters so far (latency and rate are filled in at the end of run()); thread-safe.
    LiveStats statsSoFar() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    RunFeedback ownFeedback_;
    RunFeedback* feedback_;
};

// Nearest-rank percentile (0..100) of the samples; 0 for none.
double percentileMs(std::vector<double> samples, double percent);

}  // namespace spectramap
