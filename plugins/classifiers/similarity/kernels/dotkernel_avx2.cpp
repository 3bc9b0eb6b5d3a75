// The dot-product kernel compiled for avx2 (compile flags set in core/CMakeLists.txt).
#include <immintrin.h>

#include "similarity/kernels/dotkernel.h"

namespace spectramap::kernels {
namespace avx2_impl {
namespace {
#include "similarity/kernels/dotkernel_impl.inc"
#include "similarity/kernels/intdotkernel_impl.inc"
}  // namespace
}  // namespace avx2_impl

void dotKernel_avx2(const DotKernelArgs& args) {
    avx2_impl::dotKernelEntry(args);
}

void intDotKernel_avx2(const IntDotKernelArgs& args) {
    avx2_impl::intDotKernelEntry(args);
}

}  // namespace spectramap::kernels
