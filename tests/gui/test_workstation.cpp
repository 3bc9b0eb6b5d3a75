// The workstation's mapping jobs driven as a person would: edit the library with undo, override a class
// threshold, vectorize the frame, process the flight into the map canvas, click a feature, export the map.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QListWidget>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QScopeGuard>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>
#include <csignal>

#include "classificationpanel.h"
#include "classthresholdtable.h"
#include "cube/falsergb.h"
#include "exportdialog.h"
#include "imageview.h"
#include "librarydocument.h"
#include "librarypanel.h"
#include "livedialog.h"
#include "livejob.h"
#include "guitestsupport.h"
#include "mainwindow.h"
#include "mapcanvas.h"
#include "spectrumplot.h"

using spectramap::gui::MainWindow;
using spectramap::test::labelCount;

using spectramap::test::pointInside;
using spectramap::test::runCli;

namespace {
constexpr int kTimeoutMs = 60000;


// Features of a layer of a vector file, through OGR.
long long featureCount(const QString& path, const char* layer) {
    GDALAllRegister();
    std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(
        GDALOpenEx(path.toUtf8().constData(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr)));
    if (!ds) return -1;
    OGRLayer* l = ds->GetLayerByName(layer);
    return l ? l->GetFeatureCount() : -1;
}


}  // namespace

class WorkstationTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        spectramap::test::useTestSettings("SpectramapWorkstationTest");
        QVERIFY(demoDir_.isValid());
        QVERIFY(runCli({"demo-data", "--out", demoDir_.path(), "--frames", "4", "--size", "96x96"}));
    }

    void editsTheLibraryWithUndoAndRedo() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        const spectramap::SpectralLibrary original = window.library();
        QVERIFY(!window.isLibraryModified());
        auto* panel = window.libraryPanel();
        auto* undo = window.libraryDocument()->undoStack();
        QCOMPARE(panel->list()->count(), static_cast<int>(original.size()));

        // Rename in place, as a double-click edit does.
        const int grass = original.findByName("grass")->id;
        QVERIFY(panel->selectClass(grass));
        panel->list()->currentItem()->setText("lawn");
        QVERIFY(window.library().findByName("lawn") != nullptr);
        QCOMPARE(window.library().findByName("lawn")->id, grass);
        QVERIFY(window.isLibraryModified());
        QVERIFY(window.isWindowModified());
        // A duplicate name is refused with a message and the list shows the library's name again.
        panel->list()->currentItem()->setText("water");
        QVERIFY(window.lastError().contains("water"));
        QCOMPARE(panel->list()->currentItem()->text(), QString("lawn"));
        QCOMPARE(undo->count(), 1);

        window.libraryDocument()->recolour(grass, {1, 2, 3});
        window.libraryDocument()->setInstanceLabel(grass, "landscape/vegetation/lawn");
        const int water = original.findByName("water")->id;
        QVERIFY(panel->selectClass(water));
        panel->deleteSelected();
        QVERIFY(window.library().findById(water) == nullptr);
        QCOMPARE(panel->list()->count(), static_cast<int>(original.size()) - 1);
        QCOMPARE(undo->count(), 4);

        // Undo every edit: exactly the library that was opened, and unmodified again.
        for (int i = 0; i < 4; ++i) undo->undo();
        QVERIFY(window.library() == original);
        QVERIFY(!window.isLibraryModified());
        // Redo brings them back in order.
        undo->redo();
        undo->redo();
        QCOMPARE(window.library().findById(grass)->name, std::string("lawn"));
        QCOMPARE(window.library().findById(grass)->colour.b, 3);
        QVERIFY(window.isLibraryModified());

        // Saving makes the current state clean; undoing past it is modified again.
        QTemporaryDir dir;
        QVERIFY(window.saveLibrary(dir.filePath("saved.json")));
        QVERIFY(!window.isLibraryModified());
        undo->undo();
        QVERIFY(window.isLibraryModified());

        // Import adds classes as one undoable edit (names made unique); export writes JSON and ENVI .sli.
        const std::size_t before = window.library().size();
        QVERIFY2(window.importLibrary(QDir(demoDir_.path()).filePath("library.json")),
                 qPrintable(window.lastError()));
        QCOMPARE(window.library().size(), 2 * before);
        QVERIFY(window.library().findByName("water (2)") != nullptr);
        undo->undo();
        QCOMPARE(window.library().size(), before);
        QVERIFY(window.exportLibrary(dir.filePath("out.sli")));
        QVERIFY(QFile::exists(dir.filePath("out.sli")) && QFile::exists(dir.filePath("out.hdr")));
        QVERIFY(!window.importLibrary(dir.filePath("missing.csv")));
        QVERIFY(window.lastError().contains("missing.csv"));
    }

    void perClassThresholdOverridesApply() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(window.classification() != nullptr, kTimeoutMs);
        const int grass = window.library().findByName("grass")->id;
        const std::size_t grassPixels = labelCount(window, grass);
        QVERIFY(grassPixels > 10);
        int other = 0;
        for (const auto& cls : window.library().classes())
            if (cls.id != grass && labelCount(window, cls.id) > 0) other = cls.id;
        QVERIFY(other != 0);
        // Grass gets a threshold of 0: only its own picked pixel (angle 0) can stay grass.
        window.classificationPanel()->classThresholdTable()->setOverride(grass, 0.0);
        QCOMPARE(window.classificationPanel()->classThresholds().at(grass), 0.0);
        QTRY_VERIFY_WITH_TIMEOUT(labelCount(window, grass) <= 1, kTimeoutMs);
        // The other classes keep the global threshold.
        QVERIFY(labelCount(window, other) > 0);
        window.classificationPanel()->classThresholdTable()->setOverride(grass, std::nullopt);
        QTRY_COMPARE_WITH_TIMEOUT(labelCount(window, grass), grassPixels, kTimeoutMs);
    }

    void vectorizesTheFrameWithTheAreaFilterAndApproximation() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        auto* panel = window.classificationPanel();
        panel->minAreaSpinBox()->setValue(0);  // off
        QTRY_VERIFY_WITH_TIMEOUT(window.classification() &&
                                     window.classification()->polygons.regionsAbsorbed == 0 &&
                                     !window.classification()->exactPolygons.empty(),
                                 kTimeoutMs);
        const int regionsUnfiltered = window.classification()->polygons.regions;
        // A minimum of 2 m^2 absorbs the small regions; the overlay shows the filtered labels.
        panel->minAreaSpinBox()->setValue(2.0);
        QTRY_VERIFY_WITH_TIMEOUT(window.classification()->polygons.regionsAbsorbed > 0, kTimeoutMs);
        const auto& outcome = *window.classification();
        QVERIFY(outcome.polygons.regions < regionsUnfiltered);
        QCOMPARE(static_cast<int>(outcome.exactPolygons.size()), outcome.polygons.regions);
        // The thickness approximation keeps fewer vertices than the exact pixel boundaries.
        QVERIFY(outcome.polygons.verticesApproximated < outcome.polygons.verticesExact);
        QVERIFY(window.imageView()->approximatedPolygonsVisible());
        QVERIFY(!window.imageView()->exactPolygonsVisible());
        panel->exactPolygonsCheckBox()->setChecked(true);
        panel->approximatedPolygonsCheckBox()->setChecked(false);
        QVERIFY(window.imageView()->exactPolygonsVisible());
        QVERIFY(!window.imageView()->approximatedPolygonsVisible());
        // A larger thickness drops more vertices.
        const std::size_t at2 = outcome.polygons.verticesApproximated;
        panel->toleranceSpinBox()->setValue(6.0);
        QTRY_VERIFY_WITH_TIMEOUT(window.classification()->polygons.verticesApproximated < at2, kTimeoutMs);
        // Exact boundaries: no approximated polygons.
        panel->approximationCombo()->setCurrentIndex(panel->approximationCombo()->findData(QStringLiteral("none")));
        QTRY_VERIFY_WITH_TIMEOUT(window.classification()->approximatedPolygons.empty(), kTimeoutMs);
    }

    void processesTheFlightIntoTheMapAndExportsIt() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.resize(1300, 850);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        QSignalSpy done(&window, &MainWindow::processingFinished);
        QVERIFY2(window.processFlight(), qPrintable(window.lastError()));
        QVERIFY(window.isProcessing());
        QVERIFY(window.progressDialog() != nullptr);
        QVERIFY(done.wait(kTimeoutMs));
        QCOMPARE(done.front().at(0).toBool(), false);  // not canceled
        QCOMPARE(done.front().at(1).toString(), QString());
        const auto result = window.processResult();
        QVERIFY(result != nullptr);
        QCOMPARE(result->frames.size(), std::size_t(4));
        QCOMPARE(result->failedFrames(), 0);

        // The canvas shows every footprint and feature, in the map CRS.
        auto* canvas = window.mapCanvas();
        QCOMPARE(window.centralTabs()->currentWidget(), canvas);
        QCOMPARE(canvas->scene().footprints.size(), std::size_t(4));
        QCOMPARE(canvas->scene().features.size(), result->map.features().size());
        QCOMPARE(canvas->scene().zone.epsg(), result->map.zone().epsg());
        QVERIFY(canvas->scaleBarMetres() > 0);

        // Click the biggest feature: its attributes appear.
        const auto biggest =
            std::max_element(result->map.features().begin(), result->map.features().end(),
                             [](const auto& a, const auto& b) { return a.second.areaM2 < b.second.areaM2; });
        const QPointF at = canvas->toWidget(pointInside(*canvas->scene().feature(biggest->first)));
        QTest::mouseClick(canvas, Qt::LeftButton, Qt::NoModifier, at.toPoint());
        QVERIFY(canvas->selectedFeature().has_value());
        QCOMPARE(window.featureTable()->item(1, 1)->text(),
                 QString::fromStdString(result->map.features().at(*canvas->selectedFeature()).className));
        // Hovering shows latitude and longitude near the flight's first frame.
        QTest::mouseMove(canvas, canvas->rect().center());
        const QString position = window.mapPositionText();
        const double lat = window.flight()->frames.front().pose.latitudeDeg;
        QVERIFY2(position.startsWith(QString::number(std::abs(lat), 'f', 2).left(4)), qPrintable(position));
        // Zoom keeps the point under the cursor.
        const QPointF before = canvas->toMap(QPointF(100, 80));
        canvas->zoomBy(2.0, QPointF(100, 80));
        QVERIFY(QLineF(canvas->toMap(QPointF(100, 80)), before).length() < 1e-6);

        // Export: a GeoPackage with every feature and footprint, a GeoJSON, and a clear error for a bad path.
        QTemporaryDir dir;
        spectramap::gui::ExportChoice gpkg{
            spectramap::MapExportFormat::GeoPackage, dir.filePath("map.gpkg"), {}};
        QVERIFY2(window.exportMap(gpkg), qPrintable(window.lastError()));
        QCOMPARE(featureCount(gpkg.path, "features"), static_cast<long long>(result->map.features().size()));
        QCOMPARE(featureCount(gpkg.path, "footprints"), 4LL);
        spectramap::gui::ExportDialog dialog(dir.path(), "flight");
        dialog.setFormat(spectramap::MapExportFormat::GeoJson);
        QVERIFY(dialog.pathEdit()->text().endsWith("flight.geojson"));
        dialog.setFormat(spectramap::MapExportFormat::Shapefile);
        QVERIFY(dialog.pathEdit()->text().endsWith("flight_shp"));
        QVERIFY(window.exportMap(dialog.choice()));
        QCOMPARE(featureCount(dir.filePath("flight_shp/features.shp"), "features"),
                 static_cast<long long>(result->map.features().size()));
        spectramap::gui::ExportChoice bad{
            spectramap::MapExportFormat::GeoPackage, "/proc/no/such/dir/map.gpkg", {}};
        QVERIFY(!window.exportMap(bad));
        QVERIFY(window.lastError().contains("/proc/no/such/dir"));
        QCOMPARE(featureCount(gpkg.path, "features"), static_cast<long long>(result->map.features().size()));
    }

    void cancelKeepsTheFramesDoneSoFar() {
        QTemporaryDir longFlight;
        QVERIFY(runCli({"demo-data", "--out", longFlight.path(), "--frames", "12", "--size", "160x160"}));
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(longFlight.path()), qPrintable(window.lastError()));
        QSignalSpy done(&window, &MainWindow::processingFinished);
        QVERIFY(window.processFlight());
        QVERIFY(!window.processFlight());  // one run at a time
        auto* cancel = window.progressDialog()->findChild<QPushButton*>();
        QVERIFY(cancel != nullptr);
        QTest::mouseClick(cancel, Qt::LeftButton);  // the dialog's Cancel button
        QVERIFY(done.wait(kTimeoutMs));
        QCOMPARE(done.front().at(0).toBool(), true);
        const auto result = window.processResult();
        QVERIFY(result && result->canceled);
        QVERIFY(result->frames.size() < 12);
        QCOMPARE(window.mapCanvas()->scene().footprints.size(), result->map.footprints().size());
        QVERIFY(!window.isProcessing());
        QVERIFY(window.progressDialog() == nullptr);
    }

    void mapsLiveFromAReplayedRecording() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        // The live dialog lists the loaded source plugins.
        spectramap::gui::LiveDialog dialog(window.pluginRegistry(), demoDir_.path());
        QVERIFY(dialog.sourceCombo()->findData(QStringLiteral("sources.replay")) >= 0);
        QCOMPARE(dialog.choice().sourceId, std::string("sources.replay"));
        QCOMPARE(QString::fromStdString(dialog.choice().request.path.string()), demoDir_.path());

        // A fixed 20 Hz replay of the 4 frames, queue large enough for none to drop: the map of all four.
        spectramap::SourceRequest request;
        request.path = demoDir_.path().toStdString();
        request.timing = spectramap::ReplayTiming::FixedRate;
        request.rateHz = 20;
        QSignalSpy done(&window, &MainWindow::liveFinished);
        QVERIFY2(window.startLive("sources.replay", request, 8), qPrintable(window.lastError()));
        QVERIFY(window.isLive());
        QVERIFY(!window.processFlight());  // one run at a time
        QVERIFY(done.wait(kTimeoutMs));
        QCOMPARE(done.front().at(0).toString(), QString());
        const auto& stats = window.liveJob()->lastStats();
        QCOMPARE(stats.received, 4);
        QCOMPARE(stats.processed + stats.dropped, stats.received);
        const auto result = window.processResult();
        QVERIFY(result != nullptr);
        QCOMPARE(static_cast<std::int64_t>(result->map.footprints().size()), stats.processed);
        QCOMPARE(window.mapCanvas()->scene().footprints.size(), result->map.footprints().size());

        // The live view shows the frame just mapped; a class added from one of its pixels mid-run takes
        // effect on the next frames (2 Hz: the frames after the first are still to come).
        window.classificationPanel()->minAreaSpinBox()->setValue(0);  // single pixels stay
        request.rateHz = 2;
        done.clear();
        QVERIFY(window.startLive("sources.replay", request, 8));
        QTRY_VERIFY_WITH_TIMEOUT(window.currentCube() != nullptr && !window.imageView()->overlay().isNull(),
                                 kTimeoutMs);
        QCOMPARE(window.imageView()->image().size(), QSize(96, 96));
        window.pickPixel(48, 48);
        QVERIFY2(
            window.addClassFromPickedPixel({"live tarp", QColor(255, 0, 255), "landscape/artificial/tarp"}),
            qPrintable(window.lastError()));
        QVERIFY(done.wait(kTimeoutMs));
        bool liveTarp = false;
        for (const auto& [id, f] : window.processResult()->map.features())
            liveTarp |= f.className == "live tarp";
        QVERIFY(liveTarp);

        // Looping as fast as possible runs until Stop, which keeps a complete map.
        request.timing = spectramap::ReplayTiming::AsFastAsPossible;
        request.loop = true;
        done.clear();
        QVERIFY(window.startLive("sources.replay", request, 2));
        QTRY_VERIFY_WITH_TIMEOUT(
            window.liveJob()->isRunning() && window.mapCanvas()->scene().footprints.size() >= 6, kTimeoutMs);
        window.stopLive();
        QVERIFY(done.wait(kTimeoutMs));
        const auto looped = window.processResult();
        QVERIFY(looped->map.footprints().size() >= 6);
        QCOMPARE(static_cast<std::int64_t>(looped->map.footprints().size()),
                 window.liveJob()->lastStats().processed);
        QTemporaryDir dir;
        QVERIFY(window.exportMap({spectramap::MapExportFormat::GeoPackage, dir.filePath("live.gpkg"), {}}));
        QCOMPARE(featureCount(dir.filePath("live.gpkg"), "footprints"),
                 static_cast<long long>(looped->map.footprints().size()));
        // A source that cannot open the path reports why.
        request.path = dir.filePath("nothing-here").toStdString();
        request.loop = false;
        done.clear();
        QVERIFY(window.startLive("sources.replay", request, 2));
        QVERIFY(done.wait(kTimeoutMs));
        QVERIFY(window.lastError().contains("nothing-here"));
    }

    void choosesTheFalseRgbBandsByWavelength() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        const auto& wavelengths = window.currentCube()->metadata().wavelengthsNm;
        const QImage before = window.imageView()->image();
        window.setRgbWavelengths(850, 650, 550);  // a colour-infrared composite
        // The choice is remembered: put the usual composite back for the tests after this one, pass or fail.
        const auto restoreRgb = qScopeGuard([&window] { window.setRgbWavelengths(640, 550, 460); });
        const std::array<int, 3> bands = window.rgbBands();
        QCOMPARE(bands[0], spectramap::nearestBand(wavelengths, 850));
        QCOMPARE(bands[1], spectramap::nearestBand(wavelengths, 650));
        QCOMPARE(bands[2], spectramap::nearestBand(wavelengths, 550));
        QVERIFY(window.imageView()->image() != before);
        // Remembered for the next window, and used for every frame shown.
        MainWindow other;
        other.setDialogsEnabled(false);
        QVERIFY(other.openFlight(demoDir_.path()));
        QCOMPARE(other.rgbBands(), bands);
    }

    void exportsThePlotAsSvg() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        QTemporaryDir dir;
        // The plot's lines (Qt Charts through QSvgGenerator): <polyline> for solid segments, <path> else.
        const auto exported = [&dir, &window](const QString& name) {
            const QString svg = dir.filePath(name);
            if (!window.spectrumPlot()->exportSvg(svg)) return QByteArray();
            QFile file(svg);
            return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
        };
        const auto lines = [](const QByteArray& text) {
            return text.count("<polyline") + text.count("<path");
        };
        const QByteArray before = exported("before.svg");  // what the plot shows before a pixel is picked
        QVERIFY(before.contains("</svg>"));
        window.pickPixel(5, 5);
        const QByteArray text = exported("plot.svg");
        QVERIFY(text.contains("<svg"));
        QVERIFY(text.contains("</svg>"));
        // The picked spectrum is drawn: more line elements than before it was picked.
        QVERIFY2(
            lines(text) > lines(before),
            qPrintable(
                QString("%1 line elements before the pick, %2 after").arg(lines(before)).arg(lines(text))));
    }

    void recoversAfterTheWorkstationIsKilled() {
        QTemporaryDir autosaveRoot, work;
        qputenv("SPECTRAMAP_AUTOSAVE_DIR", autosaveRoot.path().toLocal8Bit());
        qputenv("SPECTRAMAP_AUTOSAVE_INTERVAL_MS", "200");
        const auto unsetAutosave = qScopeGuard([] {
            qunsetenv("SPECTRAMAP_AUTOSAVE_DIR");
            qunsetenv("SPECTRAMAP_AUTOSAVE_INTERVAL_MS");
        });
        const QString ready = work.filePath("ready.txt");
        QProcess child;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("QT_QPA_PLATFORM", "offscreen");
        child.setProcessEnvironment(env);
        child.start(SPECTRAMAP_CRASH_CHILD, {demoDir_.path(), ready});
        QVERIFY(child.waitForStarted());
        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(ready) || child.state() == QProcess::NotRunning, kTimeoutMs);
        QVERIFY2(child.state() == QProcess::Running, qPrintable(child.readAllStandardError()));
        QFile readyFile(ready);
        QVERIFY(readyFile.open(QIODevice::ReadOnly));
        const qint64 features = readyFile.readAll().toLongLong();
        QVERIFY(features > 0);
        const QDir childFolder(QDir(autosaveRoot.path()).filePath(QString::number(child.processId())));
        QVERIFY(childFolder.exists("session.json") && childFolder.exists("map.gpkg"));

        // Killed mid-work: unsaved library edits and a processed map, no chance to clean up.
        QVERIFY(::kill(static_cast<pid_t>(child.processId()), SIGKILL) == 0);
        QVERIFY(child.waitForFinished(10000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);

        MainWindow window;
        window.setDialogsEnabled(false);
        const auto session = window.recoverableSession();
        QVERIFY(session.has_value());
        QVERIFY(!session->mapFile.isEmpty());
        QVERIFY2(window.recoverSession(*session), qPrintable(window.lastError()));
        QVERIFY(window.flight().has_value());
        QVERIFY(window.library().findByName("crash tarp") != nullptr);
        QVERIFY(window.isLibraryModified());  // recovered edits are not saved yet
        QCOMPARE(static_cast<qint64>(window.processResult()->map.features().size()), features);
        QCOMPARE(window.mapCanvas()->scene().footprints.size(), std::size_t(4));
        // Undo shows what the library file holds.
        window.libraryDocument()->undoStack()->undo();
        QVERIFY(window.library().findByName("crash tarp") == nullptr);
        window.libraryDocument()->undoStack()->redo();
        // The recovered map exports like a processed one; the crashed session is gone.
        QTemporaryDir out;
        QVERIFY(
            window.exportMap({spectramap::MapExportFormat::GeoPackage, out.filePath("recovered.gpkg"), {}}));
        QCOMPARE(featureCount(out.filePath("recovered.gpkg"), "features"), features);
        QVERIFY(!childFolder.exists());
        QVERIFY(!window.recoverableSession().has_value());
    }

    // PNGs of the populated workstation for a person to look at (run under Xvfb by the gui.screenshots test).
    void writesScreenshots() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(
            window.classification() != nullptr && !window.classification()->approximatedPolygons.empty(),
            kTimeoutMs);
        window.pickPixel(30, 30);
        window.spectrumPlot()->pinPixel();
        window.pickPixel(70, 60);
        window.classificationPanel()->findChild<QTabWidget*>("classificationTabs")->setCurrentIndex(2);
        QTest::qWait(150);
        const QDir out(SPECTRAMAP_GUI_SCREENSHOT_DIR);
        QVERIFY(window.grab().save(out.filePath("workstation_frame_polygons.png")));
        QSignalSpy done(&window, &MainWindow::processingFinished);
        QVERIFY(window.processFlight());
        QVERIFY(done.wait(kTimeoutMs));
        QVERIFY(window.mapCanvas()->scene().features.size() > 0);
        const auto& features = window.processResult()->map.features();
        window.mapCanvas()->selectAt(window.mapCanvas()->toWidget(
            pointInside(*window.mapCanvas()->scene().feature(features.begin()->first))));
        QTest::qWait(150);
        QVERIFY(window.grab().save(out.filePath("workstation_map.png")));
        QVERIFY(window.mapCanvas()->grab().save(out.filePath("workstation_map_canvas.png")));
        window.classificationPanel()->findChild<QTabWidget*>("classificationTabs")->setCurrentIndex(1);
        QTest::qWait(100);
        QVERIFY(window.classificationPanel()->grab().save(out.filePath("workstation_class_thresholds.png")));
        QVERIFY(window.libraryPanel()->grab().save(out.filePath("workstation_library.png")));
        spectramap::gui::ExportDialog dialog(demoDir_.path(), "map");
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QVERIFY(dialog.grab().save(out.filePath("workstation_export_dialog.png")));
        dialog.close();

        // Live mode mid-run: the frame just mapped, the growing map beside it, the counters in the status
        // bar.
        spectramap::SourceRequest request;
        request.path = demoDir_.path().toStdString();
        request.timing = spectramap::ReplayTiming::FixedRate;
        request.rateHz = 8;
        request.loop = true;
        QSignalSpy liveDone(&window, &MainWindow::liveFinished);
        QVERIFY2(window.startLive("sources.replay", request, 2), qPrintable(window.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(window.mapCanvas()->scene().footprints.size() >= 6 &&
                                     window.statusBar()->currentMessage().startsWith("Live:"),
                                 kTimeoutMs);
        QVERIFY(window.grab().save(out.filePath("workstation_live.png")));
        window.stopLive();
        QVERIFY(liveDone.wait(kTimeoutMs));
    }

  private:
    QTemporaryDir demoDir_;
};

QTEST_MAIN(WorkstationTest)
#include "test_workstation.moc"
