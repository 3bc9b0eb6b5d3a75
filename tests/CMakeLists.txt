find_package(GTest REQUIRED)
include(GoogleTest)

# Real public data lives outside the repository (../shared/data); tests skip with a message where it is absent.
set(SPECTRAMAP_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of the shared test data")

file(GLOB SPECTRAMAP_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(spectramap_unit_tests ${SPECTRAMAP_UNIT_TEST_SOURCES})
target_include_directories(spectramap_unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
# The kernel tests reach the similarity kernel library and its double-precision oracle directly.
target_link_libraries(spectramap_unit_tests PRIVATE spectramap_core spectramap_similarity_reference GDAL::GDAL
                      GTest::gtest GTest::gtest_main)
target_compile_definitions(spectramap_unit_tests PRIVATE
    SPECTRAMAP_SHARED_DATA_DIR="${SPECTRAMAP_SHARED_DATA_DIR}"
    SPECTRAMAP_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
gtest_discover_tests(spectramap_unit_tests DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SPECTRAMAP_PLUGIN_PATH=${SPECTRAMAP_PLUGIN_BUILD_DIR}")
add_subdirectory(plugins)
add_subdirectory(cuvis)

add_subdirectory(cli)
add_subdirectory(sdk)
if(SPECTRAMAP_BUILD_GUI)
  add_subdirectory(gui)
endif()

# Every German and Spanish string finished, with no broken ampersands or mnemonics; lupdate runs over the GUI
# sources on copies of the .ts files first, so a tr() string added without a translation fails here.
if(SPECTRAMAP_BUILD_GUI)
  find_package(Python3 COMPONENTS Interpreter)
  if(Python3_Interpreter_FOUND AND TARGET Qt6::lupdate)
    add_test(NAME translations.complete
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/translations/check_translations.py
                     ${PROJECT_SOURCE_DIR}/translations/spectramap_de.ts ${PROJECT_SOURCE_DIR}/translations/spectramap_es.ts
                     --lupdate $<TARGET_FILE:Qt6::lupdate> --sources ${PROJECT_SOURCE_DIR}/app/gui
                     --plugins ${PROJECT_SOURCE_DIR}/plugins)
  endif()
endif()
