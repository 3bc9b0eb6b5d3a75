#include "mainwindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QListWidget>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>

#include "accuracydialog.h"
#include "backgroundjob.h"
#include "calibrate/radiometriccalibration.h"
#include "calibrationdialog.h"
#include "classfrompixel.h"
#include "classificationpanel.h"
#include "cube/cubereader.h"
#include "exportdialog.h"
#include "fileopener.h"
#include "flightjob.h"
#include "frameview.h"
#include "imageview.h"
#include "importflightdialog.h"
#include "librarydocument.h"
#include "libraryfiles.h"
#include "librarypanel.h"
#include "livedialog.h"
#include "livejob.h"
#include "mainactions.h"
#include "maindocks.h"
#include "mapcanvas.h"
#include "mapview.h"
#include "pipeline/pluginsessionframes.h"
#include "plugin/pluginregistry.h"
#include "pluginsdialog.h"
#include "recentfiles.h"
#include "sessionrecovery.h"
#include "sessionsourcesettings.h"
#include "source/flightcalibration.h"
#include "source/flightframecube.h"
#include "source/inputkind.h"
#include "spectrumplot.h"
#include "statusreadouts.h"
#include "storedialog.h"
#include "teammappanel.h"
#include "teammapview.h"
#include "util/error.h"
#include "workspace.h"

namespace spectramap::gui {

namespace {
Cube readUserCube(const std::string& path) {
    return readCube(path);
}

}  // namespace

MainWindow::MainWindow(QWidget* parent, std::shared_ptr<PluginRegistry> registry)
    : QMainWindow(parent), registry_(registry ? std::move(registry) : std::make_shared<PluginRegistry>()) {
    setWindowTitle(tr("Spectramap[*]"));
    setObjectName("MainWindow");
    workspace_ = new Workspace(this);
    LibraryDocument* libraryDoc = workspace_->libraryDocument();
    imageView_ = new ImageView(this);
    mapCanvas_ = new MapCanvas(this);
    centralTabs_ = new QTabWidget(this);
    centralTabs_->setObjectName("CentralTabs");
    centralTabs_->addTab(imageView_, tr("Frame"));
    centralTabs_->addTab(mapCanvas_, tr("Map"));
    setCentralWidget(centralTabs_);
    const auto errors = [this](const QString& title, const QString& message) { reportError(title, message); };
    const auto showStatus = [this](const QString& text) { statusBar()->showMessage(text); };
    opener_ = new FileOpener(this, errors);
    libraryFiles_ = new LibraryFiles(workspace_, opener_, this, errors, [this] { return dialogsEnabled_; });
    classFromPixel_ = std::make_unique<ClassFromPixel>(workspace_, this, errors);
    connect(libraryFiles_, &LibraryFiles::statusMessage, this, showStatus);
    readouts_ = new StatusReadouts(statusBar());
    // Each tab's position readout belongs to it: a pixel position must not stay on the Map tab, nor a map
    // position on the Frame tab.
    connect(centralTabs_, &QTabWidget::currentChanged, readouts_, &StatusReadouts::clear);
    statusBar()->showMessage(tr("Open a cube or a flight to begin"));
    const MainDocks docks(this, libraryDoc);
    frameList_ = docks.frameList;
    libraryPanel_ = docks.libraryPanel;
    featureTable_ = docks.featureTable;
    classificationPanel_ = docks.classificationPanel;
    spectrumPlot_ = docks.spectrumPlot;
    connect(frameList_, &QListWidget::currentRowChanged, this, &MainWindow::showFrame);
    connect(libraryPanel_, &LibraryPanel::editFailed, this,
            [this](const QString& message) { reportError(tr("Cannot edit the library"), message); });
    connect(libraryPanel_, &LibraryPanel::importRequested, this,
            [this] { libraryFiles_->importWithDialog(); });
    connect(libraryPanel_, &LibraryPanel::exportRequested, this,
            [this] { libraryFiles_->exportWithDialog(); });
    // The team map: its own canvas tab and a dock with the store's flights (before the actions: the View
    // menu lists the docks).
    teamMapCanvas_ = new MapCanvas(this);
    teamMapCanvas_->setObjectName("TeamMapCanvas");
    centralTabs_->addTab(teamMapCanvas_, tr("Team Map"));
    teamMapPanel_ = new TeamMapPanel(teamMapCanvas_, this);
    auto* teamDock = new QDockWidget(tr("Team Map"), this);
    teamDock->setObjectName("TeamMapDock");
    teamDock->setWidget(teamMapPanel_);
    // Below the canvas, a tab beside the spectral plot: the wide flight table fits there.
    addDockWidget(Qt::BottomDockWidgetArea, teamDock);
    if (auto* plotDock = findChild<QDockWidget*>("SpectralPlotDock")) tabifyDockWidget(plotDock, teamDock);
    teamDock->hide();
    teamMap_ = new TeamMapView(teamMapPanel_, this);
    connect(teamMap_, &TeamMapView::errorReported, this, &MainWindow::reportError);
    connect(teamMap_, &TeamMapView::statusMessage, this, showStatus);
    connect(teamMap_, &TeamMapView::opened, this, [this, teamDock] {
        teamDock->show();
        teamDock->raise();
        centralTabs_->setCurrentWidget(teamMapCanvas_);
    });
    connect(teamMap_, &TeamMapView::published, this, [this](const QString& message) {
        if (dialogsEnabled_) QMessageBox::information(this, tr("Flight published"), message);
    });
    actions_ = std::make_unique<MainActions>(this, libraryDoc->undoStack());
    rgbSpins_ = actions_->rgbSpins;
    recentFiles_ = new RecentFiles(actions_->recentMenu, this);
    connect(recentFiles_, &RecentFiles::openRequested, this, &MainWindow::openPath);
    connect(libraryFiles_, &LibraryFiles::fileUsed, recentFiles_, &RecentFiles::add);
    connectActions();
    frameView_ = new FrameView(
        workspace_, registry_, imageView_, spectrumPlot_, classificationPanel_, rgbSpins_,
        [this] { return isLive(); }, this);
    connect(frameView_, &FrameView::statusMessage, this, showStatus);
    connect(frameView_, &FrameView::pixelPicked, actions_->addClass, &QAction::setEnabled);
    connect(frameView_, &FrameView::classificationUpdated, this, &MainWindow::classificationUpdated);
    connect(imageView_, &ImageView::pixelHovered, readouts_, &StatusReadouts::showPixel);
    connect(spectrumPlot_, &SpectrumPlot::wavelengthHovered, readouts_, &StatusReadouts::showWavelength);
    connect(classificationPanel_, &ClassificationPanel::settingsChanged, workspace_,
            [this] { workspace_->setClassificationSettings(classificationPanel_->settings()); });
    connect(libraryDoc, &LibraryDocument::changed, this, &MainWindow::libraryChanged);
    connect(libraryDoc, &LibraryDocument::modifiedChanged, this, [this] { updateTitle(); });
    mapView_ = new MapView(workspace_, registry_, mapCanvas_, featureTable_, readouts_->mapPositionLabel(),
                           this, [this] { return dialogsEnabled_; });
    liveJob_ = mapView_->liveJob();
    connect(mapView_, &MapView::statusMessage, this, showStatus);
    connect(mapView_, &MapView::errorReported, this, &MainWindow::reportError);
    connect(mapView_, &MapView::runningChanged, this, &MainWindow::runningChanged);
    connect(mapView_, &MapView::processingFinished, this, &MainWindow::processingFinished);
    connect(mapView_, &MapView::liveFinished, this, &MainWindow::liveFinished);
    connect(liveJob_, &LiveJob::frameShown, frameView_,
            [this](std::shared_ptr<const Cube> cube, const QImage& rgb, const QImage& overlay, int frameId) {
                if (liveJob_->isRunning()) frameView_->showLiveFrame(std::move(cube), rgb, overlay, frameId);
            });
    classificationPanel_->setRegistry(*registry_);
    connect(workspace_, &Workspace::cubeChanged, this, &MainWindow::updatePanelOutlines);
    connect(imageView_, &ImageView::rectangleDrawn, this, [this](const QRect& pixels) {
        if (calibrationDialog_ && workspace_->currentFrame()) {
            calibrationDialog_->addDrawnPanel(workspace_->frameId(), pixels);
            calibrationDialog_->raise();
        }
    });
    autosave_ = new SessionAutosave(
        SessionAutosave::defaultRoot(), [this] { return workspace_->snapshot(); }, this);
    connect(workspace_, &Workspace::sessionChanged, autosave_,
            [this](bool mapChanged) { autosave_->markDirty(mapChanged); });
    SessionRecovery::Routes routes{[this](const QString& path) { return openFlight(path); },
                                   [this](const QString& path) { return openCube(path); },
                                   [this](int frameId) { return showFrameId(frameId); },
                                   [this](const ProcessResult& result) {
                                       mapView_->showMap(result.map);
                                       actions_->exportMap->setEnabled(!result.map.features().empty());
                                   }};
    recovery_ = std::make_unique<SessionRecovery>(workspace_, opener_, classificationPanel_, autosave_, this,
                                                  std::move(routes));
    workspace_->setClassificationSettings(classificationPanel_->settings());
    resize(1280, 800);
    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
}

MainWindow::~MainWindow() {
    autosave_->removeOwnFolder();  // a clean end; a crash leaves the folder for recovery
    QSettings settings;
    settings.setValue("window/geometry", saveGeometry());
    settings.setValue("window/state", saveState());
}

// What each menu and toolbar action does (MainActions made them).
void MainWindow::connectActions() {
    const MainActions& a = *actions_;
    const auto on = [this](QAction* action, auto slot) { connect(action, &QAction::triggered, this, slot); };
    on(a.openCube, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open cube"), {}, tr("Cubes (*.hdr *.img *.tif *.tiff *.mat);;All files (*)"));
        if (!path.isEmpty()) openCube(path);
    });
    on(a.openFlight, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open flight"), {}, tr("Flight (*.json)"));
        if (!path.isEmpty()) openFlight(path);
    });
    on(a.importFlight, [this] { openImportFlightDialog(); });
    on(a.newLibrary, [this] { newLibrary(); });
    on(a.openLibrary, [this] {
        if (!libraryFiles_->maybeSave()) return;
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open library"), {}, tr("Library (*.json)"));
        if (!path.isEmpty()) openLibrary(path);
    });
    on(a.saveLibrary, [this] { libraryFiles_->saveWithDialog(false); });
    on(a.saveLibraryAs, [this] { libraryFiles_->saveWithDialog(true); });
    on(a.quit, [this] { close(); });
    on(a.addClass, [this] { addClassFromPickedPixel(); });
    on(a.pinPixel, [this] { spectrumPlot_->pinPixel(); });
    on(a.importClasses, [this] { libraryFiles_->importWithDialog(); });
    on(a.exportLibrary, [this] { libraryFiles_->exportWithDialog(); });
    on(a.process, [this] { processFlight(); });
    on(a.exportMap, [this] { mapView_->exportWithDialog(); });
    on(a.openTeamMap, [this] {
        StoreDialog dialog(StoreDialog::Purpose::Open, {}, {}, this);
        if (dialog.exec() == QDialog::Accepted) openTeamMap(dialog.store());
    });
    on(a.publishFlight, [this] {
        if (!processResult()) {
            publishFlight({});  // says what is missing
            return;
        }
        StoreDialog dialog(StoreDialog::Purpose::Publish, defaultFlightId(), defaultFlightId(), this);
        if (dialog.exec() == QDialog::Accepted)
            publishFlight(dialog.store(), dialog.flightId(), dialog.flightName());
    });
    on(a.live, [this] {
        const QString suggested =
            flight() ? QString::fromStdString(flight()->file.parent_path().string()) : QString();
        LiveDialog dialog(*registry_, suggested, this);
        if (dialog.exec() != QDialog::Accepted) return;
        const LiveChoice choice = dialog.choice();
        startLive(choice.sourceId, choice.request, choice.queueCapacity);
    });
    on(a.stopLive, [this] { stopLive(); });
    on(a.mapAccuracy, [this] { openAccuracyAssessment(true); });
    on(a.zoomMapToFit, [this] { mapCanvas_->zoomToFit(); });
    on(a.zoomFrameToFit, [this] { imageView_->zoomToFit(); });
    on(a.calibration, [this] { openCalibrationDialog(); });
    on(a.accuracy, [this] { openAccuracyAssessment(false); });
    on(a.about, [this] {
        QMessageBox::about(
            this, tr("About Spectramap"),
            tr("<b>Spectramap %1</b><p>Hyperspectral frames to georeferenced semantic maps, with no "
               "training data.</p>")
                .arg(SPECTRAMAP_VERSION));
    });
    on(a.aboutPlugins, [this] {
        PluginsDialog dialog(*registry_, this);
        dialog.exec();
    });
    connect(a.aboutQt, &QAction::triggered, qApp, &QApplication::aboutQt);
    for (QDoubleSpinBox* spin : rgbSpins_)
        connect(spin, &QDoubleSpinBox::valueChanged, this, [this] {
            setRgbWavelengths(rgbSpins_[0]->value(), rgbSpins_[1]->value(), rgbSpins_[2]->value());
        });
}

void MainWindow::reportError(const QString& title, const QString& message) {
    lastError_ = message;
    statusBar()->showMessage(message);
    if (dialogsEnabled_) QMessageBox::critical(this, title, message);
}

bool MainWindow::isOpening() const {
    return opener_->isOpening();
}

void MainWindow::cancelOpening() {
    opener_->cancel();
}

BackgroundJob* MainWindow::openJob() const {
    return opener_->sessionJob();
}

void MainWindow::setOpenHookForTests(OpenHook hook) {
    opener_->setHook(std::move(hook));
}

bool MainWindow::openCube(const QString& path) {
    return opener_->open<Cube>(opener_->sessionJob(), path, tr("Cannot open cube"), readUserCube,
                               [this, path](Cube cube) {
                                   if (calibrationDialog_)
                                       calibrationDialog_->close();  // it calibrates the flight that goes
                                   workspace_->setFlight(std::nullopt);
                                   frameList_->clear();
                                   frameView_->showCube(std::make_shared<const Cube>(std::move(cube)),
                                                        QFileInfo(path).fileName(), path, -1);
                                   setWindowTitle(tr("Spectramap - %1[*]").arg(QFileInfo(path).fileName()));
                                   recentFiles_->add(path);
                                   return true;
                               });
}

bool MainWindow::openPath(const QString& path) {
    // Telling a flight from a library reads the file's head: off the GUI thread too.
    return opener_->open<DetectedInput>(
        opener_->sessionJob(), path, tr("Cannot open"),
        [](const std::string& p) { return detectInputKind(p); },
        [this](const DetectedInput& input) {
            const QString file = QString::fromStdString(input.path.string());
            switch (input.kind) {
                case InputKind::Flight:
                    return openFlight(file);
                case InputKind::LibraryJson:
                    return libraryFiles_->maybeSave() && openLibrary(file);
                case InputKind::LibraryImport:
                    return importLibrary(file);
                case InputKind::Cube:
                    return openCube(file);
            }
            return false;
        });
}

bool MainWindow::openFlight(const QString& path) {
    if (isProcessing() || isLive()) {
        reportError(tr("Cannot open flight"), tr("Stop the running flight processing or live run first."));
        return false;
    }
    return opener_->open<Flight>(
        opener_->sessionJob(), path, tr("Cannot open flight"),
        [](const std::string& p) { return loadFlight(p); },
        [this, path](Flight flight) { return applyFlight(std::move(flight), path); });
}

bool MainWindow::applyFlight(Flight flight, const QString& path) {
    if (isProcessing() || isLive()) return false;  // one started while the flight was read
    // A new flight is a new session: the previous flight's map must not stay (or be exported as this one's),
    // and the flight's own library is offered.
    if (!mapView_->maybeKeepMap()) return false;
    const QString flightLibrary =
        flight.library.empty()
            ? QString()
            : QFileInfo(QString::fromStdString(flight.resolve(flight.library).string())).absoluteFilePath();
    if (!flightLibrary.isEmpty() && flightLibrary != libraryPath() &&
        libraryFiles_->offerFlightLibrary(flightLibrary))
        openLibrary(flightLibrary);
    clearMap();
    if (calibrationDialog_) calibrationDialog_->close();  // it calibrates the flight that goes
    workspace_->setFlight(std::move(flight));
    const Flight& f = *workspace_->flight();
    setWindowTitle(tr("Spectramap - %1[*]").arg(QString::fromStdString(f.name)));
    const QSignalBlocker blocker(frameList_);
    listFlightFrames(frameList_, f);
    recentFiles_->add(path);
    if (!f.frames.empty()) {
        frameList_->setCurrentRow(0);
        showFrame(0);
    }
    return true;
}

void MainWindow::clearMap() {
    workspace_->clearMap();
    mapView_->clear();
    actions_->exportMap->setEnabled(false);
}

QStringList MainWindow::unsavedWork() const {
    QStringList work;
    if (isLibraryModified())
        work << tr("the spectral library's changes (%1)")
                    .arg(libraryPath().isEmpty() ? tr("never saved") : QFileInfo(libraryPath()).fileName());
    if (workspace_->isMapUnexported())
        if (const auto result = workspace_->mapResult())
            work << tr("the processed map (%n feature(s)), not exported", nullptr,
                       static_cast<int>(result->map.features().size()));
    return work;
}

bool MainWindow::newLibrary() {
    return libraryFiles_->newLibrary();
}

bool MainWindow::openLibrary(const QString& path) {
    return libraryFiles_->open(path);
}

bool MainWindow::saveLibrary(const QString& path) {
    return libraryFiles_->save(path);
}

bool MainWindow::importLibrary(const QString& path) {
    return libraryFiles_->importFile(path);
}

bool MainWindow::exportLibrary(const QString& path) {
    return libraryFiles_->exportTo(path);
}

const SpectralLibrary& MainWindow::library() const {
    return workspace_->library();
}

LibraryDocument* MainWindow::libraryDocument() const {
    return workspace_->libraryDocument();
}

bool MainWindow::isLibraryModified() const {
    return libraryDocument()->isModified();
}

QString MainWindow::libraryPath() const {
    return libraryDocument()->path();
}

const Cube* MainWindow::currentCube() const {
    return workspace_->cube().get();
}

std::shared_ptr<const Cube> MainWindow::currentCubeShared() const {
    return workspace_->cube();
}

const std::optional<Flight>& MainWindow::flight() const {
    return workspace_->flight();
}

std::optional<QPoint> MainWindow::pickedPixel() const {
    return workspace_->pickedPixel();
}

const ClassificationOutcome* MainWindow::classification() const {
    return workspace_->classification();
}

QListWidget* MainWindow::libraryList() const {
    return libraryPanel_->list();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (isProcessing()) {
        if (dialogsEnabled_ &&
            QMessageBox::question(this, tr("Processing"),
                                  tr("A flight is being processed. Stop it and quit?")) != QMessageBox::Yes) {
            event->ignore();
            return;
        }
        cancelProcessing();
    }
    stopLive();
    if (libraryFiles_->maybeSave() && mapView_->maybeKeepMap())
        event->accept();
    else
        event->ignore();
}

void MainWindow::updateTitle() {
    setWindowModified(isLibraryModified());
}

void MainWindow::showFrame(int row) {
    showFrameAt(row);
}

bool MainWindow::showFrameAt(int row) {
    const std::optional<Flight>& f = flight();
    if (!f || row < 0 || row >= static_cast<int>(f->frames.size())) return false;
    const FlightFrame frame = f->frames[row];
    const QString origin = QString::fromStdString(flightFrameOrigin(*f, frame));
    // The frame's cube file, or its measurement of a camera session through the camera's plugin.
    std::function<Cube(const std::string&)> read = [flight = *f, frame,
                                                    sessions = sessionFrameReader()](const std::string&) {
        return readFlightFrameCube(flight, frame, sessions.get());
    };
    return opener_->open<Cube>(opener_->sessionJob(), origin, tr("Cannot open frame"), std::move(read),
                               [this, frameId = frame.id, origin](Cube cube) {
                                   frameView_->showCube(std::make_shared<const Cube>(std::move(cube)),
                                                        tr("Frame %1").arg(frameId), origin, frameId);
                                   return true;
                               });
}

std::shared_ptr<SessionFrameReader> MainWindow::sessionFrameReader() const {
    return std::make_shared<PluginSessionFrames>(*registry_, rememberedSessionSourceOptions(*registry_));
}

// Selects and shows the open flight's frame with this id (the one a recovered session names).
bool MainWindow::showFrameId(int frameId) {
    bool ok = true;
    if (flight())
        for (int row = 0; row < static_cast<int>(flight()->frames.size()); ++row)
            if (flight()->frames[row].id == frameId && row != frameList_->currentRow()) {
                const QSignalBlocker blocker(frameList_);
                frameList_->setCurrentRow(row);
                ok = showFrameAt(row) && ok;
            }
    return ok;
}

void MainWindow::libraryChanged() {
    if (isLive()) liveJob_->updateLibrary(library());  // from the next frame on
    updateTitle();
    frameView_->libraryChanged();
}

void MainWindow::setRgbWavelengths(double redNm, double greenNm, double blueNm) {
    frameView_->setRgbWavelengths(redNm, greenNm, blueNm);
}

std::array<int, 3> MainWindow::rgbBands() const {
    return frameView_->rgbBands();
}

void MainWindow::pickPixel(int x, int y) {
    frameView_->showPixel(x, y);
}

bool MainWindow::addClassFromPickedPixel() {
    return classFromPixel_->ask(classPrompt_);
}

bool MainWindow::addClassFromPickedPixel(const NewClassInfo& info) {
    return classFromPixel_->add(info);
}

QStringList MainWindow::recentFiles() const {
    return recentFiles_->files();
}

bool MainWindow::processFlight() {
    if (!flight()) {
        reportError(tr("Process flight"), tr("Open a flight first (File > Open Flight)"));
        return false;
    }
    if (library().empty()) {
        reportError(tr("Process flight"),
                    tr("The library has no classes: pick pixels or open a library first"));
        return false;
    }
    if (isProcessing() || isLive()) return false;
    FlightJobRequest request;
    request.options = classificationPanel_->settings().pipeline;
    request.options.sessionSourceOptions =
        rememberedSessionSourceOptions(*registry_);  // as Import Flight read it
    request.flight = *flight();
    request.library = library();
    centralTabs_->setCurrentWidget(mapCanvas_);
    mapView_->processFlight(std::move(request), classificationPanel_->classifierId());
    return true;
}

bool MainWindow::openTeamMap(const QString& store) {
    if (store.trimmed().isEmpty()) {
        reportError(tr("Open team map"), tr("Give a store: a .gpkg file or PG:service=NAME"));
        return false;
    }
    teamMap_->open(store);
    return true;
}

QString MainWindow::defaultFlightId() const {
    return flight() ? QString::fromStdString(flight()->name) : QString();
}

bool MainWindow::publishFlight(const QString& store, const QString& flightId, const QString& name) {
    const std::shared_ptr<const ProcessResult> result = processResult();
    if (!result || result->map.footprints().empty()) {
        reportError(tr("Publish flight"),
                    tr("Process a flight first (Map > Process Flight): there is no map to publish."));
        return false;
    }
    if (isProcessing() || isLive()) {
        reportError(tr("Publish flight"), tr("Wait for the running flight processing or live run to end."));
        return false;
    }
    if (store.trimmed().isEmpty()) {
        reportError(tr("Publish flight"), tr("Give a store: a .gpkg file or PG:service=NAME"));
        return false;
    }
    if (teamMap_->publishJob()->isRunning()) {
        reportError(tr("Publish flight"), tr("A flight is being published: wait for it to land."));
        return false;
    }
    const QString id = flightId.isEmpty() ? defaultFlightId() : flightId;
    FlightRecord record =
        recordForMap(result->map, id.toStdString(), (name.isEmpty() ? id : name).toStdString());
    // The run as the workstation holds it: the library and classifier it shows (the file hashed when the
    // library is saved as it is).
    const QString libraryFile = isLibraryModified() ? QString() : libraryPath();
    record.libraryName = library().name.empty() && !libraryFile.isEmpty()
                             ? QFileInfo(libraryFile).fileName().toStdString()
                             : library().name;
    record.classifier = classificationPanel_->classifierId();
    record.threshold = result->thresholdUsed;
    // The map shared with the worker without a copy: the result is immutable.
    teamMap_->publish(store, std::move(record), std::shared_ptr<const SemanticMap>(result, &result->map),
                      libraryFile);
    return true;
}

bool MainWindow::startLive(const std::string& sourceId, const SourceRequest& source,
                           std::size_t queueCapacity) {
    if (library().empty()) {
        reportError(tr("Live mapping"),
                    tr("The library has no classes: pick pixels or open a library first"));
        return false;
    }
    if (isProcessing() || isLive()) return false;
    LiveJobRequest request;
    request.options.pipeline = classificationPanel_->settings().pipeline;
    request.sourceId = sourceId;
    request.source = source;
    request.source.sessionFrames = sessionFrameReader();  // a replayed flight's frames in a camera session
    request.library = library();
    request.options.queueCapacity = std::max<std::size_t>(1, queueCapacity);
    for (int c = 0; c < 3; ++c) request.rgb.wavelengthsNm[c] = rgbSpins_[c]->value();
    centralTabs_->setCurrentWidget(mapCanvas_);
    mapView_->startLive(std::move(request), classificationPanel_->classifierId());
    return true;
}

void MainWindow::stopLive() {
    mapView_->stopLive();
}

bool MainWindow::isLive() const {
    return mapView_->isLive();
}

// A run started or ended: what would conflict with it is refused meanwhile; its map is saved at once.
void MainWindow::runningChanged(bool running) {
    actions_->process->setEnabled(!running);
    actions_->live->setEnabled(!running);
    actions_->stopLive->setEnabled(mapView_->isLive());
    if (running) return;
    const auto result = workspace_->mapResult();
    actions_->exportMap->setEnabled(result && !result->map.features().empty());
    autosave_->saveNow();  // a processed map is the costliest thing to lose
    updateAccuracyDialogs();
}

void MainWindow::cancelProcessing() {
    mapView_->cancelProcessing();
}

bool MainWindow::isProcessing() const {
    return mapView_->isProcessing();
}

QProgressDialog* MainWindow::progressDialog() const {
    return mapView_->progressDialog();
}

std::shared_ptr<const ProcessResult> MainWindow::processResult() const {
    return workspace_->mapResult();
}

AccuracyDialog* MainWindow::openAccuracyAssessment(bool mapTab) {
    const std::shared_ptr<const SemanticMap> map = workspace_->map();
    if (mapTab && (!map || map->footprints().empty())) {
        reportError(tr("Map accuracy"), tr("Process a flight first (Map > Process Flight): there is no map "
                                           "to assess."));
        return nullptr;
    }
    if (!mapTab && (!currentCube() || classificationPanel_->classifierId().empty())) {
        reportError(tr("Accuracy assessment"), tr("Open a cube (with a classifier plugin loaded) first."));
        return nullptr;
    }
    // The frame as the frame view classifies it: calibrated when the flight is (one pass, for the dialog's
    // runs).
    std::shared_ptr<const Cube> cube = currentCubeShared();
    try {
        if (const std::optional<BandAffine> calibration =
                cube ? workspace_->shownCalibration() : std::nullopt)
            cube = std::make_shared<const Cube>(applyBandAffine(*cube, *calibration));
    } catch (const std::exception& e) {
        reportError(tr("Accuracy assessment"), QString::fromStdString(e.what()));
        return nullptr;
    }
    AccuracyDialog* dialog =
        openAccuracyDialog(this, std::move(cube), library(), registry_, classificationPanel_, map);
    dialog->setDialogsEnabled(dialogsEnabled_);
    if (mapTab) dialog->showMapTab();
    return dialog;
}

CalibrationDialog* MainWindow::openCalibrationDialog() {
    if (!flight()) {
        reportError(tr("Calibration"),
                    tr("Open a flight first (File > Open Flight): a calibration belongs to "
                       "the flight whose frames it calibrates."));
        return nullptr;
    }
    if (calibrationDialog_) {
        calibrationDialog_->raise();
        calibrationDialog_->activateWindow();
        return calibrationDialog_;
    }
    std::vector<double> wavelengths;
    if (const Cube* cube = currentCube(); cube && cube->bands() == flight()->camera.bands)
        wavelengths = cube->metadata().wavelengthsNm;
    auto* dialog =
        new CalibrationDialog(*flight(), std::move(wavelengths), workspace_->calibrationInputs(), this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setErrorSink(
        [this](const QString& title, const QString& message) { reportError(title, message); });
    dialog->setApplyHandler(
        [this](const StoredCalibration& calibration) { return applyCalibration(calibration); });
    dialog->setSessionFrames([this] { return sessionFrameReader(); });
    const auto remember = [this, dialog] {
        try {
            workspace_->setCalibrationInputs(dialog->inputsJson());
        } catch (const std::exception&) {
            // a form that does not read is not remembered; Compute said why
        }
    };
    connect(dialog, &CalibrationDialog::computed, this, remember);
    connect(dialog, &CalibrationDialog::applied, this, remember);
    connect(dialog, &CalibrationDialog::drawPanelRequested, this, &MainWindow::startPanelDrawing);
    connect(dialog, &CalibrationDialog::panelsChanged, this, &MainWindow::updatePanelOutlines);
    // The frame view as context: when the window goes, the frame view may be gone before the dialog.
    connect(dialog, &QObject::destroyed, imageView_, [view = imageView_] {
        view->setRectangleDrawing(false);
        view->setOutlines({});
    });
    calibrationDialog_ = dialog;
    dialog->show();
    updatePanelOutlines();
    return dialog;
}

CalibrationDialog* MainWindow::calibrationDialog() const {
    return calibrationDialog_.data();
}

ImportFlightDialog* MainWindow::openImportFlightDialog() {
    if (importFlightDialog_) {
        importFlightDialog_->raise();
        importFlightDialog_->activateWindow();
        return importFlightDialog_;
    }
    auto* dialog = new ImportFlightDialog(this, registry_);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setErrorSink(
        [this](const QString& title, const QString& message) { reportError(title, message); });
    connect(dialog, &ImportFlightDialog::saved, this, [this, dialog](const QString& path) {
        if (openFlight(path)) dialog->close();
    });
    importFlightDialog_ = dialog;
    dialog->show();
    return dialog;
}

ImportFlightDialog* MainWindow::importFlightDialog() const {
    return importFlightDialog_.data();
}

void MainWindow::startPanelDrawing() {
    if (!workspace_->currentFrame()) {
        reportError(tr("Draw a panel"),
                    tr("Show a frame of the flight first: panels are drawn on its frames."));
        return;
    }
    centralTabs_->setCurrentWidget(imageView_);
    imageView_->setRectangleDrawing(true);
    statusBar()->showMessage(
        tr("Drag a rectangle over the panel on frame %1 (Esc cancels)").arg(workspace_->frameId()));
}

void MainWindow::updatePanelOutlines() {
    imageView_->setOutlines(calibrationDialog_ && workspace_->currentFrame()
                                ? calibrationDialog_->outlinesOn(workspace_->frameId())
                                : std::vector<ImageView::Outline>{});
}

bool MainWindow::applyCalibration(const StoredCalibration& calibration) {
    const QString title = tr("Cannot apply the calibration");
    if (!flight()) {
        reportError(title, tr("Open a flight first (File > Open Flight)"));
        return false;
    }
    if (isProcessing() || isLive()) {
        reportError(title, tr("Stop the running flight processing or live run first."));
        return false;
    }
    const QString file = QString::fromStdString(flight()->file.string());
    try {
        if (flight()->file.empty()) throw Error(tr("the flight has no file to save it to").toStdString());
        const Flight calibrated = withCalibration(*flight(), calibration);
        saveFlight(calibrated, calibrated.file);  // atomic: the old file stays whole when this fails
        workspace_->setFlightRadiometry(calibrated.radiometry);
    } catch (const std::exception& e) {
        reportError(title, tr("%1: %2").arg(file, QString::fromStdString(e.what())));
        return false;
    }
    statusBar()->showMessage(tr("Calibration applied and saved to %1").arg(file));
    return true;
}

void MainWindow::updateAccuracyDialogs() {
    for (AccuracyDialog* dialog : findChildren<AccuracyDialog*>()) dialog->setMap(workspace_->map());
}

bool MainWindow::exportMap(const ExportChoice& choice) {
    return mapView_->exportMap(choice);
}

QString MainWindow::mapPositionText() const {
    return readouts_->mapPositionText();
}

QString MainWindow::pixelPositionText() const {
    return readouts_->pixelText();
}

std::optional<RecoverableSession> MainWindow::recoverableSession() const {
    return SessionRecovery::find();
}

bool MainWindow::recoverSession(const RecoverableSession& session) {
    return recovery_->recover(session);
}

bool MainWindow::offerRecovery() {
    return dialogsEnabled_ && recovery_->offer();
}

}  // namespace spectramap::gui
