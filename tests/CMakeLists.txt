find_package(GTest REQUIRED)
include(GoogleTest)

# Real public data lives outside the repository (../shared/data); tests skip with a message where it is absent.
set(SPECTRAMAP_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of the shared test data")

# Test support: reference implementations the tests check the product against (the double-precision
# classifier, OpenCV's contour topology) and header-only helpers. Never part of the product.
add_library(spectramap_test_support STATIC support/referenceclassifier.cpp support/referenceclassifier.h
            support/suzukitopology.cpp support/suzukitopology.h)
target_include_directories(spectramap_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(spectramap_test_support PUBLIC spectramap_core spectramap_similarity OpenCV::imgproc)

file(GLOB SPECTRAMAP_UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(spectramap_unit_tests ${SPECTRAMAP_UNIT_TEST_SOURCES})
# The kernel tests reach the similarity kernel library and its double-precision oracle directly.
target_link_libraries(spectramap_unit_tests PRIVATE spectramap_test_support spectramap_bench GDAL::GDAL GTest::gtest
                      GTest::gtest_main)
target_compile_definitions(spectramap_unit_tests PRIVATE
    SPECTRAMAP_SHARED_DATA_DIR="${SPECTRAMAP_SHARED_DATA_DIR}"
    SPECTRAMAP_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    SPECTRAMAP_PLUGIN_BUILD_DIR="${SPECTRAMAP_PLUGIN_BUILD_DIR}"
    SPECTRAMAP_PLUGIN_INSTALL_DIR="${CMAKE_INSTALL_PREFIX}/${SPECTRAMAP_PLUGIN_INSTALL_DIR}")
gtest_discover_tests(spectramap_unit_tests DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SPECTRAMAP_PLUGIN_PATH=${SPECTRAMAP_PLUGIN_BUILD_DIR}")
# The CLI tests' field flight for `flight import` (a PX4 log and a camera record).
add_executable(spectramap_make_import_case tools/make_import_case.cpp)
target_link_libraries(spectramap_make_import_case PRIVATE spectramap_test_support)
find_package(Python3 REQUIRED COMPONENTS Interpreter)  # the checks written in Python (here and in cli/)
add_subdirectory(plugins)
add_subdirectory(cuvis)
add_subdirectory(perf)

add_subdirectory(cli)
add_subdirectory(store)

add_subdirectory(sdk)

# No include runs up the data flow (the order is at the top of check_includes.py), and core stays headless;
# the fixture holds one breach of each kind (a folder up the flow, an unlisted folder, QtGui by path and by
# class name, a plugin including app/) beside allowed includes: all five found, nothing else.
get_target_property(spectramap_qtcore_includes Qt6::Core INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER spectramap_qtcore_includes INCLUDE REGEX "/QtCore$")
list(GET spectramap_qtcore_includes 0 spectramap_qtcore_include)
get_filename_component(spectramap_qt_include_root "${spectramap_qtcore_include}" DIRECTORY)
set(check_includes ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_includes.py)
add_test(NAME layering.includes COMMAND Python3::Interpreter ${check_includes} ${PROJECT_SOURCE_DIR}
         --qt-include-dir ${spectramap_qt_include_root})
set(layering_fixture ${CMAKE_CURRENT_SOURCE_DIR}/tools/layering_fixture)
add_test(NAME layering.checker-fails-on-breaches
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 1 "^5 include[(]s[)] against the data flow"
                 -- ${Python3_EXECUTABLE} ${check_includes} ${layering_fixture} --qt-include-dir ${layering_fixture}/qt)
if(SPECTRAMAP_BUILD_GUI)
  add_subdirectory(gui)
endif()

# Every German and Spanish string finished, with no broken ampersands or mnemonics; lupdate runs over the GUI
# sources on copies of the .ts files first, so a tr() string added without a translation fails here.
if(SPECTRAMAP_BUILD_GUI)
  if(TARGET Qt6::lupdate)
    add_test(NAME translations.complete
             COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/translations/check_translations.py
                     ${PROJECT_SOURCE_DIR}/translations/spectramap_de.ts ${PROJECT_SOURCE_DIR}/translations/spectramap_es.ts
                     --lupdate $<TARGET_FILE:Qt6::lupdate> --sources ${PROJECT_SOURCE_DIR}/app/gui
                     --plugins ${PROJECT_SOURCE_DIR}/plugins)
  endif()
endif()
