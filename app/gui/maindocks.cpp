#include "maindocks.h"

#include <QDockWidget>
#include <QHeaderView>
#include <QListWidget>
#include <QMainWindow>
#include <QTableWidget>

#include "classificationpanel.h"
#include "librarypanel.h"
#include "mainwindow.h"
#include "source/flight.h"
#include "spectrumplot.h"

namespace spectramap::gui {

namespace {

QDockWidget* addDock(QMainWindow* window, QWidget* widget, const QString& title, const char* objectName,
                     Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, window);
    dock->setObjectName(objectName);
    dock->setWidget(widget);
    window->addDockWidget(area, dock);
    return dock;
}

}  // namespace

MainDocks::MainDocks(QMainWindow* window, LibraryDocument* library) {
    frameList = new QListWidget(window);
    addDock(window, frameList, MainWindow::tr("Frames"), "FramesDock", Qt::LeftDockWidgetArea);

    libraryPanel = new LibraryPanel(library, window);
    addDock(window, libraryPanel, MainWindow::tr("Library"), "LibraryDock", Qt::LeftDockWidgetArea);

    featureTable = new QTableWidget(0, 2, window);
    featureTable->setObjectName("FeatureTable");
    featureTable->setHorizontalHeaderLabels({MainWindow::tr("Attribute"), MainWindow::tr("Value")});
    featureTable->horizontalHeader()->setStretchLastSection(true);
    featureTable->verticalHeader()->hide();
    featureTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
    // Room for every attribute row (a dock squeezed to its minimum showed two).
    featureTable->setMinimumHeight(featureTable->horizontalHeader()->sizeHint().height() +
                                   9 * featureTable->verticalHeader()->defaultSectionSize() + 4);
    addDock(window, featureTable, MainWindow::tr("Map Feature"), "FeatureDock", Qt::RightDockWidgetArea);

    classificationPanel = new ClassificationPanel(window);
    QDockWidget* classification = addDock(window, classificationPanel, MainWindow::tr("Classification"),
                                          "ClassificationDock", Qt::RightDockWidgetArea);

    spectrumPlot = new SpectrumPlot(window);
    QDockWidget* plot = addDock(window, spectrumPlot, MainWindow::tr("Spectral Plot"), "SpectralPlotDock",
                                Qt::BottomDockWidgetArea);
    plot->setMinimumHeight(260);  // curves need room; the image view takes the rest
    window->resizeDocks({plot}, {320}, Qt::Vertical);
    window->resizeDocks({classification}, {300}, Qt::Horizontal);
}

void listFlightFrames(QListWidget* frameList, const Flight& flight) {
    frameList->clear();
    for (const FlightFrame& frame : flight.frames)
        frameList->addItem(MainWindow::tr("Frame %1  (%2 m AGL, heading %3°)")
                               .arg(frame.id)
                               .arg(frame.pose.heightAglM, 0, 'f', 1)
                               .arg(frame.pose.headingDeg, 0, 'f', 0));
}

}  // namespace spectramap::gui
