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

# `flight import --frames SESSION` and `process` of the imported flight, the real CLI through the fake plugin:
# the field flight of tests/support/importsession.h (camera 2.5 s behind GPS, a frame without a fix, the
# last frame 60 s after the log). Any folder is a settings folder for the fake SDK.
set(session_work ${CMAKE_CURRENT_BINARY_DIR}/work/import_session)
set(session_cli ${CMAKE_COMMAND} -E env
    "SPECTRAMAP_PLUGIN_PATH=${SPECTRAMAP_FAKE_CUVIS_PLUGIN_DIR}:${SPECTRAMAP_PLUGIN_BUILD_DIR}"
    $<TARGET_FILE:spectramap-cli>)
set(session_settings --source-option settings-dir=${session_work}/demo)
set(expect ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh)
add_test(NAME cuvis.cli.session-import-setup
         COMMAND $<TARGET_FILE:spectramap_make_import_case> ${session_work} --session)
set_tests_properties(cuvis.cli.session-import-setup PROPERTIES FIXTURES_SETUP cuvis_import_session)
add_test(NAME cuvis.cli.session-import COMMAND ${expect} 0
         "Clock: +time offset 2[.]50[0-9] s .*estimated from 10 of 10 camera GPS fixes"
         -- ${session_cli} flight import --frames ${session_work}/flight.cu3s --log ${session_work}/log.ulg
         ${session_settings})
add_test(NAME cuvis.cli.session-import-kept COMMAND ${expect} 0 "Frames: +11 frames kept, 1 left out:"
         -- ${session_cli} flight import --frames ${session_work}/flight.cu3s --log ${session_work}/log.ulg
         ${session_settings} --out ${session_work}/kept.json)
add_test(NAME cuvis.cli.session-import-left-out COMMAND ${expect} 0 "^  frame 12: after the log"
         -- ${session_cli} flight import --frames ${session_work}/flight.cu3s --log ${session_work}/log.ulg
         ${session_settings} --out ${session_work}/imported.json)
set_tests_properties(cuvis.cli.session-import-left-out PROPERTIES FIXTURES_SETUP cuvis_session_imported)
add_test(NAME cuvis.cli.session-process COMMAND ${expect} 0 "11 of 11 frames"
         -- ${session_cli} process --flight ${session_work}/imported.json --library ${session_work}/demo/library.json
         ${session_settings} --out ${session_work}/map.gpkg)
# The session's processing mode (raw) came with the import: process says what the values are.
add_test(NAME cuvis.cli.session-process-radiometry COMMAND ${expect} 0 "^cube values: raw counts, not calibrated"
         -- ${session_cli} process --flight ${session_work}/imported.json --library ${session_work}/demo/library.json
         ${session_settings} --out ${session_work}/map-radiometry.gpkg)
set_tests_properties(cuvis.cli.session-process cuvis.cli.session-process-radiometry PROPERTIES
                     FIXTURES_REQUIRED "cuvis_import_session;cuvis_session_imported")
# The file named once: the import's context, then the plugin's reason.
add_test(NAME cuvis.cli.session-import-missing COMMAND ${expect} 1
         "^spectramap-cli: [^ ]*/none[.]cu3s: reading its camera record through sources[.]cuvis: no such session file$"
         -- ${session_cli} flight import --frames ${session_work}/none.cu3s --log ${session_work}/log.ulg
         ${session_settings})
# A live camera's setting given for a session is refused naming it, not silently ignored.
add_test(NAME cuvis.cli.session-import-camera-option COMMAND ${expect} 1
         "option 'fps' is not for a recording [(]only for: camera, simulated-camera[)]"
         -- ${session_cli} flight import --frames ${session_work}/flight.cu3s --log ${session_work}/log.ulg
         ${session_settings} --source-option fps=8 --out ${session_work}/camera-option.json)
add_test(NAME cuvis.cli.session-import-not-frames COMMAND ${expect} 2
         "log[.]ulg: neither a folder of frames [(]with telemetry[.]csv[)] nor a camera session file [(][.]cu3s[)]"
         -- ${session_cli} flight import --frames ${session_work}/log.ulg --log ${session_work}/log.ulg)
# Without the Cuvis plugin (only the product's plugins on the path): importing a session and processing a
# session flight fail naming sources.cuvis and the file.
set(no_cuvis_cli ${CMAKE_COMMAND} -E env "SPECTRAMAP_PLUGIN_PATH=${SPECTRAMAP_PLUGIN_BUILD_DIR}"
    $<TARGET_FILE:spectramap-cli>)
add_test(NAME cuvis.cli.session-import-without-plugin COMMAND ${expect} 1
         "^spectramap-cli: [^ ]*/flight[.]cu3s: reading its camera record through sources[.]cuvis: no source plugin with id 'sources[.]cuvis'"
         -- ${no_cuvis_cli} flight import --frames ${session_work}/flight.cu3s --log ${session_work}/log.ulg
         --out ${session_work}/without-plugin.json)
add_test(NAME cuvis.cli.session-process-without-plugin COMMAND ${expect} 1
         "^spectramap-cli: frame 0 [(][^ ]*/flight[.]cu3s #0[)]: no source plugin with id 'sources[.]cuvis'"
         -- ${no_cuvis_cli} process --flight ${session_work}/imported.json --library ${session_work}/demo/library.json
         --out ${session_work}/without-plugin.gpkg)
set_tests_properties(cuvis.cli.session-process-without-plugin PROPERTIES FIXTURES_REQUIRED
                     "cuvis_import_session;cuvis_session_imported")
set_tests_properties(cuvis.cli.session-import cuvis.cli.session-import-kept cuvis.cli.session-import-left-out
                     cuvis.cli.session-import-missing cuvis.cli.session-import-not-frames
                     cuvis.cli.session-import-camera-option
                     cuvis.cli.session-import-without-plugin
                     PROPERTIES FIXTURES_REQUIRED cuvis_import_session)

# The imported session flight read by the other commands, like a folder's: live replays it through the host's
# session reader (--session-option: the camera plugin's settings), evaluate --frame reads one measurement and
# gives the same figures as the demo cube it holds (measurement 3 = demo frame 2), and calibrate takes its
# panels from session frames and writes one reflectance cube per measurement (named by it: every frame shares
# the session file), a flight that then processes without the plugin's settings.
set(session_fixtures "cuvis_import_session;cuvis_session_imported")
add_test(NAME cuvis.cli.session-live COMMAND ${expect} 0 "received 11, processed 11, dropped 0, failed 0"
         -- ${session_cli} live --flight ${session_work}/imported.json --library ${session_work}/demo/library.json
         --fast --queue 20 --session-option settings-dir=${session_work}/demo --out ${session_work}/live.gpkg)
add_test(NAME cuvis.cli.session-live-option-without-session COMMAND ${expect} 2
         "--session-option is for a replayed flight whose frames are in a camera session"
         -- ${session_cli} live --flight ${session_work}/demo --fast --session-option settings-dir=/tmp
         --out ${session_work}/live_demo.gpkg)
add_test(NAME cuvis.cli.session-frame-truth COMMAND ${session_cli} classify --cube
         ${session_work}/demo/frames/frame_002.img --library ${session_work}/demo/library.json
         --out ${session_work}/frame2_labels.tif)
set_tests_properties(cuvis.cli.session-frame-truth PROPERTIES FIXTURES_REQUIRED "${session_fixtures}"
                     FIXTURES_SETUP cuvis_session_frame_truth)
add_test(NAME cuvis.cli.session-evaluate-cube COMMAND ${expect} 0 "overall accuracy"
         -- ${session_cli} evaluate --cube ${session_work}/demo/frames/frame_002.img
         --truth ${session_work}/frame2_labels.tif --csv ${session_work}/frame2_cube.csv)
add_test(NAME cuvis.cli.session-evaluate-frame COMMAND ${expect} 0 "overall accuracy"
         -- ${session_cli} evaluate --frame 3 --flight ${session_work}/imported.json ${session_settings}
         --truth ${session_work}/frame2_labels.tif --csv ${session_work}/frame2_session.csv)
set_tests_properties(cuvis.cli.session-evaluate-cube cuvis.cli.session-evaluate-frame PROPERTIES
                     FIXTURES_REQUIRED "${session_fixtures};cuvis_session_frame_truth"
                     FIXTURES_SETUP cuvis_session_evaluated)
add_test(NAME cuvis.cli.session-evaluate-same COMMAND ${CMAKE_COMMAND} -E compare_files
         ${session_work}/frame2_cube.csv ${session_work}/frame2_session.csv)
set_tests_properties(cuvis.cli.session-evaluate-same PROPERTIES FIXTURES_REQUIRED cuvis_session_evaluated)
add_test(NAME cuvis.cli.session-evaluate-no-frame COMMAND ${expect} 1 "imported[.]json: the flight has no frame 1$"
         -- ${session_cli} evaluate --frame 1 --flight ${session_work}/imported.json ${session_settings}
         --truth ${session_work}/frame2_labels.tif)
add_test(NAME cuvis.cli.session-evaluate-cube-of-session COMMAND ${expect} 1
         "is not a frame of the flight .*give --frame ID"
         -- ${session_cli} evaluate --cube ${session_work}/demo/frames/frame_002.img
         --flight ${session_work}/imported.json --truth ${session_work}/frame2_labels.tif)
add_test(NAME cuvis.cli.session-calibrate COMMAND ${expect} 0 "calibration: white-reference from"
         -- ${session_cli} calibrate --flight ${session_work}/imported.json ${session_settings}
         --panel 3:8,8,6,6=0.5 --out ${session_work}/calibrated/flight.json
         --write-cubes ${session_work}/calibrated/cubes)
set_tests_properties(cuvis.cli.session-calibrate PROPERTIES FIXTURES_REQUIRED "${session_fixtures}"
                     FIXTURES_SETUP cuvis_session_calibrated)
add_test(NAME cuvis.cli.session-calibrated-cube COMMAND ${expect} 0 "16 x 16 pixels"
         -- ${session_cli} info ${session_work}/calibrated/cubes/flight_003_reflectance.img)
add_test(NAME cuvis.cli.session-calibrated-process COMMAND ${expect} 0 "11 of 11 frames"
         -- ${session_cli} process --flight ${session_work}/calibrated/flight.json
         --library ${session_work}/demo/library.json --out ${session_work}/calibrated/map.gpkg)
set_tests_properties(cuvis.cli.session-calibrated-cube cuvis.cli.session-calibrated-process PROPERTIES
                     FIXTURES_REQUIRED cuvis_session_calibrated)
set_tests_properties(cuvis.cli.session-live cuvis.cli.session-live-option-without-session
                     cuvis.cli.session-evaluate-no-frame cuvis.cli.session-evaluate-cube-of-session
                     PROPERTIES FIXTURES_REQUIRED "${session_fixtures}")
