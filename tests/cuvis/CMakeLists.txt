# sources.cuvis against a fake of the Cuvis C API: the plugin's logic and error handling without the SDK.
set(fake_dir ${CMAKE_CURRENT_SOURCE_DIR}/../fakes/cuvis)
add_library(spectramap_fake_cuvis STATIC ${fake_dir}/fakecuvis.cpp)
target_include_directories(spectramap_fake_cuvis PUBLIC ${fake_dir})
target_link_libraries(spectramap_fake_cuvis PUBLIC spectramap_core)
set_target_properties(spectramap_fake_cuvis PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The plugin as shipped, linked to the fake, in a folder of its own (the real registry never sees it).
set(SPECTRAMAP_FAKE_CUVIS_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/plugins)
spectramap_add_plugin(spectramap_source_cuvis_fake SOURCES ${SPECTRAMAP_CUVIS_PLUGIN_SOURCES}
                      LIBRARIES spectramap_fake_cuvis OUTPUT_DIR ${SPECTRAMAP_FAKE_CUVIS_PLUGIN_DIR})

add_executable(spectramap_cuvis_tests test_cuvis_source.cpp ${SPECTRAMAP_CUVIS_PLUGIN_SOURCES})
target_include_directories(spectramap_cuvis_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support
                           ${PROJECT_SOURCE_DIR}/plugins/sources/cuvis)
target_link_libraries(spectramap_cuvis_tests PRIVATE spectramap_fake_cuvis GTest::gtest GTest::gtest_main)
target_compile_definitions(spectramap_cuvis_tests PRIVATE
    SPECTRAMAP_SHARED_DATA_DIR="${SPECTRAMAP_SHARED_DATA_DIR}"
    SPECTRAMAP_FAKE_CUVIS_PLUGIN_DIR="${SPECTRAMAP_FAKE_CUVIS_PLUGIN_DIR}")
add_dependencies(spectramap_cuvis_tests spectramap_source_cuvis_fake)
spectramap_depends_on_product_plugins(spectramap_cuvis_tests)
gtest_discover_tests(spectramap_cuvis_tests DISCOVERY_TIMEOUT 60 TEST_PREFIX cuvis.
    PROPERTIES ENVIRONMENT "SPECTRAMAP_PLUGIN_PATH=${SPECTRAMAP_PLUGIN_BUILD_DIR}")
