#include "cube/cubebufferpool.h"

#include <mutex>
#include <new>
#include <utility>
#include <vector>

namespace spectramap {

namespace {
constexpr std::align_val_t kAlignment{64};  // one cache line, and enough for any SIMD width we use

class Pool {
  public:
    ~Pool() {
        for (auto& [buffer, bytes] : kept_) ::operator delete[](buffer, kAlignment);
    }
    std::byte* take(std::size_t bytes) {
        std::lock_guard lock(mutex_);
        for (auto it = kept_.begin(); it != kept_.end(); ++it) {
            if (it->second != bytes) continue;
            std::byte* buffer = it->first;
            kept_.erase(it);
            return buffer;
        }
        return nullptr;
    }
    bool keep(std::byte* buffer, std::size_t bytes) {
        std::lock_guard lock(mutex_);
        if (static_cast<int>(kept_.size()) >= kMaxPooledBuffers) return false;
        kept_.emplace_back(buffer, bytes);
        return true;
    }
    int size() {
        std::lock_guard lock(mutex_);
        return static_cast<int>(kept_.size());
    }

  private:
    std::mutex mutex_;
    std::vector<std::pair<std::byte*, std::size_t>> kept_;
};

Pool& pool() {
    static Pool instance;
    return instance;
}
}  // namespace

std::byte* acquireCubeBuffer(std::size_t bytes) {
    if (bytes >= kPooledBufferMinBytes)
        if (std::byte* kept = pool().take(bytes)) return kept;
    return static_cast<std::byte*>(::operator new[](bytes, kAlignment));
}

void releaseCubeBuffer(std::byte* buffer, std::size_t bytes) {
    if (!buffer) return;
    if (bytes >= kPooledBufferMinBytes && pool().keep(buffer, bytes)) return;
    ::operator delete[](buffer, kAlignment);
}

int pooledCubeBuffers() {
    return pool().size();
}

}  // namespace spectramap
