// The dot-product kernel compiled for avx512 (compile flags set in core/CMakeLists.txt).
#include <immintrin.h>

#include "similarity/kernels/dotkernel.h"

namespace spectramap::kernels {
namespace avx512_impl {
namespace {
#include "similarity/kernels/dotkernel_impl.inc"
#include "similarity/kernels/intdotkernel_impl.inc"
}  // namespace
}  // namespace avx512_impl

void dotKernel_avx512(const DotKernelArgs& args) {
    avx512_impl::dotKernelEntry(args);
}

void intDotKernel_avx512(const IntDotKernelArgs& args) {
    avx512_impl::intDotKernelEntry(args);
}

}  // namespace spectramap::kernels
