#include "util/memorytuning.h"

#include <malloc.h>

namespace spectramap {

void keepFreedMemoryForReuse() {
    // Blocks up to 64 MiB come from the heap (reused), and freed heap memory stays mapped up to 1 GiB.
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

}  // namespace spectramap
