# GeographicLib as the imported target GeographicLib::GeographicLib. GeographicLib's own CMake package gives
# it; Debian's libgeographiclib-dev ships only FindGeographicLib.cmake (variables), which this wraps.
find_package(GeographicLib CONFIG QUIET)
if(NOT TARGET GeographicLib::GeographicLib)
  list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
  find_package(GeographicLib MODULE QUIET)
  if(GeographicLib_FOUND)
    add_library(GeographicLib::GeographicLib SHARED IMPORTED)
    set_target_properties(GeographicLib::GeographicLib PROPERTIES IMPORTED_LOCATION "${GeographicLib_LIBRARIES}"
                          INTERFACE_INCLUDE_DIRECTORIES "${GeographicLib_INCLUDE_DIRS}")
  endif()
endif()
if(TARGET GeographicLib::GeographicLib)
  set(SPECTRAMAP_GEOGRAPHICLIB_TARGET GeographicLib::GeographicLib)
endif()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SpectramapGeographicLib REQUIRED_VARS SPECTRAMAP_GEOGRAPHICLIB_TARGET
    FAIL_MESSAGE "GeographicLib not found: install libgeographiclib-dev")
