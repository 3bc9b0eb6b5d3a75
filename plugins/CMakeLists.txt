# One Qt MODULE per plugin, linked to the shared core, written to the build tree's plugin folder so the
# registry finds it without installing (OUTPUT_DIR overrides that, for test plugins); installed plugins find
# libspectramap_core.so one folder up.
function(spectramap_add_plugin target)
  cmake_parse_arguments(ARG "" "OUTPUT_DIR" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR ${SPECTRAMAP_PLUGIN_BUILD_DIR})
    # A product plugin (test plugins name their own folder): part of the spectramap_programs target.
    set_property(GLOBAL APPEND PROPERTY SPECTRAMAP_PRODUCT_PLUGINS ${target})
  endif()
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE spectramap_core Qt6::Core ${ARG_LIBRARIES})
  # The generator expression stops multi-config generators from appending a per-config subfolder.
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY $<1:${ARG_OUTPUT_DIR}>
                        INSTALL_RPATH "${SPECTRAMAP_PLUGIN_INSTALL_RPATH}")
endfunction()

# spectramap_depends_on_product_plugins(target): the product plugins are built before target, which loads
# them from the build tree. Their one list is the property spectramap_add_plugin fills; nothing else names them.
function(spectramap_depends_on_product_plugins target)
  get_property(plugins GLOBAL PROPERTY SPECTRAMAP_PRODUCT_PLUGINS)
  add_dependencies(${target} ${plugins})
endfunction()

add_subdirectory(classifiers)
add_subdirectory(sources)
