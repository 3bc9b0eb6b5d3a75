#pragma once
// The workstation's menus and toolbars: every action with its text, shortcut, tooltip and object name, in the
// order the menus show them. MainWindow connects them to what they do. The texts are MainWindow's
// (MainWindow::tr), where the translations have them.
#include <array>

class QAction;
class QDoubleSpinBox;
class QMainWindow;
class QMenu;
class QUndoStack;

namespace spectramap::gui {

struct MainActions {
    // Builds the menu bar, the main toolbar and the false-RGB toolbar of `window`; the View menu lists the
    // window's docks, so they are built first. undoStack: the library's (Edit > Undo/Redo and the toolbar's).
    MainActions(QMainWindow* window, QUndoStack* undoStack);

    // File
    QAction* openCube = nullptr;
    QAction* openFlight = nullptr;
    QAction* importFlight = nullptr;  // frames + a drone's flight log into a flight file
    QAction* newLibrary = nullptr;
    QAction* openLibrary = nullptr;
    QAction* saveLibrary = nullptr;
    QAction* saveLibraryAs = nullptr;
    QMenu* recentMenu = nullptr;  // filled by RecentFiles
    QAction* quit = nullptr;
    // Library
    QAction* addClass = nullptr;  // disabled until a pixel is picked
    QAction* pinPixel = nullptr;
    QAction* importClasses = nullptr;
    QAction* exportLibrary = nullptr;
    // Map
    QAction* process = nullptr;
    QAction* exportMap = nullptr;  // disabled until there is a map
    QAction* openTeamMap = nullptr;
    QAction* publishFlight = nullptr;
    QAction* live = nullptr;
    QAction* stopLive = nullptr;  // disabled until a live run goes
    QAction* mapAccuracy = nullptr;
    QAction* zoomMapToFit = nullptr;
    // View, Tools, Help
    QAction* zoomFrameToFit = nullptr;
    QAction* calibration = nullptr;
    QAction* accuracy = nullptr;
    QAction* about = nullptr;
    QAction* aboutPlugins = nullptr;
    QAction* aboutQt = nullptr;
    // The false-RGB toolbar's wavelengths (remembered ones, else 640, 550, 460 nm).
    std::array<QDoubleSpinBox*, 3> rgbSpins{};
};

}  // namespace spectramap::gui
