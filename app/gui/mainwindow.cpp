#include "mainwindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include <cmath>
#include <cstring>

#include "accuracydialog.h"
#include "classificationpanel.h"
#include "cube/cubereader.h"
#include "cube/falsergb.h"
#include "imageview.h"
#include "labeloverlay.h"
#include "plugin/pluginregistry.h"
#include "pluginsdialog.h"
#include "spectral/libraryjson.h"
#include "spectrumplot.h"
#include "util/error.h"

namespace spectramap::gui {

namespace {
constexpr int kMaxRecentFiles = 8;
const char* kRecentFilesKey = "recentFiles";

QImage toQImage(const RgbImage& rgb) {
    QImage image(rgb.width, rgb.height, QImage::Format_RGB888);
    for (int y = 0; y < rgb.height; ++y)
        std::memcpy(image.scanLine(y), rgb.rgb.data() + static_cast<std::size_t>(y) * rgb.width * 3,
                    rgb.width * 3);
    return image;
}

QColor toQColor(Rgb8 c) {
    return QColor(c.r, c.g, c.b);
}
}  // namespace

MainWindow::MainWindow(QWidget* parent, std::shared_ptr<PluginRegistry> registry)
    : QMainWindow(parent), registry_(registry ? std::move(registry) : std::make_shared<PluginRegistry>()) {
    setWindowTitle(tr("Spectramap[*]"));
    setObjectName("MainWindow");
    imageView_ = new ImageView(this);
    setCentralWidget(imageView_);
    wavelengthLabel_ = new QLabel(this);
    statusBar()->addPermanentWidget(wavelengthLabel_);
    pixelLabel_ = new QLabel(this);
    statusBar()->addPermanentWidget(pixelLabel_);
    statusBar()->showMessage(tr("Open a cube or a flight to begin"));
    worker_ = new ClassificationWorker(registry_, this);
    buildDocks();
    buildMenus();
    connect(imageView_, &ImageView::pixelClicked, this, &MainWindow::showPixel);
    connect(imageView_, &ImageView::pixelHovered, this, &MainWindow::showHover);
    connect(spectrumPlot_, &SpectrumPlot::wavelengthHovered, this, [this](double nm) {
        wavelengthLabel_->setText(std::isnan(nm) ? QString() : tr("%1 nm").arg(nm, 0, 'f', 1));
    });
    connect(worker_, &ClassificationWorker::finished, this, &MainWindow::applyClassification);
    connect(worker_, &ClassificationWorker::started, this,
            [this] { classificationPanel_->setStatus(tr("Classifying...")); });
    connect(classificationPanel_, &ClassificationPanel::runRequested, this, &MainWindow::runClassification);
    connect(classificationPanel_, &ClassificationPanel::opacityChanged, imageView_,
            &ImageView::setOverlayOpacity);
    connect(classificationPanel_, &ClassificationPanel::edgesToggled, imageView_,
            &ImageView::setEdgesVisible);
    classificationPanel_->setRegistry(*registry_);
    imageView_->setOverlayOpacity(classificationPanel_->overlayOpacity());
    resize(1280, 800);
    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
}

MainWindow::~MainWindow() {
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
    file->addAction(tr("Open &Flight..."), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open flight"), {}, tr("Flight (*.json)"));
        if (!path.isEmpty()) openFlight(path);
    });
    file->addAction(tr("Open &Library..."), this, [this] {
        if (!maybeSaveLibrary()) return;
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open library"), {}, tr("Library (*.json)"));
        if (!path.isEmpty()) openLibrary(path);
    });
    QAction* saveAction =
        file->addAction(tr("&Save Library"), this, [this] { saveLibraryWithDialog(false); });
    saveAction->setShortcut(QKeySequence::Save);
    file->addAction(tr("Save Library &As..."), this, [this] { saveLibraryWithDialog(true); })
        ->setShortcut(QKeySequence::SaveAs);
    recentMenu_ = file->addMenu(tr("&Recent Files"));
    rebuildRecentMenu();
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* libraryMenu = menuBar()->addMenu(tr("&Library"));
    addClassAction_ =
        libraryMenu->addAction(tr("&Add Class from Pixel..."), this, [this] { addClassFromPickedPixel(); });
    addClassAction_->setToolTip(tr("Make a class of the picked pixel's spectrum and classify again"));
    addClassAction_->setEnabled(false);
    QAction* pinAction =
        libraryMenu->addAction(tr("&Pin Pixel Spectrum"), this, [this] { spectrumPlot_->pinPixel(); });

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(tr("Zoom to &Fit"), this, [this] { imageView_->zoomToFit(); });
    view->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    tools->addAction(tr("&Accuracy Assessment..."), this, [this] {
        if (!cube_ || classificationPanel_->classifierId().empty())
            return reportError(tr("Accuracy assessment"),
                               tr("Open a cube (with a classifier plugin loaded) first."));
        openAccuracyDialog(this, cube_, library_, registry_, classificationPanel_)
            ->setDialogsEnabled(dialogsEnabled_);
    });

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
    toolbar->addAction(saveAction);
    toolbar->addSeparator();
    toolbar->addAction(addClassAction_);
    toolbar->addAction(pinAction);
}

void MainWindow::buildDocks() {
    frameList_ = new QListWidget(this);
    auto* frames = new QDockWidget(tr("Frames"), this);
    frames->setObjectName("FramesDock");
    frames->setWidget(frameList_);
    addDockWidget(Qt::LeftDockWidgetArea, frames);
    connect(frameList_, &QListWidget::currentRowChanged, this, &MainWindow::showFrame);

    libraryList_ = new QListWidget(this);
    auto* library = new QDockWidget(tr("Library"), this);
    library->setObjectName("LibraryDock");
    library->setWidget(libraryList_);
    addDockWidget(Qt::LeftDockWidgetArea, library);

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

void MainWindow::showCube(Cube cube, const QString& title, const QString& path, int frameId) {
    imageView_->setImage(toQImage(renderFalseRgb(cube)));
    cube_ = std::make_shared<const Cube>(std::move(cube));
    cubePath_ = path;
    cubeTitle_ = title;
    frameId_ = frameId;
    picked_.reset();
    addClassAction_->setEnabled(false);
    classification_.reset();
    spectrumPlot_->setClassMeans({});
    imageView_->setOverlay({});
    imageView_->setEdges({});
    statusBar()->showMessage(tr("%1: %2 x %3 px, %4 bands")
                                 .arg(title)
                                 .arg(cube_->width())
                                 .arg(cube_->height())
                                 .arg(cube_->bands()));
    classificationPanel_->scheduleRun();
}

bool MainWindow::openCube(const QString& path) {
    try {
        Cube cube = readCube(path.toStdString());
        flight_.reset();
        frameList_->clear();
        showCube(std::move(cube), QFileInfo(path).fileName(), path, -1);
        setWindowTitle(tr("Spectramap - %1[*]").arg(QFileInfo(path).fileName()));
        addRecentFile(path);
        return true;
    } catch (const std::exception& e) {
        reportError(tr("Cannot open cube"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::openFlight(const QString& path) {
    try {
        Flight flight = loadFlight(path.toStdString());
        flight_ = std::move(flight);
        setWindowTitle(tr("Spectramap - %1[*]").arg(QString::fromStdString(flight_->name)));
        if (!flight_->library.empty() && library_.empty())
            openLibrary(QString::fromStdString(flight_->resolve(flight_->library).string()));
        const QSignalBlocker blocker(frameList_);
        frameList_->clear();
        for (const FlightFrame& frame : flight_->frames)
            frameList_->addItem(tr("Frame %1  (%2 m AGL, heading %3°)")
                                    .arg(frame.id)
                                    .arg(frame.pose.heightAglM, 0, 'f', 1)
                                    .arg(frame.pose.headingDeg, 0, 'f', 0));
        addRecentFile(path);
        if (!flight_->frames.empty()) {
            frameList_->setCurrentRow(0);
            showFrame(0);
        }
        return true;
    } catch (const std::exception& e) {
        reportError(tr("Cannot open flight"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::openLibrary(const QString& path) {
    try {
        library_ = loadLibraryJson(path.toStdString());
        libraryPath_ = QFileInfo(path).absoluteFilePath();
        libraryChanged(false);
        addRecentFile(path);
        return true;
    } catch (const std::exception& e) {
        reportError(tr("Cannot open library"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::saveLibrary(const QString& path) {
    try {
        saveLibraryJson(library_, path.toStdString());
        libraryPath_ = QFileInfo(path).absoluteFilePath();
        libraryModified_ = false;
        updateTitle();
        statusBar()->showMessage(tr("Library saved to %1").arg(path));
        addRecentFile(path);
        return true;
    } catch (const std::exception& e) {
        reportError(tr("Cannot save library"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::saveLibraryWithDialog(bool askForPath) {
    QString path = libraryPath_;
    if (askForPath || path.isEmpty()) {
        path = QFileDialog::getSaveFileName(this, tr("Save library"),
                                            path.isEmpty() ? QStringLiteral("library.json") : path,
                                            tr("Library (*.json)"));
        if (path.isEmpty()) return false;
    }
    return saveLibrary(path);
}

bool MainWindow::maybeSaveLibrary() {
    if (!libraryModified_ || !dialogsEnabled_) return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved library"), tr("The spectral library has unsaved changes. Save them?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Cancel) return false;
    if (answer == QMessageBox::Save) return saveLibraryWithDialog(false);
    return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (maybeSaveLibrary())
        event->accept();
    else
        event->ignore();
}

void MainWindow::updateTitle() {
    setWindowModified(libraryModified_);
}

void MainWindow::showFrame(int row) {
    if (!flight_ || row < 0 || row >= static_cast<int>(flight_->frames.size())) return;
    const FlightFrame& frame = flight_->frames[row];
    try {
        const std::filesystem::path path = flight_->cubePath(frame);
        showCube(readCube(path), tr("Frame %1").arg(frame.id), QString::fromStdString(path.string()),
                 frame.id);
    } catch (const std::exception& e) {
        reportError(tr("Cannot open frame"), QString::fromStdString(e.what()));
    }
}

void MainWindow::libraryChanged(bool modified) {
    libraryModified_ = modified;
    updateTitle();
    refreshLibraryList();
    classificationPanel_->setLegend(library_, classification_ ? &classification_->result : nullptr);
    classificationPanel_->scheduleRun();
}

void MainWindow::refreshLibraryList() {
    libraryList_->clear();
    std::vector<SpectrumPlot::Curve> references;
    for (const SpectralClass& cls : library_.classes()) {
        QPixmap swatch(14, 14);
        swatch.fill(toQColor(cls.colour));
        auto* item = new QListWidgetItem(QIcon(swatch), QString::fromStdString(cls.name), libraryList_);
        item->setToolTip(QString::fromStdString(cls.instanceLabel));
        item->setData(Qt::UserRole, cls.id);
        if (!cls.spectra.empty()) {
            SpectrumPlot::Curve curve;
            curve.name = QString::fromStdString(cls.name);
            curve.wavelengthsNm = cls.spectra.front().wavelengthsNm;
            curve.values = cls.spectra.front().values;
            curve.colour = toQColor(cls.colour);
            references.push_back(std::move(curve));
        }
    }
    spectrumPlot_->setReferences(std::move(references));
}

void MainWindow::runClassification() {
    if (!cube_) return;
    if (library_.empty()) {
        classificationPanel_->setStatus(tr("Open or build a library to classify"));
        return;
    }
    if (classificationPanel_->classifierId().empty()) return;
    ClassificationRequest request;
    request.cube = cube_;
    request.library = library_;
    request.classifierId = classificationPanel_->classifierId();
    request.threshold = classificationPanel_->threshold();
    worker_->submit(std::move(request));
}

void MainWindow::applyClassification(const ClassificationOutcome& outcome) {
    if (outcome.cube != cube_) return;  // a result for a frame no longer shown
    if (!outcome.error.empty()) {
        classification_.reset();
        spectrumPlot_->setClassMeans({});
        imageView_->setOverlay({});
        imageView_->setEdges({});
        classificationPanel_->setStatus(
            tr("Classification failed: %1").arg(QString::fromStdString(outcome.error)));
        classificationPanel_->setLegend(library_);
        emit classificationUpdated();
        return;
    }
    classification_ = outcome;
    updateOverlay();
    std::vector<SpectrumPlot::Curve> means;
    for (const auto& [label, mean] : outcome.classMeans) {
        const SpectralClass* cls = library_.findById(label);
        SpectrumPlot::Curve curve;
        curve.name = tr("Mean %1 (%2 px)")
                         .arg(cls ? QString::fromStdString(cls->name) : QString::number(label))
                         .arg(outcome.classPixelCounts.at(label));
        curve.wavelengthsNm = outcome.cube->metadata().wavelengthsNm;
        curve.values = mean;
        curve.colour = cls ? toQColor(cls->colour) : QColor(Qt::gray);
        means.push_back(std::move(curve));
    }
    spectrumPlot_->setClassMeans(std::move(means));
    const auto& labels = outcome.result.labels;
    const auto unknown = std::count(labels.begin(), labels.end(), std::uint16_t{0});
    classificationPanel_->setLegend(library_, &classification_->result);
    classificationPanel_->setStatus(tr("%1: %2 of %3 pixels unknown")
                                        .arg(classificationPanel_->classifierCombo()->currentText())
                                        .arg(unknown)
                                        .arg(labels.size()));
    emit classificationUpdated();
}

void MainWindow::updateOverlay() {
    if (!classification_) return;
    const ClassificationResult& r = classification_->result;
    imageView_->setOverlay(
        LabelOverlay::labelImage(r.labels, r.width, r.height, LabelOverlay::classColours(library_)));
    imageView_->setEdges(LabelOverlay::edgeImage(classification_->edges, r.width, r.height));
    imageView_->setEdgesVisible(classificationPanel_->edgesShown());
}

void MainWindow::showPixel(int x, int y) {
    if (!cube_ || x < 0 || y < 0 || x >= cube_->width() || y >= cube_->height()) return;
    picked_ = QPoint(x, y);
    addClassAction_->setEnabled(true);
    spectrumPlot_->setPixelSpectrum(tr("Pixel x=%1 y=%2").arg(x).arg(y), cube_->metadata().wavelengthsNm,
                                    cube_->spectrumAsDouble(x, y));
}

bool MainWindow::addClassFromPickedPixel() {
    if (!cube_ || !picked_) {
        reportError(tr("Add class"), tr("Click a pixel first"));
        return false;
    }
    NewClassInfo suggestion{tr("Class %1").arg(library_.size() + 1),
                            toQColor(paletteColour(static_cast<int>(library_.size()))), QString()};
    const std::optional<NewClassInfo> info =
        classPrompt_ ? classPrompt_(suggestion) : AddClassDialog::ask(suggestion, this);
    if (!info) return false;
    return addClassFromPickedPixel(*info);
}

bool MainWindow::addClassFromPickedPixel(const NewClassInfo& info) {
    if (!cube_ || !picked_) {
        reportError(tr("Add class"), tr("Click a pixel first"));
        return false;
    }
    ReferenceSpectrum spectrum;
    spectrum.wavelengthsNm = cube_->metadata().wavelengthsNm;
    spectrum.fwhmNm = cube_->metadata().fwhmNm;
    if (spectrum.fwhmNm.size() != spectrum.wavelengthsNm.size()) spectrum.fwhmNm.clear();
    spectrum.values = cube_->spectrumAsDouble(picked_->x(), picked_->y());
    spectrum.valueUnit = cube_->sampleType() == SampleType::Float32 ? "data" : "DN";
    spectrum.provenance.kind = Provenance::Kind::PickedPixel;
    spectrum.provenance.file = cubePath_.toStdString();
    spectrum.provenance.frame = frameId_;
    spectrum.provenance.x = picked_->x();
    spectrum.provenance.y = picked_->y();
    SpectralClass cls;
    cls.name = info.name.trimmed().toStdString();
    const QColor colour = info.colour.isValid() ? info.colour : toQColor(paletteColour(int(library_.size())));
    cls.colour = Rgb8{static_cast<std::uint8_t>(colour.red()), static_cast<std::uint8_t>(colour.green()),
                      static_cast<std::uint8_t>(colour.blue())};
    cls.instanceLabel = info.instanceLabel.trimmed().toStdString();
    cls.spectra.push_back(std::move(spectrum));
    try {
        const SpectralClass& added = library_.addClass(std::move(cls));
        statusBar()->showMessage(tr("Added class \"%1\" from pixel (%2, %3)")
                                     .arg(QString::fromStdString(added.name))
                                     .arg(picked_->x())
                                     .arg(picked_->y()));
    } catch (const std::exception& e) {
        reportError(tr("Cannot add class"), QString::fromStdString(e.what()));
        return false;
    }
    libraryChanged(true);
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
                        [this, path] {
                            if (path.endsWith("flight.json") || QFileInfo(path).isDir())
                                openFlight(path);
                            else if (path.endsWith(".json")) {
                                if (maybeSaveLibrary()) openLibrary(path);
                            } else
                                openCube(path);
                        })
            ->setToolTip(path);
    }
    recentMenu_->setEnabled(!recentMenu_->isEmpty());
}

}  // namespace spectramap::gui
