# The plugin SDK, in the "dev" install component (the spectramap-dev package): the plugin interface headers
# and the core headers they include, and a CMake package, so a plugin is built outside this tree with
#   find_package(Spectramap)  ->  Spectramap::core, spectramap_add_plugin()
# tests/sdk builds examples/classifier-plugin against an installed prefix and checks every header below
# compiles on its own from there: a header that gains an include of a core header not listed fails it.
include(CMakePackageConfigHelpers)

# The interfaces (plugin/), what they include (cube, source, classify types, metadata), and the helpers a
# plugin calls (reference checks, errors, feedback, the parallel loop). Paths relative to core/.
set(SPECTRAMAP_SDK_HEADERS
    plugin/classifierplugin.h plugin/camerasourceplugin.h plugin/pluginkind.h plugin/pluginmetadata.h
    plugin/sourceoptions.h
    classify/spectralclassifier.h classify/referenceset.h spectral/bandaffine.h spectral/bandmask.h
    calibrate/radiometry.h calibrate/radiometriccalibration.h
    cube/cube.h cube/cubemetadata.h cube/labelimage.h cube/sampletype.h geo/pose.h
    source/camerarecord.h source/flight.h source/framesource.h source/sessionframes.h
    source/sourcerequest.h
    util/error.h util/fileerror.h util/feedback.h util/parallel.h util/utctime.h)
foreach(header ${SPECTRAMAP_SDK_HEADERS})
  get_filename_component(folder ${header} DIRECTORY)
  install(FILES ${PROJECT_SOURCE_DIR}/core/${header} DESTINATION ${SPECTRAMAP_SDK_INCLUDE_DIR}/${folder}
          COMPONENT dev)
endforeach()
set_property(GLOBAL PROPERTY SPECTRAMAP_SDK_HEADERS ${SPECTRAMAP_SDK_HEADERS})

set(SPECTRAMAP_CMAKE_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Spectramap)
install(EXPORT SpectramapTargets NAMESPACE Spectramap:: DESTINATION ${SPECTRAMAP_CMAKE_PACKAGE_DIR}
        COMPONENT dev)
# Relative to the prefix, so an out-of-tree plugin installs beside the built-in ones.
set(SPECTRAMAP_SDK_PLUGIN_INSTALL_DIR ${SPECTRAMAP_PLUGIN_INSTALL_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/SpectramapConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/sdk/SpectramapConfig.cmake
    INSTALL_DESTINATION ${SPECTRAMAP_CMAKE_PACKAGE_DIR}
    PATH_VARS SPECTRAMAP_SDK_INCLUDE_DIR SPECTRAMAP_SDK_PLUGIN_INSTALL_DIR)
# The plugin interfaces are versioned by their IIDs; the package follows the project's version.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/sdk/SpectramapConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/sdk/SpectramapConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/sdk/SpectramapConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/FindSpectramapOpenCV.cmake
        DESTINATION ${SPECTRAMAP_CMAKE_PACKAGE_DIR} COMPONENT dev)
