# OpenCV's core and imgproc modules, the only two Spectramap uses, as imported targets OpenCV::core and
# OpenCV::imgproc. Found from Debian's per-module packages (libopencv-core-dev, libopencv-imgproc-dev):
# OpenCVConfig.cmake ships only in libopencv-dev, which pulls every module, VTK and their -dev packages
# (about 1 GB more to install on a new machine) for these two libraries.
find_path(SPECTRAMAP_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
find_library(SPECTRAMAP_OPENCV_CORE_LIBRARY opencv_core)
find_library(SPECTRAMAP_OPENCV_IMGPROC_LIBRARY opencv_imgproc)
if(SPECTRAMAP_OPENCV_INCLUDE_DIR AND EXISTS "${SPECTRAMAP_OPENCV_INCLUDE_DIR}/opencv2/core/version.hpp")
  file(STRINGS "${SPECTRAMAP_OPENCV_INCLUDE_DIR}/opencv2/core/version.hpp" version_lines
       REGEX "#define CV_VERSION_(MAJOR|MINOR|REVISION) ")
  foreach(part MAJOR MINOR REVISION)
    string(REGEX REPLACE ".*#define CV_VERSION_${part} +([0-9]+).*" "\\1" SPECTRAMAP_OPENCV_${part} "${version_lines}")
  endforeach()
  set(SpectramapOpenCV_VERSION
      "${SPECTRAMAP_OPENCV_MAJOR}.${SPECTRAMAP_OPENCV_MINOR}.${SPECTRAMAP_OPENCV_REVISION}")
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SpectramapOpenCV
    REQUIRED_VARS SPECTRAMAP_OPENCV_CORE_LIBRARY SPECTRAMAP_OPENCV_IMGPROC_LIBRARY SPECTRAMAP_OPENCV_INCLUDE_DIR
    VERSION_VAR SpectramapOpenCV_VERSION
    FAIL_MESSAGE "OpenCV core/imgproc not found: install libopencv-core-dev and libopencv-imgproc-dev")
if(SpectramapOpenCV_FOUND AND NOT TARGET OpenCV::core)
  add_library(OpenCV::core SHARED IMPORTED)
  set_target_properties(OpenCV::core PROPERTIES IMPORTED_LOCATION "${SPECTRAMAP_OPENCV_CORE_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${SPECTRAMAP_OPENCV_INCLUDE_DIR}"
                        IMPORTED_NO_SYSTEM TRUE)
  add_library(OpenCV::imgproc SHARED IMPORTED)
  set_target_properties(OpenCV::imgproc PROPERTIES IMPORTED_LOCATION "${SPECTRAMAP_OPENCV_IMGPROC_LIBRARY}"
                        INTERFACE_LINK_LIBRARIES OpenCV::core)
endif()
