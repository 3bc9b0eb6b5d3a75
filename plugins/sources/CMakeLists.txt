# Camera-source plugins: one Qt MODULE each, written to the build tree's plugin folder like the classifiers.
function(spectramap_add_source_plugin target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${SPECTRAMAP_PLUGIN_BUILD_DIR})
  endif()
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE spectramap_core Qt6::Core ${ARG_LIBRARIES})
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY $<1:${ARG_OUTPUT_DIR}>)
endfunction()

spectramap_add_source_plugin(spectramap_source_replay SOURCES replay/replayplugin.cpp replay/replay.json)
install(TARGETS spectramap_source_replay LIBRARY DESTINATION ${SPECTRAMAP_PLUGIN_INSTALL_DIR})

add_subdirectory(cuvis)
