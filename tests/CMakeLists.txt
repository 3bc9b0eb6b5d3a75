find_package(GTest REQUIRED)
include(GoogleTest)

# Real public data lives outside the repository (../shared/data); tests skip with a message where it is absent.
set(SPECTRAMAP_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of the shared test data")

file(GLOB SPECTRAMAP_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(spectramap_unit_tests ${SPECTRAMAP_UNIT_TEST_SOURCES})
target_include_directories(spectramap_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(spectramap_unit_tests PRIVATE spectramap_core GDAL::GDAL GTest::gtest GTest::gtest_main)
target_compile_definitions(spectramap_unit_tests PRIVATE
    SPECTRAMAP_SHARED_DATA_DIR="${SPECTRAMAP_SHARED_DATA_DIR}"
    SPECTRAMAP_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(spectramap_unit_tests DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SPECTRAMAP_PLUGIN_PATH=${SPECTRAMAP_PLUGIN_BUILD_DIR}")
add_subdirectory(plugins)
add_subdirectory(cuvis)

add_subdirectory(cli)
if(SPECTRAMAP_BUILD_GUI)
  add_subdirectory(gui)
endif()
