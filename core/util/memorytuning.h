#pragma once
// Keeps freed memory in the process for the next frame. A pipeline frees and allocates the same
// frame-sized arrays (labels, scores, region images) every frame; glibc returns large blocks to the system
// at once (mmap/munmap, heap trimming), so each frame pays fresh-page faults again, which on a virtual
// machine that hands free pages back to its host cost several microseconds per 4 KiB page. Cube buffers
// themselves are recycled by cubebufferpool.h.
#include <cstddef>

namespace spectramap {

// Call once at program start (the CLI and the workstation do).
void keepFreedMemoryForReuse();

// Touches `bytes` of heap memory in the calling thread and frees it again, so the first frame's arrays
// reuse mapped pages instead of faulting in fresh ones (a live run's first frame took 260 ms instead of
// 110). Only useful after keepFreedMemoryForReuse(); blocks stay below its mmap threshold.
void prefaultHeap(std::size_t bytes);

}  // namespace spectramap
