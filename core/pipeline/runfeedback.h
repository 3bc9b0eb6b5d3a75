#pragma once
// How a run reports as it goes and how it is stopped, in one object handed from the caller (the CLI's
// progress lines, the workstation's job) down to the classifier's inner loop: Feedback's cancel and progress
// (util/feedback.h, QgsFeedback's idea), plus the per-frame events and a gentle stop. The one loop that runs
// frames (the live runner; processFlight is that loop over a replay) drives it; the callbacks run on the
// loop's processing thread.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cube/cube.h"
#include "pipeline/frameoutcome.h"
#include "util/feedback.h"

namespace spectramap {

struct FrameStartedEvent {
    std::int64_t index = 0;    // frames handled before this one
    std::optional<int> total;  // frames in the run, when the source knows (a replay that does not loop)
    int frameId = 0;
    const std::string& origin;  // where it came from: a cube file, "session.cu3s #4", "camera"
};

// After each frame, processed or failed. The map may be read (copied for display) during the call.
struct FrameDoneEvent {
    const FrameOutcome& outcome;
    const SemanticMap* map = nullptr;  // null until a frame has been read (the map's CRS comes from it)
    const LiveStats& stats;
    std::int64_t index = 0;
    std::optional<int> total;
    double latencyMs = 0;    // arrival to stitched
    std::size_t queued = 0;  // frames waiting after this one
    // The frame's cube, which the callback may move away (the loop is done with it; null for a frame that
    // could not be read), and its class labels after the area filter (row-major; null or empty when the frame
    // failed, and null unless a frame-done callback is set).
    Cube* cube = nullptr;
    const std::vector<std::uint16_t>* labels = nullptr;
};

class RunFeedback : public Feedback {
  public:
    using FrameStartedCallback = std::function<void(const FrameStartedEvent&)>;
    using FrameDoneCallback = std::function<void(const FrameDoneEvent&)>;

    // Set before the run starts.
    void setFrameStartedCallback(FrameStartedCallback callback) { started_ = std::move(callback); }
    void setFrameDoneCallback(FrameDoneCallback callback) { done_ = std::move(callback); }

    // Ends the run after the frame in progress (which still reaches the map); cancel() instead leaves the
    // frame in progress out at its next stage boundary. Thread-safe, callable from the callbacks.
    void stopAfterFrame() { stop_.store(true, std::memory_order_relaxed); }
    bool stopRequested() const { return stop_.load(std::memory_order_relaxed) || isCanceled(); }

    // The loop's side.
    void frameStarted(const FrameStartedEvent& event) const {
        if (started_) started_(event);
    }
    void frameDone(const FrameDoneEvent& event) const {
        if (done_) done_(event);
    }
    bool wantsFrames() const { return static_cast<bool>(done_); }

  private:
    FrameStartedCallback started_;
    FrameDoneCallback done_;
    std::atomic<bool> stop_{false};
};

}  // namespace spectramap
