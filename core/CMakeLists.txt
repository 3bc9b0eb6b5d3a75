# spectramap_core: every algorithm and file format, headless (QtCore at most, never QtGui/QtWidgets).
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
    # GDAL is public: the semantic map's features are OGR geometries.
    PUBLIC Qt6::Core Eigen3::Eigen OpenCV::imgproc GDAL::GDAL
    PRIVATE ${GeographicLib_LIBRARIES} PkgConfig::MATIO GEOS::geos_c)
target_include_directories(spectramap_core PRIVATE ${GeographicLib_INCLUDE_DIRS})
set_target_properties(spectramap_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# The plugin folders only in the build: the installed SDK must not carry this build's paths.
target_compile_definitions(spectramap_core PUBLIC SPECTRAMAP_VERSION="${PROJECT_VERSION}"
    $<BUILD_INTERFACE:SPECTRAMAP_PLUGIN_BUILD_DIR="${SPECTRAMAP_PLUGIN_BUILD_DIR}">
    $<BUILD_INTERFACE:SPECTRAMAP_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/${SPECTRAMAP_PLUGIN_INSTALL_DIR}">)
