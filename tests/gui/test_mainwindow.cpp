// The main window driven as a person would: open files, click a pixel, read the plot; errors as messages.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QListWidget>
#include <QMenuBar>
#include <QProcess>
#include <QSettings>
#include <QSlider>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "classificationpanel.h"
#include "classify/libraryreferences.h"
#include "guitestsupport.h"
#include "imageview.h"
#include "labeloverlay.h"
#include "mainwindow.h"
#include "pipeline/flightprocessor.h"
#include "plugin/pluginregistry.h"
#include "pluginsdialog.h"
#include "spectrumplot.h"

using spectramap::gui::MainWindow;
using spectramap::gui::NewClassInfo;

namespace {
constexpr int kClassifyTimeoutMs = 30000;

QStringList legendTexts(const MainWindow& window) {
    QStringList texts;
    QListWidget* legend = window.classificationPanel()->legendList();
    for (int i = 0; i < legend->count(); ++i) texts << legend->item(i)->text();
    return texts;
}

// Threshold 0 accepts only scores of exactly 0: every pixel is unknown except the demo library's own picked
// pixels (a pixel matches its own spectrum at angle 0).
bool allUnknownButExactMatches(const MainWindow& window) {
    const auto* outcome = window.classification();
    if (!outcome || outcome->result.labels.empty()) return false;
    std::size_t known = 0;
    for (std::size_t i = 0; i < outcome->result.labels.size(); ++i) {
        if (outcome->result.labels[i] == 0) continue;
        if (!(outcome->result.bestScore[i] <= 0.0f)) return false;
        ++known;
    }
    return known <= window.library().size();
}
}  // namespace

class MainWindowTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        spectramap::test::useTestSettings("SpectramapTest");
        QVERIFY(demoDir_.isValid());
        QProcess cli;
        cli.start(SPECTRAMAP_CLI,
                  {"demo-data", "--out", demoDir_.path(), "--frames", "2", "--size", "64x64"});
        QVERIFY(cli.waitForFinished(120000));
        QCOMPARE(cli.exitCode(), 0);
    }

    void hasTheWorkstationMenus() {
        MainWindow window;
        QStringList titles;
        for (QAction* action : window.menuBar()->actions()) titles << action->text();
        QCOMPARE(titles, (QStringList{"&File", "&Edit", "&Library", "&Map", "&View", "&Tools", "&Help"}));
    }

    void opensACubeAndPlotsAClickedPixel() {
        const QString cube = QString(SPECTRAMAP_SHARED_DATA_DIR) + "/samson/samson.img";
        if (!QFile::exists(cube)) QSKIP("shared data not found");
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openCube(cube));
        QCOMPARE(window.imageView()->image().size(), QSize(95, 95));
        QCOMPARE(window.spectrumPlot()->curveCount(), 0);
        // Click the centre of the view: the pixel's spectrum appears in the plot.
        auto* viewport = window.imageView()->viewport();
        QTest::mouseClick(viewport, Qt::LeftButton, Qt::NoModifier, viewport->rect().center());
        QCOMPARE(window.spectrumPlot()->curveCount(), 1);
        QVERIFY(window.recentFiles().contains(QFileInfo(cube).absoluteFilePath()));
    }

    void opensTheDemoFlightWithFramesAndLibrary() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        QCOMPARE(window.frameList()->count(), 2);
        QCOMPARE(window.imageView()->image().size(), QSize(64, 64));
        QVERIFY(window.libraryList()->count() >= 3);
        window.frameList()->setCurrentRow(1);
        QVERIFY(window.currentCube() != nullptr);
    }

    void classifiesTheDemoFrameLikeTheCoreClassifier() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        auto* panel = window.classificationPanel();
        QVERIFY(panel->classifierCombo()->count() >= 1);
        QCOMPARE(panel->classifierId(), std::string("classifiers.sam"));
        QVERIFY(panel->thresholdSpinBox()->suffix().contains("deg"));
        QTRY_VERIFY_WITH_TIMEOUT(window.classification() != nullptr, kClassifyTimeoutMs);
        QCOMPARE(window.imageView()->overlay().size(), QSize(64, 64));

        // The same classification straight from the core, on the same cube and library.
        const spectramap::Cube& cube = *window.currentCube();
        spectramap::ClassifierSettings settings;
        settings.threshold = panel->threshold();
        const auto expected =
            window.pluginRegistry()
                .createClassifier(panel->classifierId())
                ->classify(cube, spectramap::referencesForCube(window.library(), cube), settings);
        const auto& labels = window.classification()->result.labels;
        QCOMPARE(labels.size(), expected.labels.size());
        QVERIFY(labels == expected.labels);
        QVERIFY(std::any_of(labels.begin(), labels.end(), [](std::uint16_t l) { return l != 0; }));

        // The overlay shows each label in its class colour, unknown in black.
        const auto colours = spectramap::gui::LabelOverlay::classColours(window.library());
        const QImage& overlay = window.imageView()->overlay();
        for (int y = 0; y < 64; y += 7)
            for (int x = 0; x < 64; x += 5) {
                const int label = labels[static_cast<std::size_t>(y) * 64 + x];
                const QColor want = label == 0 ? QColor(Qt::black) : colours.at(label);
                QCOMPARE(overlay.pixelColor(x, y), want);
            }
        // Legend: unknown, then every class.
        QCOMPARE(panel->legendList()->count(), static_cast<int>(window.library().size()) + 1);
        QVERIFY(legendTexts(window).front().startsWith("Unknown"));
        // Edge image toggle.
        QVERIFY(!window.imageView()->edgesVisible());
        panel->edgesCheckBox()->setChecked(true);
        QVERIFY(window.imageView()->edgesVisible());
        panel->opacitySlider()->setValue(80);
        QCOMPARE(window.imageView()->overlayOpacity(), 0.8);

        // Class means in the plot: the mean of the pixels that got each label.
        auto* plot = window.spectrumPlot();
        const int before = plot->curveCount();
        plot->setClassMeansVisible(true);
        QVERIFY(plot->curveCount() > before);
        const auto& outcome = *window.classification();
        const int grassId = window.library().findByName("grass")->id;
        double sum = 0;
        std::size_t count = 0;
        for (std::size_t i = 0; i < labels.size(); ++i)
            if (labels[i] == grassId) {
                sum += cube.sample(static_cast<int>(i % 64), static_cast<int>(i / 64), 10);
                ++count;
            }
        QVERIFY(count > 0);
        QCOMPARE(outcome.classPixelCounts.at(grassId), count);
        QVERIFY(std::abs(outcome.classMeans.at(grassId)[10] - sum / count) < 1e-9);
        QVERIFY(plot->curveNames().filter(QRegularExpression("^Mean grass")).size() == 1);
        plot->setClassMeansVisible(false);
        QCOMPARE(plot->curveCount(), before);

        // Another classifier from the plugins: its own unit and default, and the labels follow.
        QVERIFY(panel->selectClassifier("classifiers.scm"));
        const auto& scmInfo = window.pluginRegistry().classifierThreshold("classifiers.scm");
        QCOMPARE(panel->threshold(), scmInfo.fromDisplay(panel->displayThreshold()));
        QVERIFY(std::abs(panel->threshold() - scmInfo.defaultValue) < 1e-3);
        settings.threshold = panel->threshold();
        const auto scm =
            window.pluginRegistry()
                .createClassifier("classifiers.scm")
                ->classify(cube, spectramap::referencesForCube(window.library(), cube), settings);
        QTRY_VERIFY_WITH_TIMEOUT(window.classification()->result.labels == scm.labels, kClassifyTimeoutMs);

        // Another frame: the classification reruns on it.
        window.frameList()->setCurrentRow(1);
        QTRY_VERIFY_WITH_TIMEOUT(
            window.classification() && window.classification()->cube == window.currentCubeShared(),
            kClassifyTimeoutMs);
    }

    // One pipeline: the shown frame's labels and regions are what a flight run maps for that frame, area
    // filter and all.
    void showsTheFrameAsTheFlightRunMapsIt() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        auto* panel = window.classificationPanel();
        panel->minAreaSpinBox()->setValue(3.0);  // large enough to absorb regions of the demo frame
        const spectramap::Cube* firstCube = window.currentCube();
        QVERIFY(firstCube != nullptr);
        QTRY_VERIFY_WITH_TIMEOUT(
            window.classification() && window.classification()->polygons.regionsAbsorbed > 0,
            kClassifyTimeoutMs);
        const auto shown = *window.classification();

        const spectramap::PipelineOptions options = panel->settings().pipeline;
        QCOMPARE(options.segment.minAreaM2, 3.0);
        spectramap::RunFeedback feedback;
        std::vector<std::uint16_t> mappedLabels;
        int mappedRegions = -1;
        feedback.setFrameDoneCallback([&](const spectramap::FrameDoneEvent& e) {
            if (e.index != 0 || !e.labels) return;
            mappedLabels = *e.labels;
            mappedRegions = e.outcome.regions;
        });
        const spectramap::ProcessResult result = spectramap::processFlight(
            *window.flight(), window.library(), window.pluginRegistry(), options, &feedback);
        QCOMPARE(result.failedFrames(), 0);
        QCOMPARE(mappedRegions, shown.polygons.regions);
        QVERIFY2(mappedLabels == shown.result.labels,
                 "the shown labels are the mapped frame's, after the area filter");
    }

    void thresholdZeroLeavesEveryPixelUnknown() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(window.classification() != nullptr, kClassifyTimeoutMs);
        QVERIFY(!allUnknownButExactMatches(window));
        window.classificationPanel()->setDisplayThreshold(0.0);
        QCOMPARE(window.classificationPanel()->threshold(), 0.0);
        // Nothing ran on the GUI thread: the old result stays until the debounced worker run reports.
        QVERIFY(!allUnknownButExactMatches(window));
        QTRY_VERIFY_WITH_TIMEOUT(allUnknownButExactMatches(window), kClassifyTimeoutMs);
        QVERIFY(legendTexts(window).front().contains("(9"));
        // Rapid changes (slider drags) end in the result for the last value only.
        auto* slider = window.classificationPanel()->thresholdSlider();
        slider->setValue(300);
        QTRY_VERIFY_WITH_TIMEOUT(!allUnknownButExactMatches(window), kClassifyTimeoutMs);
        for (int v = 0; v <= 300; v += 30) slider->setValue(v);
        slider->setValue(0);
        QTRY_VERIFY_WITH_TIMEOUT(allUnknownButExactMatches(window), kClassifyTimeoutMs);
    }

    void addsAClassFromAPickedPixel() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(window.classification() != nullptr, kClassifyTimeoutMs);
        const std::size_t before = window.library().size();
        QVERIFY(!window.addClassFromPickedPixel());  // nothing picked yet

        auto* viewport = window.imageView()->viewport();
        QTest::mouseClick(viewport, Qt::LeftButton, Qt::NoModifier, viewport->rect().center());
        QVERIFY(window.pickedPixel().has_value());
        const QPoint pixel = *window.pickedPixel();
        NewClassInfo asked;
        window.setClassPrompt([&](const NewClassInfo& suggestion) -> std::optional<NewClassInfo> {
            asked = suggestion;
            return NewClassInfo{"tarp", QColor(255, 0, 255), "landscape/artificial/tarp"};
        });
        QVERIFY2(window.addClassFromPickedPixel(), qPrintable(window.lastError()));
        QVERIFY(!asked.name.isEmpty());
        QCOMPARE(window.library().size(), before + 1);
        QVERIFY(window.isLibraryModified());
        const spectramap::SpectralClass* tarp = window.library().findByName("tarp");
        QVERIFY(tarp != nullptr);
        QCOMPARE(tarp->instanceLabel, std::string("landscape/artificial/tarp"));
        QCOMPARE(tarp->spectra.size(), std::size_t(1));
        QCOMPARE(tarp->spectra.front().provenance.x, pixel.x());
        QCOMPARE(tarp->spectra.front().provenance.frame, 0);
        QVERIFY2(legendTexts(window).filter(QRegularExpression("^tarp ")).size() == 1,
                 qPrintable(legendTexts(window).join("|")));
        // The classification reruns: the picked pixel now is a tarp (its own spectrum, angle 0).
        const int tarpId = tarp->id;
        QTRY_VERIFY_WITH_TIMEOUT(
            window.classification() &&
                window.classification()->result.labels[pixel.y() * 64 + pixel.x()] == tarpId,
            kClassifyTimeoutMs);
        // A duplicate name is refused with a message.
        QVERIFY(!window.addClassFromPickedPixel());
        QVERIFY(window.lastError().contains("tarp"));
        QCOMPARE(window.library().size(), before + 1);
        // A 3 x 3 window: the class holds the mean of the nine pixels, and the next prompt offers it again.
        window.setClassPrompt([&](const NewClassInfo& suggestion) -> std::optional<NewClassInfo> {
            asked = suggestion;
            return NewClassInfo{"tarp mean", QColor(200, 0, 200), "landscape/artificial/tarp", 3};
        });
        QVERIFY2(window.addClassFromPickedPixel(), qPrintable(window.lastError()));
        QCOMPARE(asked.windowPx, 1);
        const spectramap::SpectralClass* mean = window.library().findByName("tarp mean");
        QVERIFY(mean != nullptr);
        const spectramap::Cube& cube = *window.currentCube();
        for (int b = 0; b < cube.bands(); ++b) {
            double sum = 0;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) sum += cube.sample(pixel.x() + dx, pixel.y() + dy, b);
            QCOMPARE(mean->spectra.front().values[b], sum / 9);
        }
        window.setClassPrompt([&](const NewClassInfo& suggestion) -> std::optional<NewClassInfo> {
            asked = suggestion;
            return std::nullopt;
        });
        QVERIFY(!window.addClassFromPickedPixel());
        QCOMPARE(asked.windowPx, 3);
        // Canceling the prompt adds nothing.
        window.setClassPrompt([](const NewClassInfo&) { return std::optional<NewClassInfo>(); });
        QVERIFY(!window.addClassFromPickedPixel());

        // With dialogs disabled, closing does not ask about the unsaved library (a person gets
        // Save/Discard/Cancel).
        QVERIFY(window.close());
        // Save and read back.
        QTemporaryDir dir;
        const QString path = dir.filePath("edited.json");
        QVERIFY(window.saveLibrary(path));
        QVERIFY(!window.isLibraryModified());
        MainWindow other;
        other.setDialogsEnabled(false);
        QVERIFY(other.openLibrary(path));
        QVERIFY(other.library() == window.library());
    }

    void plotsPinnedSpectraAndExportsThem() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        auto* plot = window.spectrumPlot();
        const int references = static_cast<int>(window.library().size());
        QCOMPARE(plot->curveCount(), references);
        QVERIFY(!plot->pinPixel());  // nothing picked
        window.pickPixel(10, 12);
        QVERIFY(plot->pinPixel());
        window.pickPixel(40, 50);
        QCOMPARE(plot->curveCount(), references + 2);
        QVERIFY(plot->curveNames().contains("Pixel x=40 y=50"));
        QVERIFY(plot->curveNames().filter("Pin 1").size() == 1);
        // Distinct pens: the pick solid black, the pin with a marker and a colour no reference has.
        const auto curves = plot->shownCurves();
        QCOMPARE(curves.front().style, Qt::SolidLine);
        const auto pin = std::find_if(curves.begin(), curves.end(), [](const auto& c) { return c.pin > 0; });
        QVERIFY(pin != curves.end());
        QVERIFY(std::none_of(curves.begin(), curves.end(), [&pin](const auto& c) {
            return c.kind == spectramap::gui::SpectrumPlot::CurveKind::Reference && c.colour == pin->colour;
        }));

        QTemporaryDir dir;
        const QString csv = dir.filePath("spectra.csv");
        QString error;
        QVERIFY2(plot->exportCsv(csv, &error), qPrintable(error));
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
        const QStringList lines = QString::fromUtf8(file.readAll()).split('\n', Qt::SkipEmptyParts);
        const QStringList header = lines.front().split(',');
        QCOMPARE(header.front(), QString("wavelength_nm"));
        QCOMPARE(header.size(), references + 3);
        QCOMPARE(header.at(1), QString("Pixel x=40 y=50"));
        const spectramap::Cube& cube = *window.currentCube();
        QCOMPARE(lines.size() - 1, cube.bands());
        const QStringList firstRow = lines.at(1).split(',');
        QCOMPARE(firstRow.size(), header.size());
        QCOMPARE(firstRow.at(0).toDouble(), cube.metadata().wavelengthsNm.front());
        QCOMPARE(firstRow.at(1).toDouble(), cube.sample(40, 50, 0));
        QCOMPARE(firstRow.at(2 + references).toDouble(), cube.sample(10, 12, 0));

        // Hiding the references drops their columns.
        plot->setReferencesVisible(false);
        QCOMPARE(plot->curveCount(), 2);
        const QString png = dir.filePath("plot.png");
        QVERIFY(plot->exportPng(png));
        QVERIFY(!QImage(png).isNull());
        plot->clearPinned();
        QCOMPARE(plot->curveCount(), 1);
    }

    void listsThePluginRecords() {
        MainWindow window;
        spectramap::gui::PluginsDialog dialog(window.pluginRegistry());
        const auto& records = window.pluginRegistry().records();
        QVERIFY(!records.empty());
        QCOMPARE(dialog.table()->rowCount(), static_cast<int>(records.size()));
        QStringList ids;
        for (int row = 0; row < dialog.table()->rowCount(); ++row)
            ids << dialog.table()->item(row, 0)->text();
        QVERIFY(ids.contains("classifiers.sam"));
        QCOMPARE(dialog.table()->item(ids.indexOf("classifiers.sam"), 3)->text(), QString("loaded"));
    }

    // Not a check of pixels: writes PNGs of the populated window to the build folder for a person to look at.
    void writesScreenshots() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(window.classification() != nullptr, kClassifyTimeoutMs);
        window.pickPixel(20, 20);
        window.spectrumPlot()->pinPixel();
        window.pickPixel(45, 40);
        QTest::qWait(100);
        const QDir out(SPECTRAMAP_GUI_SCREENSHOT_DIR);
        QVERIFY(window.grab().save(out.filePath("gui_main_classified.png")));
        window.classificationPanel()->edgesCheckBox()->setChecked(true);
        window.classificationPanel()->opacitySlider()->setValue(100);
        QTest::qWait(50);
        QVERIFY(window.grab().save(out.filePath("gui_main_edges.png")));
        window.spectrumPlot()->setReferencesVisible(false);
        window.spectrumPlot()->setClassMeansVisible(true);
        QTest::qWait(100);  // the chart lays its legend out on the next event loop pass
        QVERIFY(window.spectrumPlot()->grab().save(out.filePath("gui_plot_class_means.png")));
        // The panel's Polygons page: majority filter, minimum area, approximation.
        auto* panel = window.classificationPanel();
        auto* tabs = panel->findChild<QTabWidget*>();
        QVERIFY(tabs);
        tabs->setCurrentIndex(tabs->count() - 1);
        panel->majoritySpinBox()->setValue(5);
        QTest::qWait(50);
        QVERIFY(panel->grab().save(out.filePath("gui_panel_polygons.png")));
        spectramap::gui::PluginsDialog dialog(window.pluginRegistry());
        dialog.show();
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        QVERIFY(dialog.grab().save(out.filePath("gui_about_plugins.png")));
    }

    void badFilesGiveAMessageNotACrash() {
        QTemporaryDir dir;
        QFile junk(dir.filePath("junk.img"));
        QVERIFY(junk.open(QIODevice::WriteOnly));
        junk.write("not a cube");
        junk.close();
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY(!window.openCube(junk.fileName()));
        QVERIFY(window.lastError().contains("junk.img"));
        QVERIFY(!window.openLibrary(dir.filePath("missing.json")));
        QVERIFY(window.lastError().contains("missing.json"));
        QVERIFY(!window.openFlight(dir.path()));
        QVERIFY(!window.lastError().isEmpty());
        QVERIFY(window.currentCube() == nullptr);
    }

  private:
    QTemporaryDir demoDir_;
};

QTEST_MAIN(MainWindowTest)
#include "test_mainwindow.moc"
