# The team map store (core/store) against real back ends: GeoPackage files here, and a real PostgreSQL
# with PostGIS that postgis_tests.sh starts (pg_virtualenv) for the tests named *PostGis*.
set(STORE_TEST_WORK ${CMAKE_CURRENT_BINARY_DIR}/work)
file(MAKE_DIRECTORY ${STORE_TEST_WORK})
add_executable(spectramap_store_tests test_map_store.cpp test_across_flights.cpp test_store_connection.cpp
               storetestsupport.cpp storetestsupport.h)
target_link_libraries(spectramap_store_tests PRIVATE spectramap_core GDAL::GDAL GTest::gtest GTest::gtest_main)
target_compile_definitions(spectramap_store_tests PRIVATE SPECTRAMAP_CLI="$<TARGET_FILE:spectramap-cli>"
                           SPECTRAMAP_STORE_TEST_WORK="${STORE_TEST_WORK}")
# The children publish through the real program, which must be built (with the classifier it runs).
add_dependencies(spectramap_store_tests spectramap-cli spectramap_classifier_sam)
# Without a server the PostGIS cases skip (GTEST_SKIP); store.postgis runs them inside a throw-away cluster.
gtest_discover_tests(spectramap_store_tests TEST_PREFIX store. DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "SPECTRAMAP_PLUGIN_PATH=${SPECTRAMAP_PLUGIN_BUILD_DIR}")
# One cluster for the whole PostGIS group (pg_virtualenv wraps one command); RESOURCE_LOCK: pg_virtualenv
# takes the first free port from 5432, so two at once under -j could race for it. Exit 77: no server here.
add_test(NAME store.postgis COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/postgis_tests.sh
         $<TARGET_FILE:spectramap_store_tests> $<TARGET_FILE:spectramap-cli> ${STORE_TEST_WORK}/postgis)
set_tests_properties(store.postgis PROPERTIES SKIP_RETURN_CODE 77 RESOURCE_LOCK postgis TIMEOUT 900
    ENVIRONMENT "SPECTRAMAP_PLUGIN_PATH=${SPECTRAMAP_PLUGIN_BUILD_DIR}")
# Bad store strings through the program: clear errors, no password in the output (no server needed).
add_test(NAME cli.bad-store-strings COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_store_test.sh
         $<TARGET_FILE:spectramap-cli> ${STORE_TEST_WORK}/bad-store-strings)
