#include "mainwindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QToolBar>
#include <QUndoStack>

#include <cmath>

#include "accuracydialog.h"
#include "backgroundjob.h"
#include "classificationpanel.h"
#include "cube/cubereader.h"
#include "export/mapimport.h"
#include "exportdialog.h"
#include "fileopener.h"
#include "flightjob.h"
#include "frameview.h"
#include "imageview.h"
#include "labeloverlay.h"
#include "librarydocument.h"
#include "libraryfiles.h"
#include "librarypanel.h"
#include "livedialog.h"
#include "livejob.h"
#include "mapcanvas.h"
#include "mapview.h"
#include "plugin/pluginregistry.h"
#include "pluginsdialog.h"
#include "spectral/libraryjson.h"
#include "source/inputkind.h"
#include "spectrumplot.h"
#include "util/error.h"
#include "workspace.h"

namespace spectramap::gui {

namespace {
constexpr int kMaxRecentFiles = 8;
Cube readUserCube(const std::string& path) {
    return readCube(path);
}
const char* kRecentFilesKey = "recentFiles";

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
    // Each tab's position readout belongs to it: a pixel position must not stay on the Map tab, nor a map
    // position on the Frame tab.
    connect(centralTabs_, &QTabWidget::currentChanged, this, [this] {
        pixelLabel_->clear();
        geoLabel_->clear();
        wavelengthLabel_->clear();
    });
    const auto errors = [this](const QString& title, const QString& message) { reportError(title, message); };
    opener_ = new FileOpener(this, errors);
    libraryFiles_ = new LibraryFiles(workspace_, opener_, this, errors, [this] { return dialogsEnabled_; });
    connect(libraryFiles_, &LibraryFiles::statusMessage, this, [this](const QString& text) { statusBar()->showMessage(text); });
    connect(libraryFiles_, &LibraryFiles::fileUsed, this, &MainWindow::addRecentFile);
    geoLabel_ = new QLabel(this);
    statusBar()->addPermanentWidget(geoLabel_);
    wavelengthLabel_ = new QLabel(this);
    statusBar()->addPermanentWidget(wavelengthLabel_);
    pixelLabel_ = new QLabel(this);
    statusBar()->addPermanentWidget(pixelLabel_);
    statusBar()->showMessage(tr("Open a cube or a flight to begin"));
    buildDocks();
    buildMenus();
    frameView_ = new FrameView(workspace_, registry_, imageView_, spectrumPlot_, classificationPanel_, rgbSpins_,
                               [this] { return isLive(); }, this);
    connect(frameView_, &FrameView::statusMessage, this, [this](const QString& text) { statusBar()->showMessage(text); });
    connect(frameView_, &FrameView::pixelPicked, addClassAction_, &QAction::setEnabled);
    connect(frameView_, &FrameView::classificationUpdated, this, &MainWindow::classificationUpdated);
    connect(imageView_, &ImageView::pixelHovered, this, &MainWindow::showHover);
    connect(spectrumPlot_, &SpectrumPlot::wavelengthHovered, this, [this](double nm) {
        wavelengthLabel_->setText(std::isnan(nm) ? QString() : tr("%1 nm").arg(nm, 0, 'f', 1));
    });
    connect(classificationPanel_, &ClassificationPanel::settingsChanged, workspace_,
            [this] { workspace_->setClassificationSettings(classificationPanel_->settings()); });
    connect(libraryDoc, &LibraryDocument::changed, this, &MainWindow::libraryChanged);
    connect(libraryDoc, &LibraryDocument::modifiedChanged, this, [this] { updateTitle(); });
    mapView_ = new MapView(workspace_, registry_, mapCanvas_, featureTable_, geoLabel_, this,
                           [this] { return dialogsEnabled_; });
    liveJob_ = mapView_->liveJob();
    connect(mapView_, &MapView::statusMessage, this, [this](const QString& text) { statusBar()->showMessage(text); });
    connect(mapView_, &MapView::errorReported, this, &MainWindow::reportError);
    connect(mapView_, &MapView::runningChanged, this, &MainWindow::runningChanged);
    connect(mapView_, &MapView::processingFinished, this, &MainWindow::processingFinished);
    connect(mapView_, &MapView::liveFinished, this, &MainWindow::liveFinished);
    connect(liveJob_, &LiveJob::frameShown, frameView_,
            [this](std::shared_ptr<const Cube> cube, const QImage& rgb, const QImage& overlay, int frameId) {
                if (liveJob_->isRunning()) frameView_->showLiveFrame(std::move(cube), rgb, overlay, frameId);
            });
    classificationPanel_->setRegistry(*registry_);
    autosave_ = new SessionAutosave(
        SessionAutosave::defaultRoot(), [this] { return workspace_->snapshot(); }, this);
    connect(workspace_, &Workspace::sessionChanged, autosave_,
            [this](bool mapChanged) { autosave_->markDirty(mapChanged); });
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

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* openCubeAction = file->addAction(tr("Open &Cube..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(
            this, tr("Open cube"), {}, tr("Cubes (*.hdr *.img *.tif *.tiff *.mat);;All files (*)"));
        if (!path.isEmpty()) openCube(path);
    });
    openCubeAction->setShortcut(QKeySequence::Open);
    QAction* openFlightAction = file->addAction(tr("Open &Flight..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open flight"), {}, tr("Flight (*.json)"));
        if (!path.isEmpty()) openFlight(path);
    });
    openFlightAction->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    openFlightAction->setToolTip(tr("Open a flight (flight.json): its frames, poses and library"));
    file->addAction(tr("&New Library"), this, [this] { newLibrary(); })
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    file->addAction(tr("Open &Library..."), this, [this] {
        if (!libraryFiles_->maybeSave()) return;
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open library"), {}, tr("Library (*.json)"));
        if (!path.isEmpty()) openLibrary(path);
    });
    QAction* saveAction =
        file->addAction(tr("&Save Library"), this, [this] { libraryFiles_->saveWithDialog(false); });
    saveAction->setShortcut(QKeySequence::Save);
    file->addAction(tr("Save Library &As..."), this, [this] { libraryFiles_->saveWithDialog(true); })
        ->setShortcut(QKeySequence::SaveAs);
    recentMenu_ = file->addMenu(tr("&Recent Files"));
    rebuildRecentMenu();
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QUndoStack* stack = libraryDocument()->undoStack();
    QAction* undo = stack->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setObjectName("undoAction");
    QAction* redo = stack->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    redo->setObjectName("redoAction");
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* libraryMenu = menuBar()->addMenu(tr("&Library"));
    addClassAction_ =
        libraryMenu->addAction(tr("&Add Class from Pixel..."), this, [this] { addClassFromPickedPixel(); });
    addClassAction_->setToolTip(tr("Make a class of the picked pixel's spectrum and classify again"));
    addClassAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    addClassAction_->setEnabled(false);
    QAction* pinAction =
        libraryMenu->addAction(tr("&Pin Pixel Spectrum"), this, [this] { spectrumPlot_->pinPixel(); });

    libraryMenu->addSeparator();
    libraryMenu->addAction(tr("&Import Classes..."), this, [this] { libraryFiles_->importWithDialog(); });
    libraryMenu->addAction(tr("&Export Library..."), this, [this] { libraryFiles_->exportWithDialog(); });

    QMenu* mapMenu = menuBar()->addMenu(tr("&Map"));
    processAction_ = mapMenu->addAction(tr("&Process Flight"), this, [this] { processFlight(); });
    processAction_->setToolTip(tr("Classify, vectorize, georeference and stitch every frame of the flight"));
    processAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
    exportMapAction_ = mapMenu->addAction(tr("&Export Map..."), this, [this] { mapView_->exportWithDialog(); });
    exportMapAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    exportMapAction_->setEnabled(false);
    mapMenu->addSeparator();
    liveAction_ = mapMenu->addAction(tr("Go &Live..."), this, [this] {
        const QString suggested =
            flight() ? QString::fromStdString(flight()->file.parent_path().string()) : QString();
        LiveDialog dialog(*registry_, suggested, this);
        if (dialog.exec() != QDialog::Accepted) return;
        const LiveChoice choice = dialog.choice();
        startLive(choice.sourceId, choice.request, choice.queueCapacity);
    });
    liveAction_->setToolTip(tr("Map frames as a camera (or a replayed recording) delivers them"));
    liveAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    stopLiveAction_ = mapMenu->addAction(tr("&Stop Live"), this, &MainWindow::stopLive);
    stopLiveAction_->setEnabled(false);
    mapMenu->addSeparator();
    mapMenu->addAction(tr("Map &Accuracy..."), this, [this] { openAccuracyAssessment(true); })
        ->setToolTip(tr("Compare the stitched map with a georeferenced truth raster"));
    mapMenu->addAction(tr("Zoom Map to &Fit"), this, [this] { mapCanvas_->zoomToFit(); })
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_0));

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("Zoom to &Fit"), this, [this] { imageView_->zoomToFit(); })
        ->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    view->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    tools->addAction(tr("&Accuracy Assessment..."), this, [this] { openAccuracyAssessment(false); });

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About Spectramap"), this, [this] {
        QMessageBox::about(
            this, tr("About Spectramap"),
            tr("<b>Spectramap %1</b><p>Hyperspectral frames to georeferenced semantic maps, with no "
               "training data.</p>")
                .arg(SPECTRAMAP_VERSION));
    });
    help->addAction(tr("About &Plugins..."), this, [this] {
        PluginsDialog dialog(*registry_, this);
        dialog.exec();
    });
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);

    QToolBar* toolbar = addToolBar(tr("Main"));
    toolbar->setObjectName("MainToolbar");
    toolbar->addAction(openCubeAction);
    toolbar->addAction(openFlightAction);
    toolbar->addAction(saveAction);
    toolbar->addSeparator();
    // The toolbar's own Undo/Redo keep their text ("Undo 'Rename...'" would resize the toolbar and move every
    // button after it under the cursor); what they undo is in the tooltip.
    auto* toolbarUndo = new QAction(tr("Undo"), toolbar);
    toolbarUndo->setObjectName("toolbarUndo");
    auto* toolbarRedo = new QAction(tr("Redo"), toolbar);
    toolbarRedo->setObjectName("toolbarRedo");
    connect(toolbarUndo, &QAction::triggered, stack, &QUndoStack::undo);
    connect(toolbarRedo, &QAction::triggered, stack, &QUndoStack::redo);
    const auto syncToolbarUndo = [stack, toolbarUndo, toolbarRedo] {
        toolbarUndo->setEnabled(stack->canUndo());
        toolbarUndo->setToolTip(stack->canUndo() ? tr("Undo %1").arg(stack->undoText()) : tr("Nothing to undo"));
        toolbarRedo->setEnabled(stack->canRedo());
        toolbarRedo->setToolTip(stack->canRedo() ? tr("Redo %1").arg(stack->redoText()) : tr("Nothing to redo"));
    };
    connect(stack, &QUndoStack::indexChanged, toolbar, syncToolbarUndo);
    connect(stack, &QUndoStack::cleanChanged, toolbar, syncToolbarUndo);
    syncToolbarUndo();
    toolbar->addAction(toolbarUndo);
    toolbar->addAction(toolbarRedo);
    toolbar->addSeparator();
    toolbar->addAction(addClassAction_);
    toolbar->addAction(pinAction);
    toolbar->addSeparator();
    toolbar->addAction(processAction_);
    toolbar->addAction(liveAction_);
    toolbar->addAction(stopLiveAction_);
    toolbar->addAction(exportMapAction_);

    // False-RGB bands by wavelength: the band nearest each value is shown.
    QToolBar* rgbBar = addToolBar(tr("False RGB"));
    rgbBar->setObjectName("RgbToolbar");
    rgbBar->addWidget(new QLabel(tr(" False RGB: "), rgbBar));
    const QVariantList saved = QSettings().value("view/rgbNm").toList();
    const std::array<double, 3> defaults{640.0, 550.0, 460.0};
    const std::array<QString, 3> names{tr("R"), tr("G"), tr("B")};
    for (int c = 0; c < 3; ++c) {
        rgbBar->addWidget(new QLabel(names[c], rgbBar));
        rgbSpins_[c] = new QDoubleSpinBox(rgbBar);
        rgbSpins_[c]->setRange(200, 2600);
        rgbSpins_[c]->setDecimals(0);
        rgbSpins_[c]->setSuffix(tr(" nm"));
        rgbSpins_[c]->setKeyboardTracking(false);
        rgbSpins_[c]->setValue(saved.size() == 3 ? saved[c].toDouble() : defaults[c]);
        rgbBar->addWidget(rgbSpins_[c]);
        connect(rgbSpins_[c], &QDoubleSpinBox::valueChanged, this, [this] {
            setRgbWavelengths(rgbSpins_[0]->value(), rgbSpins_[1]->value(), rgbSpins_[2]->value());
        });
    }
}

void MainWindow::buildDocks() {
    frameList_ = new QListWidget(this);
    auto* frames = new QDockWidget(tr("Frames"), this);
    frames->setObjectName("FramesDock");
    frames->setWidget(frameList_);
    addDockWidget(Qt::LeftDockWidgetArea, frames);
    connect(frameList_, &QListWidget::currentRowChanged, this, &MainWindow::showFrame);

    libraryPanel_ = new LibraryPanel(libraryDocument(), this);
    auto* library = new QDockWidget(tr("Library"), this);
    library->setObjectName("LibraryDock");
    library->setWidget(libraryPanel_);
    addDockWidget(Qt::LeftDockWidgetArea, library);
    connect(libraryPanel_, &LibraryPanel::editFailed, this,
            [this](const QString& message) { reportError(tr("Cannot edit the library"), message); });
    connect(libraryPanel_, &LibraryPanel::importRequested, this, [this] { libraryFiles_->importWithDialog(); });
    connect(libraryPanel_, &LibraryPanel::exportRequested, this, [this] { libraryFiles_->exportWithDialog(); });

    featureTable_ = new QTableWidget(0, 2, this);
    featureTable_->setObjectName("FeatureTable");
    featureTable_->setHorizontalHeaderLabels({tr("Attribute"), tr("Value")});
    featureTable_->horizontalHeader()->setStretchLastSection(true);
    featureTable_->verticalHeader()->hide();
    featureTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // Room for every attribute row (a dock squeezed to its minimum showed two).
    featureTable_->setMinimumHeight(featureTable_->horizontalHeader()->sizeHint().height() +
                                    9 * featureTable_->verticalHeader()->defaultSectionSize() + 4);
    auto* feature = new QDockWidget(tr("Map Feature"), this);
    feature->setObjectName("FeatureDock");
    feature->setWidget(featureTable_);
    addDockWidget(Qt::RightDockWidgetArea, feature);

    classificationPanel_ = new ClassificationPanel(this);
    auto* classification = new QDockWidget(tr("Classification"), this);
    classification->setObjectName("ClassificationDock");
    classification->setWidget(classificationPanel_);
    addDockWidget(Qt::RightDockWidgetArea, classification);

    spectrumPlot_ = new SpectrumPlot(this);
    auto* plot = new QDockWidget(tr("Spectral Plot"), this);
    plot->setObjectName("SpectralPlotDock");
    plot->setWidget(spectrumPlot_);
    addDockWidget(Qt::BottomDockWidgetArea, plot);
    plot->setMinimumHeight(260);  // curves need room; the image view takes the rest
    resizeDocks({plot}, {320}, Qt::Vertical);
    resizeDocks({classification}, {300}, Qt::Horizontal);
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
    return opener_->open<Cube>(opener_->sessionJob(), path, tr("Cannot open cube"), readUserCube, [this, path](Cube cube) {
        workspace_->setFlight(std::nullopt);
        frameList_->clear();
        frameView_->showCube(std::make_shared<const Cube>(std::move(cube)), QFileInfo(path).fileName(), path, -1);
        setWindowTitle(tr("Spectramap - %1[*]").arg(QFileInfo(path).fileName()));
        addRecentFile(path);
        return true;
    });
}

bool MainWindow::openPath(const QString& path) {
    // Telling a flight from a library reads the file's head: off the GUI thread too.
    return opener_->open<DetectedInput>(
        opener_->sessionJob(), path, tr("Cannot open"), [](const std::string& p) { return detectInputKind(p); },
        [this](const DetectedInput& input) {
            const QString file = QString::fromStdString(input.path.string());
            switch (input.kind) {
                case InputKind::Flight: return openFlight(file);
                case InputKind::LibraryJson: return libraryFiles_->maybeSave() && openLibrary(file);
                case InputKind::LibraryImport: return importLibrary(file);
                case InputKind::Cube: return openCube(file);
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
        opener_->sessionJob(), path, tr("Cannot open flight"), [](const std::string& p) { return loadFlight(p); },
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
    if (!flightLibrary.isEmpty() && flightLibrary != libraryPath() && libraryFiles_->offerFlightLibrary(flightLibrary))
        openLibrary(flightLibrary);
    clearMap();
    workspace_->setFlight(std::move(flight));
    const Flight& f = *workspace_->flight();
    setWindowTitle(tr("Spectramap - %1[*]").arg(QString::fromStdString(f.name)));
    const QSignalBlocker blocker(frameList_);
    frameList_->clear();
    for (const FlightFrame& frame : f.frames)
        frameList_->addItem(tr("Frame %1  (%2 m AGL, heading %3°)")
                                .arg(frame.id)
                                .arg(frame.pose.heightAglM, 0, 'f', 1)
                                .arg(frame.pose.headingDeg, 0, 'f', 0));
    addRecentFile(path);
    if (!f.frames.empty()) {
        frameList_->setCurrentRow(0);
        showFrame(0);
    }
    return true;
}

void MainWindow::clearMap() {
    workspace_->clearMap();
    mapView_->clear();
    exportMapAction_->setEnabled(false);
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
    const int frameId = f->frames[row].id;
    const std::filesystem::path path = f->cubePath(f->frames[row]);
    const QString file = QString::fromStdString(path.string());
    return opener_->open<Cube>(opener_->sessionJob(), file, tr("Cannot open frame"), readUserCube,
                                  [this, frameId, file](Cube cube) {
                                      frameView_->showCube(std::make_shared<const Cube>(std::move(cube)),
                                               tr("Frame %1").arg(frameId), file, frameId);
                                      return true;
                                  });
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
    if (!currentCube() || !pickedPixel()) {
        reportError(tr("Add class"), tr("Click a pixel first"));
        return false;
    }
    NewClassInfo suggestion{tr("Class %1").arg(library().size() + 1),
                            toQColor(paletteColour(static_cast<int>(library().size()))), QString()};
    const std::optional<NewClassInfo> info =
        classPrompt_ ? classPrompt_(suggestion) : AddClassDialog::ask(suggestion, this);
    if (!info) return false;
    return addClassFromPickedPixel(*info);
}

bool MainWindow::addClassFromPickedPixel(const NewClassInfo& info) {
    const std::optional<QPoint> picked = pickedPixel();
    if (!currentCube() || !picked) {
        reportError(tr("Add class"), tr("Click a pixel first"));
        return false;
    }
    SpectralClass cls = workspace_->pickedPixelClass();
    cls.name = info.name.trimmed().toStdString();
    const QColor colour =
        info.colour.isValid() ? info.colour : toQColor(paletteColour(int(library().size())));
    cls.colour = toRgb8(colour);
    cls.instanceLabel = info.instanceLabel.trimmed().toStdString();
    const QString name = QString::fromStdString(cls.name);
    try {
        libraryDocument()->addClass(std::move(cls), tr("Add class \"%1\"").arg(name));
        statusBar()->showMessage(
            tr("Added class \"%1\" from pixel (%2, %3)").arg(name).arg(picked->x()).arg(picked->y()));
    } catch (const std::exception& e) {
        reportError(tr("Cannot add class"), QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

void MainWindow::showHover(int x, int y) {
    pixelLabel_->setText(x < 0 ? QString() : tr("x %1, y %2").arg(x).arg(y));
}

QStringList MainWindow::recentFiles() const {
    return QSettings().value(kRecentFilesKey).toStringList();
}

void MainWindow::addRecentFile(const QString& path) {
    QStringList files = recentFiles();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles) files.removeLast();
    QSettings().setValue(kRecentFilesKey, files);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
    if (!recentMenu_) return;
    recentMenu_->clear();
    for (const QString& path : recentFiles()) {
        recentMenu_
            ->addAction(QFileInfo(path).fileName(), this,
                        [this, path] { openPath(path); })
            ->setToolTip(path);
    }
    recentMenu_->setEnabled(!recentMenu_->isEmpty());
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
    const std::optional<PipelineOptions> options = processOptionsFromPanel();
    if (!options) return false;
    request.options = *options;
    request.flight = *flight();
    request.library = library();
    centralTabs_->setCurrentWidget(mapCanvas_);
    mapView_->processFlight(std::move(request), classificationPanel_->classifierId());
    return true;
}

std::optional<PipelineOptions> MainWindow::processOptionsFromPanel() {
    return classificationPanel_->settings().pipeline;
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
    const std::optional<PipelineOptions> options = processOptionsFromPanel();
    if (!options) return false;
    request.options.pipeline = *options;
    request.sourceId = sourceId;
    request.source = source;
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
    processAction_->setEnabled(!running);
    liveAction_->setEnabled(!running);
    stopLiveAction_->setEnabled(mapView_->isLive());
    if (running) return;
    const auto result = workspace_->mapResult();
    exportMapAction_->setEnabled(result && !result->map.features().empty());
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
    AccuracyDialog* dialog = openAccuracyDialog(this, currentCubeShared(), library(), registry_, classificationPanel_, map);
    dialog->setDialogsEnabled(dialogsEnabled_);
    if (mapTab) dialog->showMapTab();
    return dialog;
}

void MainWindow::updateAccuracyDialogs() {
    for (AccuracyDialog* dialog : findChildren<AccuracyDialog*>()) dialog->setMap(workspace_->map());
}

bool MainWindow::exportMap(const ExportChoice& choice) {
    return mapView_->exportMap(choice);
}

QString MainWindow::mapPositionText() const {
    return geoLabel_->text();
}

QString MainWindow::pixelPositionText() const {
    return pixelLabel_->text();
}

std::optional<RecoverableSession> MainWindow::recoverableSession() const {
    return SessionAutosave::findRecoverable(SessionAutosave::defaultRoot());
}

bool MainWindow::recoverSession(const RecoverableSession& session) {
    const SessionFile file = SessionFile::fromJson(session.session, classificationPanel_->settings());
    bool ok = true;
    if (!file.flightPath.isEmpty())
        ok = openFlight(file.flightPath) && ok;
    else if (!file.cubePath.isEmpty())
        ok = openCube(file.cubePath) && ok;
    if (!session.libraryFile.isEmpty()) {
        // The autosaved library and the file it was opened from are read off the GUI thread too.
        const QString path = file.libraryPath;
        const bool modified = file.libraryModified;
        ok = opener_->open<std::pair<SpectralLibrary, SpectralLibrary>>(
                 opener_->libraryJob(), session.libraryFile, tr("Cannot recover the library"),
                 [path](const std::string& autosaved) {
                     SpectralLibrary recovered = loadLibraryJson(autosaved);
                     SpectralLibrary onDisk = recovered;
                     if (!path.isEmpty() && QFile::exists(path)) onDisk = loadLibraryJson(path.toStdString());
                     return std::make_pair(std::move(onDisk), std::move(recovered));
                 },
                 [this, path, modified](std::pair<SpectralLibrary, SpectralLibrary> libraries) {
                     if (modified || !(libraries.first == libraries.second))
                         libraryDocument()->resetRecovered(std::move(libraries.first), std::move(libraries.second), path);
                     else
                         libraryDocument()->reset(std::move(libraries.second), path);
                     return true;
                 }) &&
             ok;
    }
    classificationPanel_->setSettings(file.settings);
    if (flight() && file.frameId)
        for (int row = 0; row < static_cast<int>(flight()->frames.size()); ++row)
            if (flight()->frames[row].id == *file.frameId && row != frameList_->currentRow()) {
                const QSignalBlocker blocker(frameList_);
                frameList_->setCurrentRow(row);
                ok = showFrameAt(row) && ok;
            }
    if (!session.mapFile.isEmpty()) {
        const std::string classifierId = file.settings.pipeline.classify.classifierId;
        ok = opener_->open<std::shared_ptr<const ProcessResult>>(
                 opener_->libraryJob(), session.mapFile, tr("Cannot recover the map"),
                 [](const std::string& map) {
                     return std::make_shared<const ProcessResult>(
                         ProcessResult{readMapGeoPackage(map), {}, {}, 0, false});
                 },
                 [this, classifierId](std::shared_ptr<const ProcessResult> result) {
                     workspace_->setMap(result, classifierId);  // recovered, not yet exported by anyone
                     mapView_->showMap(result->map);
                     exportMapAction_->setEnabled(!result->map.features().empty());
                     return true;
                 }) &&
             ok;
    }
    SessionAutosave::discard(session);
    autosave_->markDirty(true);
    autosave_->saveNow();  // the recovered state is this process's session now
    statusBar()->showMessage(
        tr("Recovered the session saved %1").arg(QLocale().toString(session.savedUtc.toLocalTime())));
    return ok;
}

bool MainWindow::offerRecovery() {
    const std::optional<RecoverableSession> session = recoverableSession();
    if (!session || !dialogsEnabled_) return false;
    const QString what = session->session.contains("flight") ? session->session.value("flight").toString()
                                                             : session->session.value("cube").toString();
    const auto answer = QMessageBox::question(
        this, tr("Recover session"),
        tr("Spectramap did not close properly. Recover the session saved %1?\n\n%2%3")
            .arg(QLocale().toString(session->savedUtc.toLocalTime()), what,
                 session->mapFile.isEmpty() ? QString() : tr("\nwith its processed map")),
        QMessageBox::Yes | QMessageBox::Discard, QMessageBox::Yes);
    if (answer != QMessageBox::Yes) {
        SessionAutosave::discard(*session);
        return false;
    }
    return recoverSession(*session);
}

}  // namespace spectramap::gui
