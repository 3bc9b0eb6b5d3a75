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

# The Accuracy dialog, driven on a synthetic scene (always) and on Salinas-A / Samson (when shared data is there).
add_executable(spectramap_accuracy_tests test_accuracydialog.cpp)
target_link_libraries(spectramap_accuracy_tests PRIVATE spectramap_gui Qt6::Test)
target_compile_definitions(spectramap_accuracy_tests PRIVATE SPECTRAMAP_SHARED_DATA_DIR="${SPECTRAMAP_SHARED_DATA_DIR}")
add_test(NAME gui.accuracy COMMAND spectramap_accuracy_tests)
set_tests_properties(gui.accuracy PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen;XDG_RUNTIME_DIR=/tmp")
