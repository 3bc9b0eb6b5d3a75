// The Accuracy dialog driven as a person would: choose a truth raster, click Evaluate, read the heat map,
// figures and sweep; errors as messages; CSV export; classes mapped by hand for a truth without names; the
// Map tab on a flight processed in the workstation. The figures are checked against core computed here.
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>

#include <cmath>

#include "accuracydialog.h"
#include "classify/libraryreferences.h"
#include "confusionheatmap.h"
#include "cube/cubereader.h"
#include "cube/labelraster.h"
#include "evaluate/accuracycsv.h"
#include "evaluate/classmatching.h"
#include "evaluate/referenceevaluation.h"
#include "exportdialog.h"
#include "guitestsupport.h"
#include "mainwindow.h"
#include "map/mapevaluation.h"
#include "map/mapevaluationcsv.h"
#include "mapaccuracypanel.h"
#include "plugin/pluginregistry.h"
#include "sweepplot.h"

using namespace spectramap;
using spectramap::gui::AccuracyDialog;
using spectramap::gui::ConfusionHeatMap;
using spectramap::gui::MainWindow;
using spectramap::gui::MapAccuracyPanel;

namespace {
constexpr int kTimeoutMs = 60000;
constexpr int kWidth = 12, kHeight = 10, kBands = 4;
const std::string kSam = "classifiers.sam";

// Three classes in column bands (water | soil | grass), the last row unlabelled. Grass pixels drift towards
// soil from left to right, so some are confused and the angles spread (a sweep with a shape).
Cube syntheticCube() {
    Cube cube(kHeight, kWidth, kBands, SampleType::Float32);
    cube.metadata().wavelengthsNm = {450, 550, 650, 750};
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const double wobble = 0.02 * ((x * 7 + y * 3) % 5);
            std::array<double, kBands> s{};
            if (x < 4)
                s = {0.8, 0.5 + wobble, 0.2, 0.1};  // water
            else if (x < 8)
                s = {0.3, 0.4, 0.5 + wobble, 0.6};  // soil
            else {                                  // grass, then soil-like
                const double t = 0.3 * (x - 8);
                s = {0.1 + 0.2 * t, 0.3 + 0.1 * t, 0.25 + 0.27 * t + wobble, 0.8 - 0.2 * t};
            }
            for (int b = 0; b < kBands; ++b) cube.setSample(x, y, b, s[b]);
        }
    return cube;
}

LabelRaster syntheticTruth(int width = kWidth, int height = kHeight) {
    LabelRaster truth;
    truth.width = width;
    truth.height = height;
    truth.labels.assign(static_cast<std::size_t>(width) * height, 0);
    for (int y = 0; y + 1 < height; ++y)
        for (int x = 0; x < width; ++x) truth.at(x, y) = x < 4 ? 1 : x < 8 ? 2 : 3;
    truth.categories = {{0, "Unlabelled", {0, 0, 0}},
                        {1, "Water", {30, 90, 200}},
                        {2, "Soil", {160, 110, 60}},
                        {3, "Grass", {40, 170, 60}}};
    return truth;
}

ReferenceSpectrum spectrum(std::vector<double> values) {
    ReferenceSpectrum s;
    s.wavelengthsNm = {450, 550, 650, 750};
    s.values = std::move(values);
    return s;
}

// The library's names differ from the truth's in case only (matching is case-insensitive) and its ids are
// in another order, so the dialog must match by name.
SpectralLibrary syntheticLibrary() {
    SpectralLibrary library;
    library.addSpectrum("grass", spectrum({0.1, 0.3, 0.25, 0.8}));
    library.addSpectrum("WATER", spectrum({0.8, 0.52, 0.2, 0.1}));
    library.addSpectrum("Soil", spectrum({0.3, 0.4, 0.52, 0.6}));
    return library;
}

// What the dialog must show: the registry's SAM, the library matched by name, then the confusion matrix.
ConfusionMatrix expectedMatrix(const PluginRegistry& registry, const Cube& cube,
                               const SpectralLibrary& library, const LabelRaster& truth, double threshold) {
    ClassifierSettings settings;
    settings.threshold = threshold;
    const ClassificationResult result =
        registry.createClassifier(kSam)->classify(cube, referencesForCube(library, cube), settings);
    const ClassMatching matching = matchClasses(library, truth);
    return ConfusionMatrix(toTruthNumbering(result.labels, matching), truth.labels, matching.classes);
}

// A truth.tif copied alone, as a user mails it: without the .aux.xml sidecar GDAL keeps its names in.
QString copiedAlone(const QString& tif, const QString& folder) {
    QDir().mkpath(folder);
    const QString copy = QDir(folder).filePath("truth.tif");
    QFile::remove(copy);
    return QFile::copy(tif, copy) && !QFile::exists(copy + ".aux.xml") ? copy : QString();
}

QStringList rowNames(const QTableWidget& table) {
    QStringList names;
    for (int r = 0; r < table.rowCount(); ++r) names << table.item(r, 0)->text();
    return names;
}

bool sameCounts(const ConfusionHeatMap& map, const ConfusionMatrix& expected) {
    if (map.rowCount() != static_cast<int>(expected.classes().size())) return false;
    for (int r = 0; r < map.rowCount(); ++r)
        for (int c = 0; c < map.columnCount(); ++c)
            if (map.count(r, c) != expected.count(r, c)) return false;
    return true;
}

bool evaluateAndWait(AccuracyDialog& dialog) {
    QSignalSpy finished(&dialog, &AccuracyDialog::evaluationFinished);
    QTest::mouseClick(dialog.evaluateButton(), Qt::LeftButton);
    if (!finished.wait(kTimeoutMs)) return false;
    return finished.first().first().toBool();
}

// Into the build tree's tests/gui folder, beside the workstation's screenshots.
void saveScreenshot(QWidget& widget, const QString& name) {
    const QDir out(SPECTRAMAP_GUI_SCREENSHOT_DIR);
    QVERIFY(out.exists());
    QVERIFY(widget.grab().save(out.filePath(name)));
}
}  // namespace

class AccuracyDialogTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        spectramap::test::useTestSettings("SpectramapAccuracyTest");
        QVERIFY(dir_.isValid());
        registry_ = std::make_shared<PluginRegistry>();
        if (!registry_->isLoaded(kSam)) QFAIL("the SAM plugin is not in the build tree");
        info_ = registry_->classifierThreshold(kSam);
        cube_ = std::make_shared<const Cube>(syntheticCube());
        truthPath_ = dir_.filePath("truth.tif");
        writeLabelRaster(syntheticTruth(), truthPath_.toStdString());
    }

    void showsTheConfusionMatrixAndFiguresOfTheLibrary() {
        const double threshold = 10.0 * M_PI / 180;
        AccuracyDialog dialog(cube_, syntheticLibrary(), registry_, kSam, threshold, info_);
        dialog.setDialogsEnabled(false);
        dialog.show();
        dialog.truthPathEdit()->setText(truthPath_);
        QVERIFY(evaluateAndWait(dialog));

        const ConfusionMatrix expected = expectedMatrix(*registry_, *cube_, syntheticLibrary(),
                                                        readLabelRaster(truthPath_.toStdString()), threshold);
        QVERIFY(expected.unknown() > 0);  // the scene exercises the unknown column
        QVERIFY(expected.correct() < expected.total() - expected.unknown());  // and real confusion
        const ConfusionHeatMap* map = dialog.heatMap();
        QCOMPARE(map->rowNames(), (QStringList{"Water", "Soil", "Grass"}));
        QCOMPARE(map->columnNames(), (QStringList{"Water", "Soil", "Grass", "unknown"}));
        for (int r = 0; r < map->rowCount(); ++r)
            for (int c = 0; c < map->columnCount(); ++c) QCOMPARE(map->count(r, c), expected.count(r, c));
        QVERIFY(map->toolTipFor(2, 3).contains("Grass"));
        QVERIFY(map->toolTipFor(2, 3).contains(QString::number(expected.unknownCount(2))));
        // Contrast: dark cells take white text, light cells dark text.
        QCOMPARE(ConfusionHeatMap::textColourOn(ConfusionHeatMap::rampColour(1.0)), QColor(Qt::white));
        QVERIFY(ConfusionHeatMap::textColourOn(ConfusionHeatMap::rampColour(0.0)) != QColor(Qt::white));

        QCOMPARE(dialog.overallAccuracyLabel()->text(), QString::number(expected.overallAccuracy(), 'f', 3));
        QCOMPARE(dialog.kappaLabel()->text(), QString::number(expected.kappa(), 'f', 3));
        QCOMPARE(dialog.meanIouLabel()->text(), QString::number(expected.meanIou(), 'f', 3));
        QCOMPARE(dialog.unknownLabel()->text(),
                 QStringLiteral("%1 %").arg(100.0 * expected.unknownFraction(), 0, 'f', 1));
        QTableWidget* table = dialog.perClassTable();
        QCOMPARE(table->rowCount(), 3);
        QCOMPARE(table->item(1, 0)->text(), QStringLiteral("Soil"));
        QCOMPARE(table->item(1, 5)->text(), QString::number(expected.classAccuracy(1).truthPixels));
        QCOMPARE(table->item(2, 1)->text(),
                 QString::number(expected.classAccuracy(2).producersAccuracy, 'f', 3));

        // The sweep: one point per threshold of the default range, the unknown fraction never rising.
        const std::size_t points = sweepThresholds(info_.fromDisplay(dialog.sweepFromSpin()->value()),
                                                   info_.fromDisplay(dialog.sweepToSpin()->value()),
                                                   info_.fromDisplay(dialog.sweepStepSpin()->value()))
                                       .size();
        QVERIFY(points > 10);
        const auto* plot = dialog.sweepPlot();
        QCOMPARE(static_cast<std::size_t>(plot->overallAccuracySeries()->count()), points);
        QCOMPARE(static_cast<std::size_t>(plot->kappaSeries()->count()), points);
        const QList<QPointF> unknown = plot->unknownSeries()->points();
        QCOMPARE(static_cast<std::size_t>(unknown.size()), points);
        QVERIFY(unknown.front().y() > 0.5);  // threshold 0: only exact matches are accepted
        for (int i = 1; i < unknown.size(); ++i) QVERIFY(unknown[i].y() <= unknown[i - 1].y());
        QVERIFY(unknown.back().y() < 0.01);
        QVERIFY(plot->thresholdAxis()->titleText().contains("deg"));
        QCOMPARE(plot->markerSeries()->at(0).x(), info_.toDisplay(threshold));
    }

    void clickingTheSweepChoosesAThreshold() {
        AccuracyDialog dialog(cube_, syntheticLibrary(), registry_, kSam, 10.0 * M_PI / 180, info_);
        dialog.setDialogsEnabled(false);
        dialog.resize(1200, 850);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        dialog.truthPathEdit()->setText(truthPath_);
        QVERIFY(evaluateAndWait(dialog));

        // A click at 30 deg on the chart: the figures follow, "Use This Threshold" hands it on (radians).
        gui::SweepPlot* plot = dialog.sweepPlot();
        const QPointF scene = plot->chart()->mapToPosition(QPointF(30.0, 0.5), plot->overallAccuracySeries());
        const QPoint at = plot->mapFromScene(plot->chart()->mapToScene(scene));
        QTest::mouseClick(plot->viewport(), Qt::LeftButton, {}, at);
        QVERIFY(std::abs(info_.toDisplay(dialog.figuresThreshold()) - 30.0) < 0.5);
        const ConfusionMatrix at30 = dialog.outcome()->matrixAt(dialog.figuresThreshold());
        QCOMPARE(dialog.overallAccuracyLabel()->text(), QString::number(at30.overallAccuracy(), 'f', 3));
        QSignalSpy chosen(&dialog, &AccuracyDialog::thresholdChosen);
        QTest::mouseClick(dialog.useThresholdButton(), Qt::LeftButton);
        QCOMPARE(chosen.size(), 1);
        QCOMPARE(chosen.first().first().toDouble(), dialog.figuresThreshold());
    }

    void classMeansAgreeWithTheCore() {
        AccuracyDialog dialog(cube_, SpectralLibrary{}, registry_, kSam, info_.max, info_);
        dialog.setDialogsEnabled(false);
        dialog.truthPathEdit()->setText(truthPath_);
        QCOMPARE(dialog.referencesCombo()->currentIndex(), 1);  // no library: class means preselected
        QVERIFY(evaluateAndWait(dialog));
        ReferenceEvaluationSettings settings;
        settings.threshold = info_.max;
        const ConfusionMatrix expected = evaluateClassMeans(
            *registry_->createClassifier(kSam), *cube_, readLabelRaster(truthPath_.toStdString()), settings);
        for (int r = 0; r < dialog.heatMap()->rowCount(); ++r)
            for (int c = 0; c < dialog.heatMap()->columnCount(); ++c)
                QCOMPARE(dialog.heatMap()->count(r, c), expected.count(r, c));
    }

    void reportsATruthOfAnotherSize() {
        const QString small = dir_.filePath("small_truth.tif");
        writeLabelRaster(syntheticTruth(kWidth - 2, kHeight), small.toStdString());
        AccuracyDialog dialog(cube_, syntheticLibrary(), registry_, kSam, 0.2, info_);
        dialog.setDialogsEnabled(false);
        dialog.truthPathEdit()->setText(small);
        QVERIFY(!evaluateAndWait(dialog));
        QVERIFY(dialog.messageLabel()->text().contains("10 x 10 pixels but the cube is 12 x 10"));
        QCOMPARE(dialog.lastError(), dialog.messageLabel()->text());
        QVERIFY(!dialog.outcome());
        QVERIFY(!dialog.exportButton()->isEnabled());

        dialog.truthPathEdit()->setText(dir_.filePath("missing.tif"));
        QVERIFY(!evaluateAndWait(dialog));
        QVERIFY(dialog.messageLabel()->text().contains("Cannot read the truth raster"));
    }

    void reportsLibraryClassesTheTruthDoesNotHave() {
        SpectralLibrary library = syntheticLibrary();
        library.addSpectrum("Asphalt", spectrum({0.2, 0.2, 0.2, 0.2}));
        AccuracyDialog dialog(cube_, library, registry_, kSam, 0.2, info_);
        dialog.setDialogsEnabled(false);
        dialog.truthPathEdit()->setText(truthPath_);
        QVERIFY(!evaluateAndWait(dialog));
        const QString message = dialog.messageLabel()->text();
        QVERIFY2(message.contains("\"Asphalt\" not among the truth classes"), qPrintable(message));
        // Both lists, so the user sees what to rename.
        QVERIFY2(message.contains("Classifier classes: \"grass\", \"WATER\", \"Soil\", \"Asphalt\""),
                 qPrintable(message));
        QVERIFY2(message.contains("truth classes: \"Water\", \"Soil\", \"Grass\""), qPrintable(message));
        QVERIFY(!dialog.outcome());
    }

    // The issue's case: a library clicked in another order than the truth's ids (grass is 1 in the library,
    // 3 in the truth), the truth.tif copied without its sidecar. The names inside the TIFF match the classes;
    // the rows carry the truth's names.
    void matchesALibraryInAnotherOrderByName() {
        const QString copy = copiedAlone(truthPath_, dir_.filePath("mailed"));
        QVERIFY(!copy.isEmpty());
        const double threshold = 10.0 * M_PI / 180;
        const SpectralLibrary library = syntheticLibrary();
        QVERIFY(library.findByName("grass")->id != syntheticTruth().categories[3].value);
        AccuracyDialog dialog(cube_, library, registry_, kSam, threshold, info_);
        dialog.setDialogsEnabled(false);
        dialog.truthPathEdit()->setText(copy);
        QVERIFY2(evaluateAndWait(dialog), qPrintable(dialog.lastError()));
        const ConfusionMatrix expected =
            expectedMatrix(*registry_, *cube_, library, syntheticTruth(), threshold);
        QVERIFY(expected.overallAccuracy() > 0.7);
        QCOMPARE(dialog.overallAccuracyLabel()->text(), QString::number(expected.overallAccuracy(), 'f', 3));
        QCOMPARE(dialog.kappaLabel()->text(), QString::number(expected.kappa(), 'f', 3));
        QVERIFY(sameCounts(*dialog.heatMap(), expected));
        QCOMPARE(rowNames(*dialog.perClassTable()), (QStringList{"Water", "Soil", "Grass"}));
        QVERIFY(dialog.matchedByLabel()->text().contains("by name"));
        QVERIFY(!dialog.classMappingBox()->isVisibleTo(&dialog));
        QVERIFY(dialog.figuresCsv().contains("class_matching,by name"));
    }

    // A truth without class names: no guess by id. The dialog asks for the mapping (nothing prefilled: any
    // choice would be a guess), refuses to run half-filled, and the mapping by hand gives the right figures.
    void mapsTheClassesByHandForATruthWithoutNames() {
        LabelRaster unnamed = syntheticTruth();
        unnamed.categories.clear();
        const QString path = dir_.filePath("unnamed_truth.tif");
        writeLabelRaster(unnamed, path.toStdString());
        const double threshold = 10.0 * M_PI / 180;
        const SpectralLibrary library = syntheticLibrary();
        AccuracyDialog dialog(cube_, library, registry_, kSam, threshold, info_);
        dialog.setDialogsEnabled(false);
        dialog.resize(1280, 900);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        dialog.truthPathEdit()->setText(path);
        QVERIFY(!evaluateAndWait(dialog));
        QVERIFY2(dialog.lastError().contains("has no class names"), qPrintable(dialog.lastError()));
        QVERIFY(!dialog.outcome());
        QVERIFY(dialog.classMappingBox()->isVisible());
        QTableWidget* mapping = dialog.classMappingTable();
        QCOMPARE(rowNames(*mapping), (QStringList{"class 1", "class 2", "class 3"}));
        for (int r = 0; r < 3; ++r)
            QCOMPARE(static_cast<QComboBox*>(mapping->cellWidget(r, 1))->currentData().toInt(), -1);

        dialog.evaluate();  // half-filled: refused before anything runs
        QVERIFY(!dialog.isBusy());
        QVERIFY(dialog.lastError().contains("Choose the library class of every truth value"));
        QVERIFY(dialog.chooseLibraryClass(1, library.findByName("WATER")->id));
        QVERIFY(dialog.chooseLibraryClass(2, library.findByName("Soil")->id));
        QVERIFY(dialog.chooseLibraryClass(3, library.findByName("grass")->id));
        QVERIFY2(evaluateAndWait(dialog), qPrintable(dialog.lastError()));
        const ConfusionMatrix expected =
            expectedMatrix(*registry_, *cube_, library, syntheticTruth(), threshold);
        QCOMPARE(dialog.overallAccuracyLabel()->text(), QString::number(expected.overallAccuracy(), 'f', 3));
        QCOMPARE(dialog.kappaLabel()->text(), QString::number(expected.kappa(), 'f', 3));
        QVERIFY(sameCounts(*dialog.heatMap(), expected));
        QCOMPARE(rowNames(*dialog.perClassTable()), (QStringList{"class 1", "class 2", "class 3"}));
        QVERIFY(dialog.matchedByLabel()->text().contains("by hand"));
        QVERIFY(dialog.figuresCsv().contains("class_matching,by hand"));
        QTest::qWait(50);
        saveScreenshot(dialog, "accuracy_dialog_class_mapping.png");

        // The next opening prefills the user's own mapping for this file (and the truth path).
        AccuracyDialog again(cube_, library, registry_, kSam, threshold, info_);
        again.setDialogsEnabled(false);
        QCOMPARE(again.truthPathEdit()->text(), path);
        QVERIFY(!evaluateAndWait(again));
        QVERIFY(again.classMappingBox()->isVisibleTo(&again));
        QVERIFY2(evaluateAndWait(again), qPrintable(again.lastError()));
        QCOMPARE(again.overallAccuracyLabel()->text(), dialog.overallAccuracyLabel()->text());
        // Class means need no mapping: their references are the truth's own classes.
        again.referencesCombo()->setCurrentIndex(1);
        QVERIFY(!again.classMappingBox()->isVisibleTo(&again));
    }

    // Class means take the raster's own category names (here only inside the TIFF), not "class 1/2/3".
    void classMeansUseTheRastersCategoryNames() {
        const QString copy = copiedAlone(truthPath_, dir_.filePath("mailed_means"));
        QVERIFY(!copy.isEmpty());
        AccuracyDialog dialog(cube_, SpectralLibrary{}, registry_, kSam, info_.max, info_);
        dialog.setDialogsEnabled(false);
        dialog.truthPathEdit()->setText(copy);
        QVERIFY2(evaluateAndWait(dialog), qPrintable(dialog.lastError()));
        QCOMPARE(rowNames(*dialog.perClassTable()), (QStringList{"Water", "Soil", "Grass"}));
        QCOMPARE(dialog.heatMap()->rowNames(), (QStringList{"Water", "Soil", "Grass"}));
        QVERIFY(dialog.matchedByLabel()->text().contains("truth's own classes"));
    }

    void exportsTheFiguresAsCsv() {
        const double threshold = 10.0 * M_PI / 180;
        AccuracyDialog dialog(cube_, syntheticLibrary(), registry_, kSam, threshold, info_);
        dialog.setDialogsEnabled(false);
        dialog.truthPathEdit()->setText(truthPath_);
        dialog.sweepFromSpin()->setValue(0.0);
        dialog.sweepToSpin()->setValue(20.0);
        dialog.sweepStepSpin()->setValue(5.0);
        QVERIFY(evaluateAndWait(dialog));
        const QString path = dir_.filePath("figures.csv");
        QVERIFY(dialog.exportCsv(path));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QStringList sections = QString::fromUtf8(file.readAll()).split("\n\n");
        QCOMPARE(sections.size(), 3);
        const ConfusionMatrix expected = expectedMatrix(*registry_, *cube_, syntheticLibrary(),
                                                        readLabelRaster(truthPath_.toStdString()), threshold);
        const QStringList summary = sections[0].split('\n');
        QCOMPARE(summary[0], QStringLiteral("metric,value"));
        QVERIFY(summary.contains("overall_accuracy," +
                                 QString::fromStdString(csvNumber(expected.overallAccuracy()))));
        QVERIFY(summary.contains("kappa," + QString::fromStdString(csvNumber(expected.kappa()))));
        QVERIFY(summary.contains("classifier,classifiers.sam"));
        QCOMPARE(sections[1] + "\n", QString::fromStdString(confusionReportCsv(expected)));
        const QStringList sweep = sections[2].trimmed().split('\n');
        QCOMPARE(sweep[0], QStringLiteral("threshold,overall_accuracy,kappa,unknown_fraction"));
        QCOMPARE(sweep.size(), 1 + 5);  // 0, 5, 10, 15, 20 deg
        // The sweep as core computes it from one classification without rejection.
        const LabelRaster truth = readLabelRaster(truthPath_.toStdString());
        ClassificationResult all = registry_->createClassifier(kSam)->classify(
            *cube_, referencesForCube(syntheticLibrary(), *cube_), ClassifierSettings{});
        all.labels = toTruthNumbering(all.labels, matchClasses(syntheticLibrary(), truth));
        const std::vector<SweepRow> rows = thresholdSweep(
            all, truth.labels, sweepThresholds(0.0, info_.fromDisplay(20.0), info_.fromDisplay(5.0)));
        QCOMPARE(sections[2], QString::fromStdString(thresholdSweepCsv(rows)));

        QVERIFY(!dialog.exportCsv(dir_.filePath("no/such/folder/figures.csv")));
        QVERIFY(dialog.messageLabel()->text().contains("Cannot write"));
    }

    void cancelAndCloseNeverWait() {
        AccuracyDialog* dialog = new AccuracyDialog(cube_, syntheticLibrary(), registry_, kSam, 0.2, info_);
        dialog->setDialogsEnabled(false);
        dialog->truthPathEdit()->setText(truthPath_);
        QTest::mouseClick(dialog->evaluateButton(), Qt::LeftButton);
        QVERIFY(dialog->isBusy());
        QVERIFY(dialog->cancelButton()->isEnabled());
        QTest::mouseClick(dialog->cancelButton(), Qt::LeftButton);
        QVERIFY(!dialog->isBusy());
        QVERIFY(dialog->evaluateButton()->isEnabled());
        QTest::mouseClick(dialog->evaluateButton(), Qt::LeftButton);
        QElapsedTimer timer;
        timer.start();
        delete dialog;  // while the run is in flight
        // Generous, so a loaded or sanitizer machine does not flake: the bound catches a destructor that
        // blocks on the run (a join that hangs, or a wait with a timeout such as kTimeoutMs), while a
        // destructor that only cancels and lets go returns in well under a millisecond. On this small scene
        // the run itself lasts milliseconds, so a brief join would pass: the bound is a guard against
        // blocking, not a proof that nothing was waited for.
        QVERIFY2(timer.elapsed() < 2000, qPrintable(QString("delete took %1 ms").arg(timer.elapsed())));
        QThreadPool::globalInstance()->waitForDone(kTimeoutMs);  // the orphaned runs end on their own
    }

    // Map mode: the demo flight processed in the workstation, its map-level truth.tif given to the Frame tab
    // (which switches to the Map tab), then the map assessed there; figures as core's evaluateMap and as
    // `spectramap-cli evaluate-map` prints them.
    void assessesTheProcessedFlightMap() {
        QTemporaryDir demo;
        QVERIFY(demo.isValid());
        QProcess cli;
        cli.start(SPECTRAMAP_CLI, {"demo-data", "--out", demo.path(), "--frames", "4", "--size", "96x96"});
        QVERIFY(cli.waitForFinished(180000) && cli.exitCode() == 0);
        const QString truthPath = QDir(demo.path()).filePath("truth.tif");

        MainWindow window(nullptr, registry_);
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(demo.path()), qPrintable(window.lastError()));
        QVERIFY(window.openAccuracyAssessment(true) == nullptr);  // no map yet
        QVERIFY(window.lastError().contains("Process a flight first"));
        QSignalSpy processed(&window, &MainWindow::processingFinished);
        QVERIFY2(window.processFlight(), qPrintable(window.lastError()));
        QVERIFY(processed.wait(kTimeoutMs));
        const auto result = window.processResult();
        QVERIFY(result && result->map.footprints().size() == 4);

        AccuracyDialog* dialog = window.openAccuracyAssessment(false);
        QVERIFY(dialog);
        dialog->resize(1100, 760);
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        MapAccuracyPanel* panel = dialog->mapPanel();
        QVERIFY2(panel->mapLabel()->text().contains("4 frame"), qPrintable(panel->mapLabel()->text()));
        QVERIFY(panel->mapLabel()->text().contains("UTM zone 14N"));
        dialog->truthPathEdit()->setText(truthPath);
        QVERIFY(!evaluateAndWait(*dialog));
        QVERIFY2(dialog->lastError().contains("map-level truth"), qPrintable(dialog->lastError()));
        QVERIFY(!dialog->lastError().contains("must be the same size"));
        QCOMPARE(dialog->tabs()->currentWidget(), panel);
        QCOMPARE(panel->truthPathEdit()->text(), truthPath);
        QVERIFY(panel->messageLabel()->text().contains("map-level truth"));

        QSignalSpy finished(panel, &MapAccuracyPanel::evaluationFinished);
        QTest::mouseClick(panel->evaluateButton(), Qt::LeftButton);
        QVERIFY(panel->isBusy());
        QVERIFY(finished.wait(kTimeoutMs));
        QVERIFY2(finished.first().first().toBool(), qPrintable(panel->lastError()));

        const MapEvaluation expected = evaluateMap(result->map, readLabelRaster(truthPath.toStdString()));
        QVERIFY(expected.accuracy > 0.8);
        QCOMPARE(panel->accuracyLabel()->text(), QString::number(expected.accuracy, 'f', 3));
        QCOMPARE(panel->areaLabel()->text(), QString::number(expected.evaluatedAreaM2, 'f', 1));
        QCOMPARE(panel->edgeMeanLabel()->text(), QString::number(expected.edgeErrorMeanM, 'f', 2));
        QCOMPARE(panel->edgeP90Label()->text(), QString::number(expected.edgeErrorP90M, 'f', 2));
        QTableWidget* table = panel->perClassTable();
        QCOMPARE(table->rowCount(), static_cast<int>(expected.classes.size()));
        for (int r = 0; r < table->rowCount(); ++r) {
            QCOMPARE(table->item(r, 0)->text(), QString::fromStdString(expected.classes[r].name));
            QCOMPARE(table->item(r, 1)->text(), QString::number(expected.classes[r].iou, 'f', 3));
            QCOMPARE(table->item(r, 2)->text(), QString::number(expected.classes[r].truthAreaM2, 'f', 1));
            QCOMPARE(table->item(r, 3)->text(), QString::number(expected.classes[r].mapAreaM2, 'f', 1));
        }

        // As the CLI prints it for the exported map.
        QTemporaryDir out;
        const QString gpkg = out.filePath("map.gpkg");
        QVERIFY(window.exportMap({MapExportFormat::GeoPackage, gpkg, {}}));
        cli.start(SPECTRAMAP_CLI, {"evaluate-map", "--map", gpkg, "--truth", truthPath});
        QVERIFY(cli.waitForFinished(180000) && cli.exitCode() == 0);
        const QString printed = QString::fromUtf8(cli.readAllStandardOutput());
        const QRegularExpressionMatch accuracy =
            QRegularExpression(R"(accuracy ([0-9.]+) over ([0-9.]+) m\^2)").match(printed);
        QVERIFY2(accuracy.hasMatch(), qPrintable(printed));
        QCOMPARE(panel->accuracyLabel()->text(), accuracy.captured(1));
        QCOMPARE(panel->areaLabel()->text(), accuracy.captured(2));

        // CSV through QSaveFile, and a clear error for a folder that is not there.
        const QString csv = out.filePath("map_accuracy.csv");
        QVERIFY(panel->exportCsv(csv));
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QStringList sections = QString::fromUtf8(file.readAll()).split("\n\n");
        const QStringList core = QString::fromStdString(mapEvaluationCsv(expected)).split("\n\n");
        QCOMPARE(sections.size(), 2);
        QVERIFY(sections[0].startsWith(core[0]));  // the figures, then what was compared
        QVERIFY(sections[0].contains("class_matching,by name"));
        QCOMPARE(sections[1], core[1]);  // one row per class
        QVERIFY(!panel->exportCsv(out.filePath("no/such/folder/map.csv")));
        QVERIFY(panel->messageLabel()->text().contains("Cannot write"));
        panel->evaluate();  // the figures again, for the screenshot
        QVERIFY(finished.wait(kTimeoutMs));

        QTest::qWait(100);
        saveScreenshot(*dialog, "accuracy_dialog_map.png");
        dialog->close();
    }

    // Real scenes with their ground truth (../shared/data): class-mean references reproduce the reference
    // figures of the data README, and the Salinas-A dialog is the screenshot.
    void realScenesReproduceTheReferenceFigures_data() {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<double>("overallAccuracy");
        QTest::addColumn<double>("kappa");
        QTest::newRow("samson") << "samson/samson" << 0.999 << 0.999;
        QTest::newRow("salinas_a") << "salinas_a/salinas_a" << 0.769 << 0.716;
    }
    void realScenesReproduceTheReferenceFigures() {
        QFETCH(QString, scene);
        QFETCH(double, overallAccuracy);
        QFETCH(double, kappa);
        const QString base = QString(SPECTRAMAP_SHARED_DATA_DIR) + "/" + scene;
        if (!QFile::exists(base + ".hdr")) QSKIP("shared data not found");
        auto cube = std::make_shared<const Cube>(readCube((base + ".hdr").toStdString()));
        AccuracyDialog dialog(cube, SpectralLibrary{}, registry_, kSam, info_.max, info_);
        dialog.setDialogsEnabled(false);
        dialog.resize(1280, 900);
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        dialog.truthPathEdit()->setText(base + "_gt.hdr");
        dialog.sweepFromSpin()->setValue(0.0);
        dialog.sweepToSpin()->setValue(20.0);
        dialog.sweepStepSpin()->setValue(0.5);
        QVERIFY(evaluateAndWait(dialog));
        QVERIFY(std::abs(dialog.overallAccuracyLabel()->text().toDouble() - overallAccuracy) <= 0.0015);
        QVERIFY(std::abs(dialog.kappaLabel()->text().toDouble() - kappa) <= 0.0015);
        QCOMPARE(dialog.sweepPlot()->overallAccuracySeries()->count(), 41);
        if (scene.startsWith("salinas")) {
            QCOMPARE(dialog.heatMap()->rowCount(), 6);
            dialog.chooseDisplayThreshold(4.0);  // a threshold that leaves some pixels unknown
            QVERIFY(dialog.outcome()->matrixAt(dialog.figuresThreshold()).unknown() > 0);
            QTest::qWait(100);
            saveScreenshot(dialog, "accuracy_dialog_salinas_a.png");
        }
    }

  private:
    QTemporaryDir dir_;
    std::shared_ptr<PluginRegistry> registry_;
    ThresholdInfo info_;
    std::shared_ptr<const Cube> cube_;
    QString truthPath_;
};

QTEST_MAIN(AccuracyDialogTest)
#include "test_accuracydialog.moc"
