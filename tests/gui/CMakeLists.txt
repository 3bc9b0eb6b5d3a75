# GUI tests: QTest drives the real widgets on the offscreen platform.
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(spectramap_gui_tests test_mainwindow.cpp)
target_link_libraries(spectramap_gui_tests PRIVATE spectramap_gui Qt6::Test)
target_compile_definitions(spectramap_gui_tests PRIVATE SPECTRAMAP_SHARED_DATA_DIR="${SPECTRAMAP_SHARED_DATA_DIR}"
    SPECTRAMAP_CLI="$<TARGET_FILE:spectramap-cli>"
    SPECTRAMAP_GUI_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(spectramap_gui_tests spectramap-cli)
add_test(NAME gui.mainwindow COMMAND spectramap_gui_tests)
set_tests_properties(gui.mainwindow PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp")

# The mapping workflow: library editing with undo, overrides, polygons, flight processing, map canvas, export.
add_executable(spectramap_workstation_tests test_workstation.cpp)
target_link_libraries(spectramap_workstation_tests PRIVATE spectramap_gui Qt6::Test)
target_compile_definitions(spectramap_workstation_tests PRIVATE
    SPECTRAMAP_CLI="$<TARGET_FILE:spectramap-cli>"
    SPECTRAMAP_GUI_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
# The workstation the crash-recovery test kills.
add_executable(spectramap_crash_child crashchild.cpp)
target_link_libraries(spectramap_crash_child PRIVATE spectramap_gui)
target_compile_definitions(spectramap_workstation_tests PRIVATE
    SPECTRAMAP_CRASH_CHILD="$<TARGET_FILE:spectramap_crash_child>")
add_dependencies(spectramap_workstation_tests spectramap-cli spectramap_crash_child)
add_test(NAME gui.workstation COMMAND spectramap_workstation_tests)
set_tests_properties(gui.workstation PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp"
    TIMEOUT 600)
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
# The Accuracy dialog, driven on a synthetic scene (always) and on Salinas-A / Samson (when shared data is there).
add_executable(spectramap_accuracy_tests test_accuracydialog.cpp)
target_link_libraries(spectramap_accuracy_tests PRIVATE spectramap_gui Qt6::Test)
target_compile_definitions(spectramap_accuracy_tests PRIVATE SPECTRAMAP_SHARED_DATA_DIR="${SPECTRAMAP_SHARED_DATA_DIR}"
    SPECTRAMAP_CLI="$<TARGET_FILE:spectramap-cli>"
    SPECTRAMAP_GUI_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(spectramap_accuracy_tests spectramap-cli)  # the map test makes a demo flight with it
add_test(NAME gui.accuracy COMMAND spectramap_accuracy_tests)
set_tests_properties(gui.accuracy PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp")
# The spectral plot (pins, legend, value unit, image export) and the picked-pixel marker on the frame.
add_executable(spectramap_plot_tests test_spectrumplot.cpp)
target_link_libraries(spectramap_plot_tests PRIVATE spectramap_gui Qt6::Test)
target_compile_definitions(spectramap_plot_tests PRIVATE SPECTRAMAP_CLI="$<TARGET_FILE:spectramap-cli>"
    SPECTRAMAP_GUI_SCREENSHOT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_dependencies(spectramap_plot_tests spectramap-cli)
add_test(NAME gui.plot COMMAND spectramap_plot_tests)
set_tests_properties(gui.plot PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp")
# Menus and dialogs in each language: mnemonics, label buddies, plugin names (the .qm files of the build).
add_executable(spectramap_translation_tests test_translations.cpp)
target_link_libraries(spectramap_translation_tests PRIVATE spectramap_gui Qt6::Test)
target_compile_definitions(spectramap_translation_tests PRIVATE SPECTRAMAP_QM_DIR="${PROJECT_BINARY_DIR}/translations")
add_dependencies(spectramap_translation_tests spectramap_lrelease)
add_test(NAME gui.translations COMMAND spectramap_translation_tests)
set_tests_properties(gui.translations PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp")
# The session: opening another flight, opening a path by what it is, the status after a run and a cancel,
# work that closing would lose.
add_executable(spectramap_session_tests test_session.cpp)
target_link_libraries(spectramap_session_tests PRIVATE spectramap_gui Qt6::Test)
target_compile_definitions(spectramap_session_tests PRIVATE SPECTRAMAP_CLI="$<TARGET_FILE:spectramap-cli>")
add_dependencies(spectramap_session_tests spectramap-cli)
add_test(NAME gui.session COMMAND spectramap_session_tests)
set_tests_properties(gui.session PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp"
    TIMEOUT 600)
# Rough edges: New Library, Delete key, toolbar, shortcuts, thresholds, readouts, feature dock, frame labels.
add_executable(spectramap_details_tests test_details.cpp)
target_link_libraries(spectramap_details_tests PRIVATE spectramap_gui Qt6::Test)
target_compile_definitions(spectramap_details_tests PRIVATE SPECTRAMAP_CLI="$<TARGET_FILE:spectramap-cli>")
add_dependencies(spectramap_details_tests spectramap-cli)
add_test(NAME gui.details COMMAND spectramap_details_tests)
set_tests_properties(gui.details PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp"
    TIMEOUT 600)
