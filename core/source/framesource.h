#pragma once
// The pull model every camera source follows (a live camera, a replayed flight, a recorded session): start,
// then ask for the next frame with a timeout until the source says it has ended, then stop. A frame carries
// the cube, where it was taken (pose), when (UTC) and an id that is unique within one run of the source.
//
// A FrameSource is used from one thread at a time (the live runner's reader thread); stop() may be called
// from that thread only. What a source can do (live or recorded, seek, frame count, nominal rate) is in its
// capabilities so callers never probe by trial.
#include <cstdint>
#include <optional>
#include <string>

#include "cube/cube.h"
#include "source/flight.h"
#include "util/error.h"

namespace spectramap {

struct Frame {
    int id = 0;                  // unique within one run (a looping replay renumbers later rounds)
    std::int64_t timeUtcMs = 0;  // capture time, milliseconds since 1970-01-01T00:00:00Z
    FramePose pose;
    Cube cube;
    std::string origin;  // where it came from, for messages: a cube file, "session.cu3s #4", "camera"
    double readMs = 0;   // time the source spent getting the cube into memory (reading, converting)
    std::optional<double> integrationMs;  // the exposure time, when the source knows it
};

struct SourceCapabilities {
    bool live = false;              // frames come from hardware as they are captured (cannot be re-read)
    bool seekable = false;          // seek(index) works
    std::optional<int> frameCount;  // frames in one pass; nullopt when unknown (a live camera)
    std::optional<double> nominalRateHz;  // the rate frames arrive at when nothing throttles them
};

// What next() throws for a frame it cannot read, when it knows which frame that was (a replay does; the
// message names the frame and the file).
class FrameReadError : public Error {
  public:
    FrameReadError(int frameId, const std::string& message) : Error(message), frameId_(frameId) {}
    int frameId() const { return frameId_; }

  private:
    int frameId_;
};

enum class NextStatus {
    Frame,    // `frame` holds the next frame
    Timeout,  // nothing arrived within the timeout; ask again
    End,      // the source has no more frames (a replay that does not loop reached its end)
};

class FrameSource {
  public:
    virtual ~FrameSource() = default;

    // A one-line description for logs and the CLI ("replay of flight.json, 6 frames at recorded times").
    virtual std::string description() const = 0;
    virtual SourceCapabilities capabilities() const = 0;
    // Image size, bands and field of view of the frames (what the georeferencer needs).
    virtual FlightCamera camera() const = 0;
    // What the frames' values are and how raw counts become reflectance (the pipeline's first stage applies
    // the calibration); a recording's own, a camera's processing mode. Default: unknown, nothing to apply.
    virtual Radiometry radiometry() const { return {}; }

    // Starts delivering (a camera starts capturing, a replay starts its clock). Throws Error on failure.
    virtual void start() = 0;
    // Stops delivering; next() then returns End. Idempotent.
    virtual void stop() = 0;
    // Waits at most timeoutMs for the next frame. Throws Error for a frame that cannot be read (naming it);
    // the source stays usable and the next call moves on to the frame after it.
    virtual NextStatus next(int timeoutMs, Frame& frame) = 0;
    // Frames the source itself lost before they reached us (gaps in a recorded session, a camera's
    // overflowing queue), so far.
    virtual std::int64_t lostFrames() const { return 0; }
    // Makes frame `index` (0-based, in one pass) the next one. Throws Error unless capabilities().seekable
    // and 0 <= index < frameCount.
    virtual void seek(int index);
};

const char* nextStatusName(NextStatus status);  // "frame", "timeout", "end"

}  // namespace spectramap
