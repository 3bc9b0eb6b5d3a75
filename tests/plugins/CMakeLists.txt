# Test-only plugins, written to their own folder so the real registry never sees them:
#   wrongapi:  built for a future ClassifierPlugin/3 interface  -> rejected before any of its code runs
#   oldapi:    built for the old ClassifierPlugin/1 interface   -> rejected before any of its code runs
#   badmeta:   metadata without apiVersion and with a bad id     -> rejected before any of its code runs
#   duplicate: a second "classifiers.sam" whose factory returns null -> rejected as a duplicate, or, when its
#              folder comes first on the search path, loaded in place of the real one
# In a folder of their own (lib-throwing), so the other registry tests never meet them:
#   throwingctor:    its root object's constructor throws        -> recorded as failed, with the message
#   throwingfactory: loads, but createClassifier() throws        -> an Error naming the plugin
set(SPECTRAMAP_TEST_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/lib)
set(SPECTRAMAP_TEST_THROWING_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/lib-throwing)

function(spectramap_add_test_plugin name dir)
  set(target spectramap_test_${name}_plugin)
  add_library(${target} MODULE ${name}plugin.cpp ${name}.json)
  target_link_libraries(${target} PRIVATE spectramap_core Qt6::Core)
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY $<1:${dir}>)
  add_dependencies(spectramap_unit_tests ${target})
endfunction()

foreach(name wrongapi oldapi badmeta duplicate)
  spectramap_add_test_plugin(${name} ${SPECTRAMAP_TEST_PLUGIN_DIR})
endforeach()
foreach(name throwingctor throwingfactory)
  spectramap_add_test_plugin(${name} ${SPECTRAMAP_TEST_THROWING_PLUGIN_DIR})
endforeach()

# The registry tests load the real plugins from the build tree too.
spectramap_depends_on_product_plugins(spectramap_unit_tests)
target_compile_definitions(spectramap_unit_tests PRIVATE
    SPECTRAMAP_TEST_PLUGIN_DIR="${SPECTRAMAP_TEST_PLUGIN_DIR}"
    SPECTRAMAP_TEST_THROWING_PLUGIN_DIR="${SPECTRAMAP_TEST_THROWING_PLUGIN_DIR}")
