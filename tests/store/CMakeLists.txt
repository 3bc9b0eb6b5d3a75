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
# process --publish into a GeoPackage store, on the CLI tests' demo flight; then the listing names the run.
set(CLI_DEMO ${CMAKE_BINARY_DIR}/tests/cli/work/demo)
add_test(NAME cli.process-publish-gpkg
         COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh 0 "published flight d1 [(][0-9]+ features, 2 frames[)] to .*team[.]gpkg in"
                 -- $<TARGET_FILE:spectramap-cli> process --flight ${CLI_DEMO} --measure sam
                 --out ${STORE_TEST_WORK}/cli-d1.gpkg --publish ${STORE_TEST_WORK}/cli-team/team.gpkg --flight-id d1)
add_test(NAME cli.process-publish-gpkg-setup COMMAND ${CMAKE_COMMAND} -E rm -rf ${STORE_TEST_WORK}/cli-team)
add_test(NAME cli.process-publish-gpkg-mkdir COMMAND ${CMAKE_COMMAND} -E make_directory ${STORE_TEST_WORK}/cli-team)
set_tests_properties(cli.process-publish-gpkg-setup PROPERTIES FIXTURES_SETUP cli_team_clean)
set_tests_properties(cli.process-publish-gpkg-mkdir PROPERTIES FIXTURES_SETUP cli_team_dir FIXTURES_REQUIRED cli_team_clean)
set_tests_properties(cli.process-publish-gpkg PROPERTIES FIXTURES_REQUIRED "demo_flight;cli_team_dir"
                     FIXTURES_SETUP cli_team_store)
add_test(NAME cli.flights-json-gpkg
         COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh 0 "\"classifier\": \"classifiers.sam\",.*\"flight_id\": \"d1\",.*\"library_sha256\": \"[0-9a-f]{64}\""
                 -- bash -c "$<TARGET_FILE:spectramap-cli> flights --store ${STORE_TEST_WORK}/cli-team/team.gpkg --json | tr -d '\\n'")
set_tests_properties(cli.flights-json-gpkg PROPERTIES FIXTURES_REQUIRED cli_team_store)
# publish --map with the run's library and classifier: the listing records them.
add_test(NAME cli.publish-with-run
         COMMAND ${CMAKE_SOURCE_DIR}/tests/cli/expect.sh 0 "\"classifier\": \"classifiers.sid\",.*\"flight_id\": \"d2\",.*\"library_sha256\": \"[0-9a-f]{64}\",.*\"threshold\": 0.5"
                 -- bash -c "$<TARGET_FILE:spectramap-cli> publish --map ${STORE_TEST_WORK}/cli-d1.gpkg --to ${STORE_TEST_WORK}/cli-team/team.gpkg --flight-id d2 --library ${CLI_DEMO}/library.json --classifier classifiers.sid --threshold 0.5 >/dev/null && $<TARGET_FILE:spectramap-cli> flights --store ${STORE_TEST_WORK}/cli-team/team.gpkg --json | tr -d '\\n'")
set_tests_properties(cli.publish-with-run PROPERTIES FIXTURES_REQUIRED cli_team_store)
