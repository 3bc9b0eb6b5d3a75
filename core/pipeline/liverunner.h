#pragma once
// Real-time mapping: frames from a FrameSource go through the pipeline as they arrive (classify, vectorize,
// georeference, stitch into the growing map).
//
// Two threads: a reader thread owns the source (start, next, stop) and puts frames into a bounded
// drop-oldest queue; the thread that calls run() takes them out and processes them one at a time. When
// processing falls behind, the oldest waiting frames are dropped (counted), so memory stays at capacity + 2
// frames and the map only ever receives whole frames. stop() (any thread) ends the run after the frame in
// progress; frames still queued then are dropped and counted. No Qt objects: a GUI worker calls run() on its
// own thread and turns the callbacks into signals.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "map/semanticmap.h"
#include "pipeline/flightprocessor.h"
#include "source/framesource.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

class PluginRegistry;

struct LiveOptions {
    ProcessOptions process;         // keepGoing is implied: a bad frame is counted and skipped
    std::size_t queueCapacity = 2;  // frames waiting between the source and the pipeline, >= 1
    int pollTimeoutMs = 200;        // how long one source.next() waits; also how fast a stop is noticed
    std::int64_t maxFrames = 0;     // stop after receiving this many frames; 0: until the source ends
};

struct LiveStats {
    std::int64_t received = 0;      // frames the source delivered
    std::int64_t processed = 0;     // frames stitched into the map
    std::int64_t dropped = 0;       // frames dropped unprocessed (queue overflow, or queued at stop)
    std::int64_t failed = 0;        // frames that could not be read or processed (errors)
    std::int64_t lostAtSource = 0;  // frames the source itself lost (camera or session gaps)
    double latencyMsMedian = 0;     // arrival (next() returned) to stitched, over processed frames
    double latencyMsP95 = 0;        // nearest-rank 95th percentile
    double rateHz = 0;              // processed frames per second from the first arrival to the last stitch
    double elapsedMs = 0;           // from start to the end of the run
};

// After each frame, on the processing thread. The map may be read (copied for display) during the call.
struct LiveFrameEvent {
    const FrameOutcome& outcome;
    const SemanticMap& map;
    const LiveStats& stats;
    double latencyMs = 0;
    std::size_t queued = 0;  // frames waiting after this one
    // The frame's cube, which the callback may move away (the runner is done with it), and its class labels
    // after the area filter (row-major; empty when the frame failed).
    Cube* cube = nullptr;
    const std::vector<std::uint16_t>* labels = nullptr;
};

struct LiveResult {
    std::optional<SemanticMap> map;  // empty when no frame was processed (its CRS comes from the first frame)
    LiveStats stats;
    StageTimes times;  // summed: readMs over every frame received, the other stages over frames processed
    std::vector<FrameOutcome> frames;  // processed and failed frames, in processing order
    std::vector<std::string> errors;   // one per failed frame, naming it
    double thresholdUsed = 0;
    std::string sourceDescription;
};

class LiveRunner {
  public:
    using FrameCallback = std::function<void(const LiveFrameEvent&)>;

    // Creates the classifier (throws Error when its plugin is missing). The source and registry must outlive
    // the runner; the library is copied.
    LiveRunner(FrameSource& source, const SpectralLibrary& library, const PluginRegistry& registry,
               LiveOptions options);
    ~LiveRunner();
    LiveRunner(const LiveRunner&) = delete;
    LiveRunner& operator=(const LiveRunner&) = delete;

    void setFrameCallback(FrameCallback callback) { onFrame_ = std::move(callback); }

    // Runs until the source ends, maxFrames were received or stop() is called, and returns the map of
    // every processed frame. Throws Error when the source cannot start. Call once.
    LiveResult run();
    // Ends the run soon: thread-safe, callable from any thread and from the frame callback.
    void stop() { stopRequested_.store(true); }
    bool stopRequested() const { return stopRequested_.load(); }
    // A new library (a class added during the run): used from the next frame on. Thread-safe.
    void updateLibrary(SpectralLibrary library);
    // Counters so far (latency and rate are filled in at the end of run()); thread-safe.
    LiveStats statsSoFar() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    FrameCallback onFrame_;
    std::atomic<bool> stopRequested_{false};
};

// Nearest-rank percentile (0..100) of the samples; 0 for none.
double percentileMs(std::vector<double> samples, double percent);

}  // namespace spectramap
