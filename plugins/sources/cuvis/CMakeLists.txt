# sources.cuvis: built for the real Cubert Cuvis SDK only where it is found. The SDK's FindCuvis.cmake stops
# configuration when the library is missing (even without REQUIRED), so look for the library and header
# ourselves first and only then ask the module for its version. The tests build the same sources against a
# fake of the C API (tests/fakes/cuvis), whatever is found here.
set(SPECTRAMAP_CUVIS_PLUGIN_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cuvisplugin.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cuvissettings.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cuvissource.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cuvis.json CACHE INTERNAL "")

find_library(SPECTRAMAP_CUVIS_LIBRARY NAMES cuvis HINTS /lib/cuvis $ENV{PROGRAMFILES}/Cuvis/bin)
find_path(SPECTRAMAP_CUVIS_INCLUDE_DIR NAMES cuvis.h HINTS /usr/include $ENV{PROGRAMFILES}/Cuvis/sdk/cuvis_c)
set(SPECTRAMAP_CUVIS_VERSION "" CACHE STRING "Cuvis SDK version when its find module is not available (X.Y.Z)")

if(SPECTRAMAP_CUVIS_LIBRARY AND SPECTRAMAP_CUVIS_INCLUDE_DIR)
  set(DOXYGEN_BUILD_DOCUMENTATION OFF CACHE BOOL "" FORCE)  # the module would run Doxygen on every build
  find_package(Cuvis QUIET)
  if(Cuvis_VERSION)
    set(cuvis_version ${Cuvis_VERSION})
  else()
    set(cuvis_version ${SPECTRAMAP_CUVIS_VERSION})
  endif()
  if(NOT cuvis_version)
    message(STATUS "Cuvis SDK found (${SPECTRAMAP_CUVIS_LIBRARY}) but not its version: set SPECTRAMAP_CUVIS_VERSION; "
                   "sources.cuvis NOT built")
    return()
  endif()
  if(cuvis_version VERSION_LESS 3.4)
    message(STATUS "Cuvis SDK ${cuvis_version} is older than 3.4 (cuvis_init takes fewer arguments): sources.cuvis NOT built")
    return()
  endif()
  # Our own shared imported target: the module's cuvis::c is STATIC IMPORTED and gets no RPATH.
  add_library(spectramap_cuvis_sdk SHARED IMPORTED)
  set_target_properties(spectramap_cuvis_sdk PROPERTIES IMPORTED_LOCATION ${SPECTRAMAP_CUVIS_LIBRARY}
                        INTERFACE_INCLUDE_DIRECTORIES ${SPECTRAMAP_CUVIS_INCLUDE_DIR})
  spectramap_add_plugin(spectramap_source_cuvis SOURCES ${SPECTRAMAP_CUVIS_PLUGIN_SOURCES}
                        LIBRARIES spectramap_cuvis_sdk)
  if(cuvis_version VERSION_LESS 3.5)
    target_compile_definitions(spectramap_source_cuvis PRIVATE SPECTRAMAP_CUVIS_API_35=0)
  endif()
  get_filename_component(cuvis_lib_dir ${SPECTRAMAP_CUVIS_LIBRARY} DIRECTORY)
  set_target_properties(spectramap_source_cuvis PROPERTIES
                        INSTALL_RPATH "${SPECTRAMAP_PLUGIN_INSTALL_RPATH};${cuvis_lib_dir}" BUILD_RPATH ${cuvis_lib_dir})
  install(TARGETS spectramap_source_cuvis LIBRARY DESTINATION ${SPECTRAMAP_PLUGIN_INSTALL_DIR})
  message(STATUS "Cuvis SDK ${cuvis_version} found: building sources.cuvis")
else()
  message(STATUS "Cuvis SDK not found (libcuvis in /lib/cuvis, cuvis.h): sources.cuvis is NOT built for the real "
                 "SDK; the tests build it against their fake Cuvis C API")
endif()
