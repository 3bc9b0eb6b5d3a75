#include "mainactions.h"

#include <QAction>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMainWindow>
#include <QMenuBar>
#include <QSettings>
#include <QToolBar>
#include <QUndoStack>

#include "mainwindow.h"

namespace spectramap::gui {

namespace {

// The toolbar's own Undo/Redo keep their text ("Undo 'Rename...'" would resize the toolbar and move every
// button after it under the cursor); what they undo is in the tooltip.
void addUndoButtons(QToolBar* toolbar, QUndoStack* stack) {
    auto* toolbarUndo = new QAction(MainWindow::tr("Undo"), toolbar);
    toolbarUndo->setObjectName("toolbarUndo");
    auto* toolbarRedo = new QAction(MainWindow::tr("Redo"), toolbar);
    toolbarRedo->setObjectName("toolbarRedo");
    QObject::connect(toolbarUndo, &QAction::triggered, stack, &QUndoStack::undo);
    QObject::connect(toolbarRedo, &QAction::triggered, stack, &QUndoStack::redo);
    const auto syncToolbarUndo = [stack, toolbarUndo, toolbarRedo] {
        toolbarUndo->setEnabled(stack->canUndo());
        toolbarUndo->setToolTip(stack->canUndo() ? MainWindow::tr("Undo %1").arg(stack->undoText())
                                                 : MainWindow::tr("Nothing to undo"));
        toolbarRedo->setEnabled(stack->canRedo());
        toolbarRedo->setToolTip(stack->canRedo() ? MainWindow::tr("Redo %1").arg(stack->redoText())
                                                 : MainWindow::tr("Nothing to redo"));
    };
    QObject::connect(stack, &QUndoStack::indexChanged, toolbar, syncToolbarUndo);
    QObject::connect(stack, &QUndoStack::cleanChanged, toolbar, syncToolbarUndo);
    syncToolbarUndo();
    toolbar->addAction(toolbarUndo);
    toolbar->addAction(toolbarRedo);
}

// False-RGB bands by wavelength: the band nearest each value is shown.
std::array<QDoubleSpinBox*, 3> addRgbToolbar(QMainWindow* window) {
    QToolBar* rgbBar = window->addToolBar(MainWindow::tr("False RGB"));
    rgbBar->setObjectName("RgbToolbar");
    rgbBar->addWidget(new QLabel(MainWindow::tr(" False RGB: "), rgbBar));
    const QVariantList saved = QSettings().value("view/rgbNm").toList();
    const std::array<double, 3> defaults{640.0, 550.0, 460.0};
    const std::array<QString, 3> names{MainWindow::tr("R"), MainWindow::tr("G"), MainWindow::tr("B")};
    std::array<QDoubleSpinBox*, 3> spins{};
    for (int c = 0; c < 3; ++c) {
        rgbBar->addWidget(new QLabel(names[c], rgbBar));
        spins[c] = new QDoubleSpinBox(rgbBar);
        spins[c]->setRange(200, 2600);
        spins[c]->setDecimals(0);
        spins[c]->setSuffix(MainWindow::tr(" nm"));
        spins[c]->setKeyboardTracking(false);
        spins[c]->setValue(saved.size() == 3 ? saved[c].toDouble() : defaults[c]);
        rgbBar->addWidget(spins[c]);
    }
    return spins;
}

}  // namespace

MainActions::MainActions(QMainWindow* window, QUndoStack* undoStack) {
    QMenuBar* bar = window->menuBar();
    QMenu* file = bar->addMenu(MainWindow::tr("&File"));
    openCube = file->addAction(MainWindow::tr("Open &Cube..."));
    openCube->setShortcut(QKeySequence::Open);
    openFlight = file->addAction(MainWindow::tr("Open &Flight..."));
    openFlight->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    openFlight->setToolTip(MainWindow::tr("Open a flight (flight.json): its frames, poses and library"));
    importFlight = file->addAction(MainWindow::tr("I&mport Flight..."));
    importFlight->setObjectName("importFlightAction");
    importFlight->setToolTip(
        MainWindow::tr("Pose a folder of frames from the drone's flight log (PX4, ArduPilot, DJI CSV) and "
                       "write its flight file"));
    newLibrary = file->addAction(MainWindow::tr("&New Library"));
    newLibrary->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    openLibrary = file->addAction(MainWindow::tr("Open &Library..."));
    saveLibrary = file->addAction(MainWindow::tr("&Save Library"));
    saveLibrary->setShortcut(QKeySequence::Save);
    saveLibraryAs = file->addAction(MainWindow::tr("Save Library &As..."));
    saveLibraryAs->setShortcut(QKeySequence::SaveAs);
    recentMenu = file->addMenu(MainWindow::tr("&Recent Files"));
    file->addSeparator();
    quit = file->addAction(MainWindow::tr("&Quit"));
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = bar->addMenu(MainWindow::tr("&Edit"));
    QAction* undo = undoStack->createUndoAction(window, MainWindow::tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setObjectName("undoAction");
    QAction* redo = undoStack->createRedoAction(window, MainWindow::tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    redo->setObjectName("redoAction");
    edit->addAction(undo);
    edit->addAction(redo);

    QMenu* libraryMenu = bar->addMenu(MainWindow::tr("&Library"));
    addClass = libraryMenu->addAction(MainWindow::tr("&Add Class from Pixel..."));
    addClass->setToolTip(MainWindow::tr("Make a class of the picked pixel's spectrum and classify again"));
    addClass->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_K));
    addClass->setEnabled(false);
    pinPixel = libraryMenu->addAction(MainWindow::tr("&Pin Pixel Spectrum"));
    libraryMenu->addSeparator();
    importClasses = libraryMenu->addAction(MainWindow::tr("&Import Classes..."));
    exportLibrary = libraryMenu->addAction(MainWindow::tr("&Export Library..."));

    QMenu* mapMenu = bar->addMenu(MainWindow::tr("&Map"));
    process = mapMenu->addAction(MainWindow::tr("&Process Flight"));
    process->setToolTip(
        MainWindow::tr("Classify, vectorize, georeference and stitch every frame of the flight"));
    process->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
    exportMap = mapMenu->addAction(MainWindow::tr("&Export Map..."));
    exportMap->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    exportMap->setEnabled(false);
    mapMenu->addSeparator();
    openTeamMap = mapMenu->addAction(MainWindow::tr("Open &Team Map..."));
    openTeamMap->setObjectName("openTeamMapAction");
    openTeamMap->setToolTip(MainWindow::tr("Show the flights of a team map store (a GeoPackage or PostGIS)"));
    publishFlight = mapMenu->addAction(MainWindow::tr("P&ublish Flight..."));
    publishFlight->setObjectName("publishFlightAction");
    publishFlight->setToolTip(MainWindow::tr("Publish the processed flight into a team map store"));
    mapMenu->addSeparator();
    live = mapMenu->addAction(MainWindow::tr("Go &Live..."));
    live->setToolTip(MainWindow::tr("Map frames as a camera (or a replayed recording) delivers them"));
    live->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    stopLive = mapMenu->addAction(MainWindow::tr("&Stop Live"));
    stopLive->setEnabled(false);
    mapMenu->addSeparator();
    mapAccuracy = mapMenu->addAction(MainWindow::tr("Map &Accuracy..."));
    mapAccuracy->setToolTip(MainWindow::tr("Compare the stitched map with a georeferenced truth raster"));
    zoomMapToFit = mapMenu->addAction(MainWindow::tr("Zoom Map to &Fit"));
    zoomMapToFit->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_0));

    QMenu* view = bar->addMenu(MainWindow::tr("&View"));
    zoomFrameToFit = view->addAction(MainWindow::tr("Zoom to &Fit"));
    zoomFrameToFit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    view->addSeparator();
    for (QDockWidget* dock : window->findChildren<QDockWidget*>()) view->addAction(dock->toggleViewAction());

    QMenu* tools = bar->addMenu(MainWindow::tr("&Tools"));
    calibration = tools->addAction(MainWindow::tr("&Calibration..."));
    calibration->setObjectName("calibrationAction");
    calibration->setToolTip(
        MainWindow::tr("Calibrate the flight's raw counts to reflectance: dark and white "
                       "references, panels in the frames"));
    accuracy = tools->addAction(MainWindow::tr("&Accuracy Assessment..."));

    QMenu* help = bar->addMenu(MainWindow::tr("&Help"));
    about = help->addAction(MainWindow::tr("&About Spectramap"));
    aboutPlugins = help->addAction(MainWindow::tr("About &Plugins..."));
    aboutQt = help->addAction(MainWindow::tr("About &Qt"));

    QToolBar* toolbar = window->addToolBar(MainWindow::tr("Main"));
    toolbar->setObjectName("MainToolbar");
    toolbar->addAction(openCube);
    toolbar->addAction(openFlight);
    toolbar->addAction(saveLibrary);
    toolbar->addSeparator();
    addUndoButtons(toolbar, undoStack);
    toolbar->addSeparator();
    toolbar->addAction(addClass);
    toolbar->addAction(pinPixel);
    toolbar->addSeparator();
    toolbar->addAction(process);
    toolbar->addAction(live);
    toolbar->addAction(stopLive);
    toolbar->addAction(exportMap);

    rgbSpins = addRgbToolbar(window);
}

}  // namespace spectramap::gui
