#include <cstdlib>
#include <cstring>
#include <string>

#include "similarity/kernels/dotkernel.h"

namespace spectramap::kernels {

void dotKernel_generic(const DotKernelArgs& args);
void dotKernel_avx2(const DotKernelArgs& args);
void dotKernel_avx512(const DotKernelArgs& args);
void intDotKernel_generic(const IntDotKernelArgs& args);
void intDotKernel_avx2(const IntDotKernelArgs& args);
void intDotKernel_avx512(const IntDotKernelArgs& args);

std::string isaName(KernelIsa isa) {
    switch (isa) {
        case KernelIsa::Generic:
            return "generic";
        case KernelIsa::Avx2:
            return "avx2";
        case KernelIsa::Avx512:
            return "avx512";
    }
    return "generic";
}

std::vector<KernelIsa> availableIsas() {
    std::vector<KernelIsa> isas{KernelIsa::Generic};
    __builtin_cpu_init();
    const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    const bool avx512 = avx2 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                        __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
    // SPECTRAMAP_KERNEL caps the level (to test or compare the slower paths on a fast machine).
    const char* limit = std::getenv("SPECTRAMAP_KERNEL");
    const std::string cap = limit ? limit : "avx512";
    const int capLevel = cap == "generic" ? 0 : cap == "avx2" ? 1 : 2;
    if (avx2 && capLevel >= 1) isas.push_back(KernelIsa::Avx2);
    if (avx512 && capLevel >= 2) isas.push_back(KernelIsa::Avx512);
    return isas;
}

KernelIsa bestIsa() {
    static const KernelIsa best = availableIsas().back();
    return best;
}

namespace {
// Every kernel comes in the three builds; this picks one.
template <typename Fn>
Fn forIsa(KernelIsa isa, Fn generic, Fn avx2, Fn avx512) {
    return isa == KernelIsa::Avx512 ? avx512 : isa == KernelIsa::Avx2 ? avx2 : generic;
}
}  // namespace

DotKernelFn dotKernel(KernelIsa isa) {
    return forIsa<DotKernelFn>(isa, dotKernel_generic, dotKernel_avx2, dotKernel_avx512);
}

IntDotKernelFn intDotKernel(KernelIsa isa) {
    return forIsa<IntDotKernelFn>(isa, intDotKernel_generic, intDotKernel_avx2, intDotKernel_avx512);
}

}  // namespace spectramap::kernels
