# The kernel library the four built-in classifier plugins share (as Tiled's plugins share libtiled): the
# similarity measures, their optimised classifier and its per-instruction-set dot kernels. Not part of the
# plugin SDK: the host and other plugins know classifiers only by plugin id.
add_library(spectramap_similarity SHARED
    similaritymeasure.cpp similaritymeasure.h
    similarityclassifier.cpp similarityclassifier.h
    classifierfactory.cpp classifierfactory.h
    kernels/dotkernel.h kernels/dotkernel_impl.inc kernels/intdotkernel_impl.inc kernels/dotkerneldispatch.cpp
    kernels/dotkernel_generic.cpp kernels/dotkernel_avx2.cpp kernels/dotkernel_avx512.cpp)
target_include_directories(spectramap_similarity PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(spectramap_similarity PUBLIC spectramap_core)
# Beside libspectramap_core.so: the plugins' RPATH ($ORIGIN/..) finds both.
set_target_properties(spectramap_similarity PROPERTIES INSTALL_RPATH "$ORIGIN")
install(TARGETS spectramap_similarity LIBRARY DESTINATION ${SPECTRAMAP_CORE_INSTALL_DIR})

# The classification hot loop, compiled once per instruction set and chosen at run time (see dotkernel.h).
set_source_files_properties(kernels/dotkernel_avx2.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-O3;-Wno-psabi")
set_source_files_properties(kernels/dotkernel_avx512.cpp
    PROPERTIES COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vl;-mavx512dq;-mavx2;-mfma;-O3;-mprefer-vector-width=512;-Wno-maybe-uninitialized")
set_source_files_properties(kernels/dotkernel_generic.cpp
    PROPERTIES COMPILE_OPTIONS "-O3;-Wno-psabi")

# The epilogue's sqrt stays one instruction (and vectorises) when it need not set errno, which nothing reads.
set_source_files_properties(similarityclassifier.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")

# Its oracle, the plain double-precision definition of every measure, is test code: tests/support.
