# GUI tests: QTest drives the real widgets on the offscreen platform.
find_package(Qt6 REQUIRED COMPONENTS Test)

# spectramap_gui_test(NAME TARGET SOURCE [TIMEOUT S]): a QTest executable on the GUI library, run offscreen, that
# can write demo flights with the real CLI, read the shared data and write screenshots for review.
function(spectramap_gui_test name target source)
  cmake_parse_arguments(ARG "" "TIMEOUT" "" ${ARGN})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE spectramap_gui Qt6::Test)
  target_compile_definitions(${target} PRIVATE SPECTRAMAP_CLI="$<TARGET_FILE:spectramap-cli>"
      SPECTRAMAP_SHARED_DATA_DIR="${SPECTRAMAP_SHARED_DATA_DIR}"
      SPECTRAMAP_GUI_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(${target} spectramap-cli)
  add_test(NAME ${name} COMMAND ${target})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp"
      TIMEOUT ${ARG_TIMEOUT})
endfunction()

spectramap_gui_test(gui.mainwindow spectramap_gui_tests test_mainwindow.cpp)

# The mapping workflow: library editing with undo, overrides, polygons, flight processing, map canvas, export.
spectramap_gui_test(gui.workstation spectramap_workstation_tests test_workstation.cpp TIMEOUT 600)
# The workstation the crash-recovery test kills.
add_executable(spectramap_crash_child crashchild.cpp)
target_link_libraries(spectramap_crash_child PRIVATE spectramap_gui)
target_compile_definitions(spectramap_workstation_tests PRIVATE
    SPECTRAMAP_CRASH_CHILD="$<TARGET_FILE:spectramap_crash_child>")
add_dependencies(spectramap_workstation_tests spectramap_crash_child)
# The same screenshots on a real X server (Xvfb, xcb platform): what a person sees, fonts and all.
# Not in the sanitizer tree: libxkbcommon-x11 (under Qt's xcb platform) reads past a buffer in strndup at
# connection time, which AddressSanitizer stops on; the offscreen GUI tests cover our code there.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN AND SPECTRAMAP_SANITIZE STREQUAL "")
  add_test(NAME gui.screenshots.xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:spectramap_workstation_tests> writesScreenshots)
  set_tests_properties(gui.screenshots.xvfb PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=/tmp"
      TIMEOUT 600)
endif()
# The Calibration dialog on a raw flight: dark and white cubes, panels drawn on the frame, Compute, Apply (the
# flight file, the calibrated classification, the raw/calibrated plot), the session, bad inputs.
spectramap_gui_test(gui.calibration spectramap_calibration_tests test_calibration.cpp)
if(XVFB_RUN AND SPECTRAMAP_SANITIZE STREQUAL "")
  add_test(NAME gui.calibration.screenshots.xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:spectramap_calibration_tests> writesScreenshots)
  set_tests_properties(gui.calibration.screenshots.xvfb PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=/tmp"
      TIMEOUT 600)
endif()
# File > Import Flight...: a field team's frames and drone log (demo-data --terrain) filled in, previewed (the
# time offset, the frames kept and left out, the track and footprints on the canvas), saved, opened and
# processed; bad inputs end in the window's error with nothing written.
# Also a Cuvis session (.cu3s, tests/support/importsession.h through spectramap_make_import_case) read through
# the fake-SDK Cuvis plugin, and the same session without the plugin.
spectramap_gui_test(gui.import-flight spectramap_import_flight_tests test_importflight.cpp)
target_compile_definitions(spectramap_import_flight_tests PRIVATE
    SPECTRAMAP_MAKE_IMPORT_CASE="$<TARGET_FILE:spectramap_make_import_case>"
    SPECTRAMAP_FAKE_CUVIS_PLUGIN_DIR="${PROJECT_BINARY_DIR}/tests/cuvis/plugins"
    SPECTRAMAP_PLUGIN_BUILD_DIR="${SPECTRAMAP_PLUGIN_BUILD_DIR}")
add_dependencies(spectramap_import_flight_tests spectramap_make_import_case spectramap_source_cuvis_fake)
if(XVFB_RUN AND SPECTRAMAP_SANITIZE STREQUAL "")
  add_test(NAME gui.import-flight.screenshots.xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:spectramap_import_flight_tests> writesScreenshots)
  set_tests_properties(gui.import-flight.screenshots.xvfb PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=/tmp"
      TIMEOUT 300)
endif()
# A real scene from another sensor (an EnMAP tile): the Bands tab, the plot's gaps, classes clicked on it,
# the band selection reaching the classifier and the session.
spectramap_gui_test(gui.realscene spectramap_realscene_tests test_realscene.cpp)
if(XVFB_RUN AND SPECTRAMAP_SANITIZE STREQUAL "")
  add_test(NAME gui.realscene.screenshots.xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:spectramap_realscene_tests> writesScreenshots)
  set_tests_properties(gui.realscene.screenshots.xvfb PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=/tmp"
      TIMEOUT 300)
endif()
# The Accuracy dialog, driven on a synthetic scene (always), on Salinas-A / Samson (when shared data is there),
# and on a processed demo flight (the Map tab).
spectramap_gui_test(gui.accuracy spectramap_accuracy_tests test_accuracydialog.cpp)
# The spectral plot (pins, legend, value unit, image export) and the picked-pixel marker on the frame.
spectramap_gui_test(gui.plot spectramap_plot_tests test_spectrumplot.cpp)
# The session: opening another flight, opening a path by what it is, the status after a run and a cancel,
# work that closing would lose.
spectramap_gui_test(gui.session spectramap_session_tests test_session.cpp TIMEOUT 600)
# Rough edges: New Library, Delete key, toolbar, shortcuts, thresholds, readouts, feature dock, frame labels.
spectramap_gui_test(gui.details spectramap_details_tests test_details.cpp TIMEOUT 600)

# Menus and dialogs in each language: mnemonics, label buddies, plugin names (the .qm files of the build).
add_executable(spectramap_translation_tests test_translations.cpp)
target_link_libraries(spectramap_translation_tests PRIVATE spectramap_gui Qt6::Test)
target_compile_definitions(spectramap_translation_tests PRIVATE SPECTRAMAP_QM_DIR="${PROJECT_BINARY_DIR}/translations")
add_dependencies(spectramap_translation_tests spectramap_lrelease)
add_test(NAME gui.translations COMMAND spectramap_translation_tests)
set_tests_properties(gui.translations PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp")
# The session state (Workspace and its JSON), the job helper, and opening user files off the GUI thread.
spectramap_gui_test(gui.workspace spectramap_workspace_tests test_workspace.cpp)

# The SDK's example classifier (examples/classifier-plugin) built from its sources into a folder of its own, put
# on the plugin path of a workstation test: a classifier the product does not ship, in the classifier list
# with its own threshold unit, classifying and mapping. (tests/sdk builds the same example out of tree against
# the installed SDK, for the CLI.)
set(SPECTRAMAP_EXAMPLE_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/example-plugins)
set(example_dir ${PROJECT_SOURCE_DIR}/examples/classifier-plugin)
spectramap_add_plugin(spectramap_test_example_chebyshev OUTPUT_DIR ${SPECTRAMAP_EXAMPLE_PLUGIN_DIR}
    SOURCES ${example_dir}/chebyshevplugin.cpp ${example_dir}/chebyshevclassifier.cpp
            ${example_dir}/chebyshevclassifier.h ${example_dir}/chebyshev.json)
spectramap_gui_test(gui.example-plugin spectramap_example_plugin_tests test_exampleplugin.cpp)
add_dependencies(spectramap_example_plugin_tests spectramap_test_example_chebyshev)
set_tests_properties(gui.example-plugin PROPERTIES ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp;SPECTRAMAP_PLUGIN_PATH=${SPECTRAMAP_EXAMPLE_PLUGIN_DIR}")
# The workstation's own command line: a VRT on purpose, as in the CLI.
add_test(NAME gui.command-line-allow-vrt
         COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh 0 "--allow-vrt +Read GDAL virtual rasters" --
                 $<TARGET_FILE:spectramap> --help)
set_tests_properties(gui.command-line-allow-vrt PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp")
# The Live dialog's settings form, from the options the (fake-SDK) Cuvis plugin declares.
spectramap_gui_test(gui.live-dialog spectramap_live_dialog_tests test_livedialog.cpp)
add_dependencies(spectramap_live_dialog_tests spectramap_source_cuvis_fake)
set_tests_properties(gui.live-dialog PROPERTIES ENVIRONMENT
    "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp;SPECTRAMAP_PLUGIN_PATH=${PROJECT_BINARY_DIR}/tests/cuvis/plugins")
# The team map (Map > Open Team Map, Publish Flight) on GeoPackage stores; on Xvfb its screenshot; and the
# PostGIS case inside a throw-away cluster (pg_virtualenv, as tests/store does; exit 77 where none starts).
spectramap_gui_test(gui.teammap spectramap_teammap_tests test_teammap.cpp TIMEOUT 600)
if(XVFB_RUN AND SPECTRAMAP_SANITIZE STREQUAL "")
  add_test(NAME gui.teammap.screenshots.xvfb
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:spectramap_teammap_tests> writesScreenshots)
  set_tests_properties(gui.teammap.screenshots.xvfb PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=xcb;XDG_RUNTIME_DIR=/tmp"
      TIMEOUT 600)
endif()
add_test(NAME gui.teammap.postgis COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/teammap_postgis.sh
         $<TARGET_FILE:spectramap_teammap_tests> ${CMAKE_CURRENT_BINARY_DIR}/teammap-postgis)
set_tests_properties(gui.teammap.postgis PROPERTIES SKIP_RETURN_CODE 77 RESOURCE_LOCK postgis TIMEOUT 600
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp")
