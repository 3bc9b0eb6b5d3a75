// The dot-product kernel compiled for generic (compile flags set in core/CMakeLists.txt).
#include <emmintrin.h>  // SSE2: baseline x86-64

#include "similarity/kernels/dotkernel.h"

namespace spectramap::kernels {
namespace generic_impl {
namespace {
#include "similarity/kernels/dotkernel_impl.inc"
#include "similarity/kernels/intdotkernel_impl.inc"
}  // namespace
}  // namespace generic_impl

void dotKernel_generic(const DotKernelArgs& args) {
    generic_impl::dotKernelEntry(args);
}

void intDotKernel_generic(const IntDotKernelArgs& args) {
    generic_impl::intDotKernelEntry(args);
}

}  // namespace spectramap::kernels
