# spectramap_core: every algorithm and file format, headless (QtCore at most, never QtGui/QtWidgets).
# Its folders follow the data flow, lowest first; each includes only from itself and those before it:
#   util < cube < spectral < calibrate < classify < evaluate < geo < segment < map < export < store < flightlog < source < plugin < pipeline < demo
# (tests/tools/check_includes.py checks it, as the CTest test layering.includes.)
file(GLOB_RECURSE SPECTRAMAP_CORE_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# Shared, so the programs and every plugin they load use one copy of core's process-wide state (the frame
# buffer pool above all: with a static core each plugin kept its own, and buffers freed in the program never
# reached the source plugin that reads frames).
add_library(spectramap_core SHARED ${SPECTRAMAP_CORE_SOURCES})
# EXPORT: the plugin SDK's Spectramap::core (cmake/SpectramapSdk.cmake), its headers under include/spectramap.
install(TARGETS spectramap_core EXPORT SpectramapTargets LIBRARY DESTINATION ${SPECTRAMAP_CORE_INSTALL_DIR})
set_target_properties(spectramap_core PROPERTIES EXPORT_NAME core)
target_include_directories(spectramap_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                                                  $<INSTALL_INTERFACE:${SPECTRAMAP_SDK_INCLUDE_DIR}>)
target_link_libraries(spectramap_core
    # Public only what core's headers use: GDAL (the semantic map's features are OGR geometries), OpenCV
    # (segment/ hands cv::Mat images on), QtCore. GeographicLib, matio and GEOS stay inside.
    PUBLIC Qt6::Core OpenCV::imgproc GDAL::GDAL
    # Eigen: the calibration's least squares (core/calibrate), private: no header of core's uses it.
    PRIVATE GeographicLib::GeographicLib PkgConfig::MATIO GEOS::geos_c Eigen3::Eigen)
set_target_properties(spectramap_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(spectramap_core PUBLIC SPECTRAMAP_VERSION="${PROJECT_VERSION}")
# Where the registry looks for plugins, in a generated header only core's sources include: a build-tree path
# as a public definition went into every program, plugin and test compiled against core.
set(SPECTRAMAP_PLUGIN_INSTALL_PATH "${CMAKE_INSTALL_PREFIX}/${SPECTRAMAP_PLUGIN_INSTALL_DIR}")
configure_file(plugin/pluginpaths.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/plugin/pluginpaths.h @ONLY)
target_include_directories(spectramap_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

