#include "util/memorytuning.h"

#include <malloc.h>

#include <cstdlib>
#include <vector>

namespace spectramap {

void keepFreedMemoryForReuse() {
    // Blocks up to 64 MiB come from the heap (reused), and freed heap memory stays mapped up to 1 GiB.
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

void prefaultHeap(std::size_t bytes) {
    constexpr std::size_t kBlockBytes = 8u << 20;  // under the 64 MiB mmap threshold: heap memory
    constexpr std::size_t kPageBytes = 4096;
    std::vector<void*> blocks;
    for (std::size_t done = 0; done < bytes; done += kBlockBytes) {
        auto* block = static_cast<volatile unsigned char*>(std::malloc(kBlockBytes));
        if (!block) break;
        for (std::size_t i = 0; i < kBlockBytes; i += kPageBytes) block[i] = 0;
        blocks.push_back(const_cast<unsigned char*>(block));
    }
    for (void* block : blocks) std::free(block);
}

}  // namespace spectramap
