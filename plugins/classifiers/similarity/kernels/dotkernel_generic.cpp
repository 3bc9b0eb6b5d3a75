// The dot-product kernel compiled for generic (compile flags set in core/CMakeLists.txt).
#include "similarity/kernels/dotkernel.h"

namespace spectramap::kernels {
namespace generic_impl {
namespace {
#include "similarity/kernels/dotkernel_impl.inc"
}  // namespace
}  // namespace generic_impl

void dotKernel_generic(const DotKernelArgs& args) {
    generic_impl::dotKernelEntry(args);
}

}  // namespace spectramap::kernels
