#pragma once
// Frame-sized cube buffers are kept for the next cube of the same size instead of going back to the system.
// A flight or a live run reads frame after frame of the same size: reusing the memory skips the page faults
// and zeroing of fresh pages (on a virtual machine that returns freed pages to its host, a fresh 583 MB
// frame cost 1.7 s to read and 0.7 s to first touch; a reused buffer reads in 77 ms). Bounded: at most
// kMaxPooledBuffers buffers are kept. Thread-safe.
#include <cstddef>

namespace spectramap {

inline constexpr std::size_t kPooledBufferMinBytes = 16u << 20;  // smaller buffers are not worth keeping
inline constexpr int kMaxPooledBuffers = 4;                      // a live queue of 2 + the frame at work + 1

// 64-byte aligned; a kept buffer of exactly that size when there is one.
std::byte* acquireCubeBuffer(std::size_t bytes);
// Keeps the buffer for reuse (when large enough and the pool has room) or frees it.
void releaseCubeBuffer(std::byte* buffer, std::size_t bytes);
// Buffers kept right now (tests).
int pooledCubeBuffers();

}  // namespace spectramap
