#pragma once
// Frame cubes handed back by the pipeline (FrameSource::recycle), kept for a source to fill again. A source
// that reads every frame into fresh memory pays its page faults each time (on some virtual machines seconds
// per full-size frame); one that refills a few circulating buffers pays them once. Bounded; thread-safe
// (cubes come back from the processing thread while the source reads on its own).
#include <mutex>
#include <vector>

#include "cube/cube.h"
#include "cube/cubebufferpool.h"

namespace spectramap {

class CubeRecycler {
  public:
    explicit CubeRecycler(int capacity = kMaxPooledBuffers) : capacity_(capacity) {}

    // Keeps the cube when there is room (and it holds memory); otherwise it is freed here.
    void give(Cube&& cube);
    // A kept cube of any shape (for readers that check the shape themselves), or an empty cube.
    Cube take();
    // A kept cube of exactly this shape and type, or a new one (uninitialised samples). Metadata cleared.
    Cube take(int height, int width, int bands, SampleType type);
    int size() const;
    int capacity() const { return capacity_; }

  private:
    int capacity_;
    mutable std::mutex mutex_;
    std::vector<Cube> kept_;
};

}  // namespace spectramap
