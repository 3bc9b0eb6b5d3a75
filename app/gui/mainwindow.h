#pragma once
// The workstation's main window: in the centre the frame view (false RGB + label overlay + polygons) and the
// map canvas as tabs; frames, library, classification, spectral plot and feature attributes as docks.
// It holds the actions (MainActions builds the menus and toolbars) and the docks (MainDocks) and routes
// between the parts: the session state is the Workspace's, FrameView and MapView present it (and run the
// classification, flight and live jobs), FileOpener reads user files off the GUI thread, LibraryFiles does
// the library's file operations, RecentFiles, ClassFromPixel, StatusReadouts and SessionRecovery the rest.
#include <QMainWindow>
#include <QPointer>

#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>

#include "addclassdialog.h"
#include "cube/cube.h"
#include "exportdialog.h"
#include "frameclassification.h"
#include "pipeline/flightprocessor.h"
#include "sessionautosave.h"
#include "source/flight.h"
#include "source/sourcerequest.h"
#include "spectral/spectrallibrary.h"

class QListWidget;
class QDoubleSpinBox;
class QProgressDialog;
class QTabWidget;
class QTableWidget;

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

class AccuracyDialog;
class BackgroundJob;
class CalibrationDialog;
class ClassFromPixel;
class ClassificationPanel;
class FileOpener;
class FrameView;
class ImportFlightDialog;
class ImageView;
class LibraryDocument;
class LibraryFiles;
class LibraryPanel;
class LiveJob;
struct MainActions;
class MapCanvas;
class MapView;
class RecentFiles;
class SessionRecovery;
class SpectrumPlot;
class StatusReadouts;
class TeamMapPanel;
class TeamMapView;
class Workspace;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    // Without a registry the window scans the default plugin search path.
    explicit MainWindow(QWidget* parent = nullptr, std::shared_ptr<PluginRegistry> registry = nullptr);
    ~MainWindow() override;

    // Every open reads the user's file off the GUI thread (BackgroundJob) with a progress dialog that can
    // cancel it; the call runs the event loop until the file is read and shown, so the window stays
    // responsive (a hanging file never freezes it). Opening something else meanwhile supersedes the open:
    // its result is dropped and it returns false without an error. Each returns false after showing the
    // error in a dialog (or, with dialogs disabled, only storing it).
    bool openCube(const QString& path);
    // Opens a flight folder or file, a library or a cube by what it is (detectInputKind): what `spectramap
    // PATH` and a file manager's "Open with" do.
    bool openPath(const QString& path);
    // A new session: the previous map is cleared (after offering to export it, when it is not exported), and
    // the flight's own library offered in place of the current one.
    bool openFlight(const QString& path);
    bool openLibrary(const QString& path);
    bool newLibrary();  // an empty library in place of the current one (asking to save it first)
    bool saveLibrary(const QString& path);  // saveLibraryJson; the path becomes the library's file
    // Adds the classes of any library file (JSON, ENVI .sli, USGS, ECOSTRESS, CSV), as one undoable edit.
    bool importLibrary(const QString& path);
    // Writes the library as JSON or, for .sli, an ENVI spectral library on the shown cube's bands when there
    // is one. The library's own file and modified state do not change.
    bool exportLibrary(const QString& path);

    // Processes the open flight with the classification panel's settings (off the GUI thread, with a progress
    // dialog); the map canvas grows frame by frame. false when there is no flight or library, or a run goes.
    bool processFlight();
    void cancelProcessing();
    bool isProcessing() const;
    // The last processing's map (nullptr before); partial after a cancel.
    std::shared_ptr<const ProcessResult> processResult() const;
    bool exportMap(const ExportChoice& choice);
    // What closing or opening another flight would lose, one line each (the library's unsaved changes, a
    // processed or live map not exported since it was made); empty when nothing.
    QStringList unsavedWork() const;
    // Tools > Accuracy Assessment (the Frame tab: needs a cube and a classifier) or Map > Map Accuracy
    // (the Map tab: needs a processed map); nullptr after reporting what is missing.
    AccuracyDialog* openAccuracyAssessment(bool mapTab);

    // Map > Open Team Map...: reads a team map store (a .gpkg path or PG:...) in the background into the
    // Team Map dock and tab (teamMap()->waitForIdle waits for it); an error goes to a dialog, its password
    // hidden. false when the string is empty.
    bool openTeamMap(const QString& store);
    // Map > Publish Flight...: publishes the processed map into a store in the background (the open team
    // map is read again when it is that store). An empty flight id or name takes the CLI's default (the
    // flight's name). false after reporting that there is no processed map or a run goes.
    bool publishFlight(const QString& store, const QString& flightId = {}, const QString& name = {});
    // The flight id and name a publish offers: the open flight's name, as `process --publish` takes it.
    QString defaultFlightId() const;
    TeamMapView* teamMap() const { return teamMap_; }
    TeamMapPanel* teamMapPanel() const { return teamMapPanel_; }
    MapCanvas* teamMapCanvas() const { return teamMapCanvas_; }

    // Tools > Calibration...: the open flight's Calibration dialog (not modal; one at a time: a second call
    // raises it); nullptr after reporting that no flight is open.
    CalibrationDialog* openCalibrationDialog();
    CalibrationDialog* calibrationDialog() const;
    // File > Import Flight...: the Import Flight dialog (not modal; one at a time). Its saved flight is
    // opened as File > Open Flight does (the dialog closes when that worked); its errors are reported here.
    ImportFlightDialog* openImportFlightDialog();
    ImportFlightDialog* importFlightDialog() const;
    // Puts the calibration in the open flight (its cubes declared raw counts) and saves the flight file
    // (atomically: the flight in memory and on disk agree); the shown frame is classified calibrated, and
    // Process Flight and Live take it from the flight. false after reporting why (no flight, a run goes, the
    // file cannot be written: then nothing changed).
    bool applyCalibration(const StoredCalibration& calibration);

    // Live mode: frames from a camera-source plugin mapped as they arrive (see LiveJob); false when a run
    // goes or there is no library.
    bool startLive(const std::string& sourceId, const SourceRequest& request, std::size_t queueCapacity = 2);
    void stopLive();
    bool isLive() const;
    LiveJob* liveJob() const { return liveJob_; }

    // Crash recovery (see SessionAutosave): the session a crashed workstation left, if any; recovering opens
    // its flight or cube, its library as edited (modified, undo shows the saved file), its settings and its
    // processed map. offerRecovery asks the user (returns true when a session was recovered).
    std::optional<RecoverableSession> recoverableSession() const;
    bool recoverSession(const RecoverableSession& session);
    bool offerRecovery();
    SessionAutosave* autosave() const { return autosave_; }

    // Runs on the worker thread before every user file is read (tests make an open slow or block it).
    using OpenHook = std::function<void(const QString& path)>;
    void setOpenHookForTests(OpenHook hook);
    // The job that reads flights, cubes and frames (one at a time: a newer open supersedes the older).
    BackgroundJob* openJob() const;
    bool isOpening() const;
    void cancelOpening();  // drops the open in progress

    // Tests run without modal dialogs: errors are kept in lastError() instead, and closing never asks.
    void setDialogsEnabled(bool enabled) { dialogsEnabled_ = enabled; }
    QString lastError() const { return lastError_; }
    // What "Add Class from Pixel" asks; the default runs AddClassDialog. Tests inject an answer.
    using ClassPrompt = std::function<std::optional<NewClassInfo>(const NewClassInfo& suggestion)>;
    void setClassPrompt(ClassPrompt prompt) { classPrompt_ = std::move(prompt); }

    // Adds a class from the last picked pixel (asking through the prompt); false when nothing is picked, the
    // prompt was canceled or the library refused the class (duplicate name).
    bool addClassFromPickedPixel();
    bool addClassFromPickedPixel(const NewClassInfo& info);
    void pickPixel(int x, int y);
    std::optional<QPoint> pickedPixel() const;

    Workspace* workspace() const { return workspace_; }
    const Cube* currentCube() const;
    std::shared_ptr<const Cube> currentCubeShared() const;
    const std::optional<Flight>& flight() const;
    const SpectralLibrary& library() const;
    bool isLibraryModified() const;
    QString libraryPath() const;
    LibraryDocument* libraryDocument() const;
    LibraryPanel* libraryPanel() const { return libraryPanel_; }
    const PluginRegistry& pluginRegistry() const { return *registry_; }
    // A reader of the flight frames that live in a camera session (through the camera's plugin, with the
    // settings Import Flight remembered, sessionsourcesettings.h); a new one per use, since the reads run on
    // worker threads.
    std::shared_ptr<SessionFrameReader> sessionFrameReader() const;
    // The newest classification of the shown cube (nullptr before the first or after a failure).
    const ClassificationOutcome* classification() const;
    ImageView* imageView() const { return imageView_; }
    SpectrumPlot* spectrumPlot() const { return spectrumPlot_; }
    ClassificationPanel* classificationPanel() const { return classificationPanel_; }
    QListWidget* frameList() const { return frameList_; }
    QListWidget* libraryList() const;
    MapCanvas* mapCanvas() const { return mapCanvas_; }
    QTabWidget* centralTabs() const { return centralTabs_; }
    QTableWidget* featureTable() const { return featureTable_; }
    QProgressDialog* progressDialog() const;
    QString mapPositionText() const;
    QString pixelPositionText() const;  // the frame view's "x, y" readout
    // The false-RGB bands of the frame view, chosen by wavelength (nearest band; remembered in the settings).
    void setRgbWavelengths(double redNm, double greenNm, double blueNm);
    std::array<int, 3> rgbBands() const;
    QStringList recentFiles() const;

  signals:
    void classificationUpdated();
    void processingFinished(bool canceled, const QString& error);
    void liveFinished(const QString& error);

  protected:
    void closeEvent(QCloseEvent* event) override;

  private slots:
    void showFrame(int row);

  private:
    void connectActions();
    void runningChanged(bool running);
    bool applyFlight(Flight flight, const QString& path);
    bool showFrameAt(int row);
    bool showFrameId(int frameId);
    void libraryChanged();
    void clearMap();
    void updateTitle();
    void reportError(const QString& title, const QString& message);
    void updateAccuracyDialogs();  // open dialogs get the new map
    void updatePanelOutlines();    // the Calibration dialog's panels on the shown frame
    void startPanelDrawing();

    std::shared_ptr<PluginRegistry> registry_;
    Workspace* workspace_ = nullptr;
    FrameView* frameView_ = nullptr;
    MapView* mapView_ = nullptr;
    ImageView* imageView_ = nullptr;
    SpectrumPlot* spectrumPlot_ = nullptr;
    ClassificationPanel* classificationPanel_ = nullptr;
    FileOpener* opener_ = nullptr;
    LibraryFiles* libraryFiles_ = nullptr;
    std::unique_ptr<ClassFromPixel> classFromPixel_;
    QListWidget* frameList_ = nullptr;
    LibraryPanel* libraryPanel_ = nullptr;
    MapCanvas* mapCanvas_ = nullptr;
    QTabWidget* centralTabs_ = nullptr;
    QTableWidget* featureTable_ = nullptr;
    MapCanvas* teamMapCanvas_ = nullptr;
    TeamMapPanel* teamMapPanel_ = nullptr;
    TeamMapView* teamMap_ = nullptr;
    std::unique_ptr<MainActions> actions_;
    RecentFiles* recentFiles_ = nullptr;
    StatusReadouts* readouts_ = nullptr;
    SessionAutosave* autosave_ = nullptr;
    std::unique_ptr<SessionRecovery> recovery_;
    std::array<QDoubleSpinBox*, 3> rgbSpins_{};
    LiveJob* liveJob_ = nullptr;
    QPointer<CalibrationDialog> calibrationDialog_;
    QPointer<ImportFlightDialog> importFlightDialog_;
    ClassPrompt classPrompt_;
    bool dialogsEnabled_ = true;
    QString lastError_;
};

}  // namespace spectramap::gui
