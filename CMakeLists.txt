cmake_minimum_required(VERSION 3.25)
project(Spectramap VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Hyperspectral frames to georeferenced semantic maps, with no training data")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
option(SPECTRAMAP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPECTRAMAP_BUILD_GUI "Build the Qt Widgets workstation" ON)
include(cmake/SpectramapSanitizers.cmake)

# Output folders: the plugin registry finds build-tree plugins next to the binaries.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(SPECTRAMAP_PLUGIN_BUILD_DIR ${CMAKE_BINARY_DIR}/lib/spectramap/plugins)
set(SPECTRAMAP_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/spectramap/plugins)
# libspectramap_core.so is private to the package: installed programs find it through their RPATH, plugins
# through theirs (spectramap_plugin_rpath), wherever the prefix is.
set(SPECTRAMAP_CORE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/spectramap)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${SPECTRAMAP_CORE_INSTALL_DIR}")
set(SPECTRAMAP_PLUGIN_INSTALL_RPATH "$ORIGIN/..")
# The plugin SDK (cmake/SpectramapSdk.cmake): headers under include/spectramap, the CMake package beside them.
set(SPECTRAMAP_SDK_INCLUDE_DIR ${CMAKE_INSTALL_INCLUDEDIR}/spectramap)
# What the .deb's spectramap package holds; the SDK goes to the "dev" component (spectramap-dev).
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME runtime)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
if(SPECTRAMAP_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets Charts Svg LinguistTools)
endif()
find_package(SpectramapOpenCV 4 REQUIRED)
# Eigen for linear algebra: linked PRIVATE by core for the calibration's least squares (core/calibrate); no
# header exposes it.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GDAL CONFIG REQUIRED)
# GEOS's C API for the map's fixed-grid overlays (OGR wraps only the floating ones); libgdal-dev needs it.
find_package(GEOS CONFIG REQUIRED)
find_package(SpectramapGeographicLib REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

set(CMAKE_AUTOMOC ON)

add_compile_options(-Wall -Wextra -Wpedantic)
# GCC 12 reports std::string copies as overlapping memcpy (a known false positive, GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-Wno-restrict)
endif()

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(app)
add_subdirectory(resources)
include(cmake/SpectramapSdk.cmake)
add_subdirectory(packaging)
if(SPECTRAMAP_BUILD_GUI)
  add_subdirectory(translations)
endif()

# What the main job runs (packaging/quickstart.sh builds only this): the programs, the product plugins and the
# translations (embedded in the workstation). The test targets come with the default `all`.
add_custom_target(spectramap_programs)
add_dependencies(spectramap_programs spectramap-cli)
spectramap_depends_on_product_plugins(spectramap_programs)
if(SPECTRAMAP_BUILD_GUI)
  add_dependencies(spectramap_programs spectramap)
endif()

if(SPECTRAMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SPECTRAMAP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
