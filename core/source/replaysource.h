#pragma once
// Replays a recorded flight as a frame source: at the recorded capture times, at a fixed rate or as fast as
// possible, once or looping, seekable. It stands in for a live camera in every test of live mode.
//
// Timing: frame i of pass p is due at start + offset(p, i) on the source's clock, where offset is the
// recorded time since the first frame (pass length: the recorded span plus one median frame interval) or
// (p * n + i) / rate. next() reads the cube and then waits until it is due; a frame due later than the
// timeout away is not read yet (Timeout). The frame's time is its recorded time shifted by whole passes, and
// later passes renumber ids (id + pass * (largest id + 1)) so every frame of a run stays distinct.
#include <memory>

#include "source/flight.h"
#include "source/framesource.h"
#include "source/sessionframes.h"
#include "source/sourcerequest.h"
#include "util/clock.h"

namespace spectramap {

struct ReplayOptions {
    ReplayTiming timing = ReplayTiming::Recorded;
    double rateHz = 0;  // FixedRate: > 0
    bool loop = false;
    // start() prepares the frame buffers a run circulates (see prepareBuffers); off for tests of timing.
    bool prepareBuffers = true;
    // Reads the frames that live in a camera session (FlightFrame::sessionFrame); without one such a frame
    // is an error naming the session and the plugin that reads it.
    std::shared_ptr<SessionFrameReader> sessionFrames;
};

class ReplaySource : public FrameSource {
  public:
    // Throws Error for an empty flight or a FixedRate without a positive rate.
    ReplaySource(Flight flight, ReplayOptions options, std::shared_ptr<Clock> clock = steadyClock());

    std::string description() const override;
    SourceCapabilities capabilities() const override;
    FlightCamera camera() const override { return flight_.camera; }
    Radiometry radiometry() const override { return flight_.radiometry; }
    void start() override;
    void stop() override;
    NextStatus next(int timeoutMs, Frame& frame) override;
    void seek(int index) override;

    const Flight& flight() const { return flight_; }

  private:
    // Frame buffers are written by the kernel (read()) and then read by the pipeline. Where fresh memory is
    // expensive (a virtual machine with shadow page tables charges microseconds per 4 KiB page the first
    // time the kernel and then user space touch it: about 3 s for a full-size 583 MB frame), the first frames
    // of a run would pay that for every buffer. So start() fills the buffers a run circulates (queued, at
    // work, being read: up to kMaxPooledBuffers, fewer for a short flight that does not loop) the way a
    // camera SDK allocates its buffer ring before acquisition; they wait in the cube buffer pool. Only
    // frame-sized buffers (>= 16 MiB).
    void prepareBuffers();
    double offsetMs(long long pass, int index) const;  // due time relative to the start of pass 0

    Flight flight_;
    ReplayOptions options_;
    std::shared_ptr<Clock> clock_;
    double passMs_ = 0;  // Recorded: length of one pass
    int idStride_ = 1;   // largest id + 1
    bool running_ = false;
    double startMs_ = 0;  // clock time pass 0 frame 0 is due
    long long pass_ = 0;
    int index_ = 0;  // next frame within the pass
};

}  // namespace spectramap
