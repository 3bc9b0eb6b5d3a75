#pragma once
// The workstation's docks: frames and library on the left, map feature and classification on the right, the
// spectral plot below, each with the object name the window's saved layout knows it by. MainWindow routes
// their signals.

class QListWidget;
class QMainWindow;
class QTableWidget;

namespace spectramap {
struct Flight;
}

namespace spectramap::gui {

class ClassificationPanel;
class LibraryDocument;
class LibraryPanel;
class SpectrumPlot;

struct MainDocks {
    // Builds the docks on `window`; the library panel edits `library`.
    MainDocks(QMainWindow* window, LibraryDocument* library);

    QListWidget* frameList = nullptr;
    LibraryPanel* libraryPanel = nullptr;
    QTableWidget* featureTable = nullptr;
    ClassificationPanel* classificationPanel = nullptr;
    SpectrumPlot* spectrumPlot = nullptr;
};

// The Frames dock's rows: one per frame of the flight, with its height and heading (no row selected).
void listFlightFrames(QListWidget* frameList, const Flight& flight);

}  // namespace spectramap::gui
