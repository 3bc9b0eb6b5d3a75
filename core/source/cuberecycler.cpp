#include "source/cuberecycler.h"

#include <utility>

namespace spectramap {

void CubeRecycler::give(Cube&& cube) {
    if (cube.bytes() == nullptr) return;
    Cube kept = std::move(cube);  // the caller's cube is empty afterwards either way
    std::lock_guard lock(mutex_);
    if (static_cast<int>(kept_.size()) < capacity_) kept_.push_back(std::move(kept));
}

Cube CubeRecycler::take() {
    std::lock_guard lock(mutex_);
    if (kept_.empty()) return Cube();
    Cube cube = std::move(kept_.back());
    kept_.pop_back();
    return cube;
}

Cube CubeRecycler::take(int height, int width, int bands, SampleType type) {
    {
        std::lock_guard lock(mutex_);
        for (auto it = kept_.begin(); it != kept_.end(); ++it) {
            if (it->height() != height || it->width() != width || it->bands() != bands ||
                it->sampleType() != type)
                continue;
            Cube cube = std::move(*it);
            kept_.erase(it);
            cube.metadata() = CubeMetadata{};
            return cube;
        }
    }
    return Cube(height, width, bands, type, false);
}

int CubeRecycler::size() const {
    std::lock_guard lock(mutex_);
    return static_cast<int>(kept_.size());
}

}  // namespace spectramap
