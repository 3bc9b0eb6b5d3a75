# The plugin SDK end to end: install this build to a temporary prefix, compile every installed header on its
# own, build examples/classifier-plugin out of tree against the prefix (find_package(Spectramap) through
# CMAKE_PREFIX_PATH), then load it with SPECTRAMAP_PLUGIN_PATH into the installed spectramap-cli and run it
# through classify, evaluate, bench and process on demo data. Needs the whole build (it installs it all).
add_test(NAME sdk.example-classifier-plugin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sdk_example.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work ${PROJECT_SOURCE_DIR}/examples/classifier-plugin
                 ${CMAKE_CURRENT_SOURCE_DIR}/headers ${CMAKE_CXX_COMPILER} ${CMAKE_GENERATOR})
# Installing and two small CMake projects: minutes on a loaded machine.
set_tests_properties(sdk.example-classifier-plugin PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
