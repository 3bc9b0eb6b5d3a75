// The Calibration dialog driven as a field team would: a raw flight (digital numbers with a sensor response
// per band, a dark level and exposures that change), a dark and a white-reference cube, two panels on the
// first frame. Set the files or draw the panels, Compute, Apply: the flight file on disk has the calibration,
// the shown frame is classified calibrated (as the original reflectance-proportional frames were), the
// spectral plot shows the pixel raw and calibrated, the session remembers the inputs, and bad inputs are
// errors in the dialog.
#include <QAction>
#include <QChart>
#include <QChartView>
#include <QDoubleSpinBox>
#include <QFile>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRadioButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "accuracydialog.h"
#include "calibrationdialog.h"
#include "calibrationplot.h"
#include "cube/cubereader.h"
#include "cube/cubewriter.h"
#include "demo/demoflight.h"
#include "guitestsupport.h"
#include "imageview.h"
#include "mainwindow.h"
#include "paneltable.h"
#include "spectral/libraryjson.h"
#include "spectrumplot.h"
#include "workspace.h"

using spectramap::Cube;
using spectramap::SampleType;
using spectramap::gui::CalibrationDialog;
using spectramap::gui::MainWindow;
using spectramap::gui::PanelTable;
namespace fs = std::filesystem;

namespace {
constexpr int kTimeoutMs = 60000;
constexpr int kSizePx = 96;
constexpr int kBands = 32;
constexpr double kReferenceMs = 10.0;
// What the panels on frame 0 are, in the demo's DN (reflectance x ~255), and their reflectance.
constexpr double kWhiteDn = 230.0, kWhiteReflectance = 0.9;
constexpr double kGreyDn = kWhiteDn / 3.0, kGreyReflectance = 0.3;
constexpr double kBlackDn = kWhiteDn / 18.0, kBlackReflectance = 0.05;
const QRect kWhitePanel(8, 8, 12, 12);
const QRect kGreyPanel(30, 8, 12, 12);
const QRect kBlackPanel(52, 8, 12, 12);
constexpr int kSaturatedPixels = 3;  // in the white panel, left out by the calibration

// The sensor: raw = DN x response_b x (t / tRef) + dark_b, as 16-bit counts.
double responseOf(int band) {
    return 2.0 + 0.1 * band;
}
double darkOf(int band) {
    return 60.0 + 2.0 * band;
}
double rawOf(double dn, int band, double integrationMs) {
    return dn * responseOf(band) * integrationMs / kReferenceMs + darkOf(band);
}

Cube rawCube(const Cube& frame, double integrationMs) {
    Cube raw(frame.height(), frame.width(), frame.bands(), SampleType::UInt16);
    raw.metadata() = frame.metadata();
    for (int y = 0; y < frame.height(); ++y)
        for (int x = 0; x < frame.width(); ++x)
            for (int b = 0; b < frame.bands(); ++b)
                raw.setSample(x, y, b, rawOf(frame.sample(x, y, b), b, integrationMs));
    return raw;
}

Cube flatCube(const Cube& like, int sizePx, double dn, bool dark) {
    Cube cube(sizePx, sizePx, like.bands(), SampleType::UInt16);
    cube.metadata().wavelengthsNm = like.metadata().wavelengthsNm;
    cube.metadata().fwhmNm = like.metadata().fwhmNm;
    for (int y = 0; y < sizePx; ++y)
        for (int x = 0; x < sizePx; ++x)
            for (int b = 0; b < like.bands(); ++b)
                cube.setSample(x, y, b, dark ? darkOf(b) : rawOf(dn, b, kReferenceMs));
    return cube;
}

void paintPanel(Cube& raw, const QRect& rect, double dn) {
    for (int y = rect.top(); y <= rect.bottom(); ++y)
        for (int x = rect.left(); x <= rect.right(); ++x)
            for (int b = 0; b < raw.bands(); ++b) raw.setSample(x, y, b, rawOf(dn, b, kReferenceMs));
}

// The share of pixels with the same label, outside the panels (which the original frames do not have).
double agreement(const std::vector<std::uint16_t>& a, const std::vector<std::uint16_t>& b,
                 bool panels = false) {
    if (a.size() != b.size() || a.empty()) return 0.0;
    std::size_t same = 0, counted = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const QPoint p(static_cast<int>(i % kSizePx), static_cast<int>(i / kSizePx));
        if (panels && (kWhitePanel.contains(p) || kGreyPanel.contains(p) || kBlackPanel.contains(p)))
            continue;
        same += a[i] == b[i];
        ++counted;
    }
    return static_cast<double>(same) / static_cast<double>(counted);
}

// The labels of the shown frame once its classification is current: of the frame shown, classified with the
// flight's calibration when it has one (a run started before Apply may report after it).
std::vector<std::uint16_t> labelsOf(MainWindow& window) {
    [&] {
        QTRY_VERIFY_WITH_TIMEOUT(
            window.classification() != nullptr && window.classification()->cube == window.currentCubeShared() &&
                window.classification()->calibration.has_value() ==
                    (window.flight() && window.flight()->radiometry.calibration.has_value()),
            kTimeoutMs);
    }();
    return window.classification() ? window.classification()->result.labels : std::vector<std::uint16_t>{};
}

QPoint viewPointOf(spectramap::gui::ImageView* view, QPoint pixel) {
    return view->mapFromScene(QPointF(pixel.x() + 0.5, pixel.y() + 0.5));
}

// Drags a rectangle over these pixels on the frame view, as a person draws a panel.
void dragRectangle(spectramap::gui::ImageView* view, const QRect& pixels) {
    QTest::mousePress(view->viewport(), Qt::LeftButton, {}, viewPointOf(view, pixels.topLeft()));
    QTest::mouseMove(view->viewport(), viewPointOf(view, pixels.center()));
    QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, viewPointOf(view, pixels.bottomRight()));
}

// What the field team noted down for the three panels drawn in this order.
void nameThePanels(PanelTable& table) {
    const char* names[] = {"white", "grey", "black"};
    const double reflectances[] = {kWhiteReflectance, kGreyReflectance, kBlackReflectance};
    for (int row = 0; row < 3; ++row) {
        table.item(row, PanelTable::Name)->setText(names[row]);
        table.item(row, PanelTable::Reflectance)->setText(QString::number(reflectances[row]));
    }
}

QStringList messagesOf(const CalibrationDialog& dialog) {
    QStringList texts;
    for (int i = 0; i < dialog.messageList()->count(); ++i) texts << dialog.messageList()->item(i)->text();
    return texts;
}
}  // namespace

class CalibrationTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        spectramap::test::useTestSettings("SpectramapCalibrationTest");
        QVERIFY(dir_.isValid());
        spectramap::DemoFlightOptions options;
        options.frames = 3;
        options.widthPx = options.heightPx = kSizePx;
        options.bands = kBands;
        const fs::path root = dir_.path().toStdString();
        spectramap::DemoFlightResult demo = spectramap::generateDemoFlight(options, root / "demo");
        // The raw flight: the demo's frames as a camera would count them, exposures 10, 20 and 10 ms; two
        // panels (and three saturated pixels) on frame 0.
        spectramap::Flight raw = demo.flight;
        fs::create_directories(root / "raw" / "frames");
        const double exposures[] = {10.0, 20.0, 10.0};
        for (std::size_t i = 0; i < raw.frames.size(); ++i) {
            spectramap::FlightFrame& frame = raw.frames[i];
            const Cube dn = spectramap::readCube(demo.flight.cubePath(frame));
            Cube counts = rawCube(dn, exposures[i]);
            if (i == 0) {
                paintPanel(counts, kWhitePanel, kWhiteDn);
                paintPanel(counts, kGreyPanel, kGreyDn);
                paintPanel(counts, kBlackPanel, kBlackDn);
                for (int k = 0; k < kSaturatedPixels; ++k)
                    counts.setSample(kWhitePanel.x() + k, kWhitePanel.y(), 5, 65535);
            }
            frame.cube = "frames/raw_" + std::to_string(frame.id) + ".img";
            frame.integrationMs = exposures[i];
            spectramap::writeCubeEnvi(counts, root / "raw" / frame.cube);
            if (i == 0)
                spectramap::writeCubeEnvi(flatCube(counts, 16, kWhiteDn, false), root / "raw" / "white.img");
            if (i == 0)
                spectramap::writeCubeEnvi(flatCube(counts, kSizePx, 0, true), root / "raw" / "dark.img");
        }
        // The library a field team brings: reflectance (the demo's picked DN spectra on the panels' scale).
        spectramap::SpectralLibrary reflectance;
        for (spectramap::SpectralClass cls : demo.library.classes()) {
            for (spectramap::ReferenceSpectrum& spectrum : cls.spectra) {
                for (double& v : spectrum.values) v *= kWhiteReflectance / kWhiteDn;
                spectrum.valueUnit = "reflectance";
            }
            reflectance.addClass(std::move(cls));
        }
        spectramap::saveLibraryJson(reflectance, root / "raw" / "library.json");
        raw.library = "library.json";
        raw.truth.clear();
        spectramap::saveFlight(raw, root / "raw" / "flight.json");
        rawFlight_ = QString::fromStdString((root / "raw" / "flight.json").string());
        demoFlight_ = QString::fromStdString(demo.flightFile.string());
        // The original frames' classification: what a calibration (proportional to them) must give back.
        MainWindow reference;
        reference.setDialogsEnabled(false);
        QVERIFY2(reference.openFlight(demoFlight_), qPrintable(reference.lastError()));
        referenceLabels_[0] = labelsOf(reference);
        reference.frameList()->setCurrentRow(1);
        referenceLabels_[1] = labelsOf(reference);
        QVERIFY(!referenceLabels_[0].empty() && !referenceLabels_[1].empty());
    }

    // The Cubert workflow: a dark cube and a white-reference cube recorded before the flight.
    void whiteCubeCalibrationIsAppliedSavedAndClassified() {
        const QString folder = freshCopy("white");
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(folder + "/flight.json"), qPrintable(window.lastError()));
        const std::vector<std::uint16_t> rawLabels = labelsOf(window);
        const double rawAgreement = agreement(rawLabels, referenceLabels_[0], true);

        window.findChild<QAction*>("calibrationAction")->trigger();
        CalibrationDialog* dialog = window.calibrationDialog();
        QVERIFY(dialog != nullptr && dialog->isVisible());
        QVERIFY(!dialog->applyButton()->isEnabled());
        dialog->darkEdit()->setText(folder + "/dark.img");
        dialog->whiteEdit()->setText(folder + "/white.img");
        dialog->whiteExposureSpin()->setValue(kReferenceMs);
        dialog->whiteReflectanceSpin()->setValue(kWhiteReflectance);
        QSignalSpy computed(dialog, &CalibrationDialog::computed);
        QTest::mouseClick(dialog->computeButton(), Qt::LeftButton);
        QVERIFY(computed.wait(kTimeoutMs));
        QVERIFY2(dialog->result().has_value(), qPrintable(messagesOf(*dialog).join('\n')));
        const spectramap::StoredCalibration& stored = dialog->result()->calibration;
        QCOMPARE(stored.method, spectramap::CalibrationMethod::WhiteReference);
        QCOMPARE(stored.calibration.bands(), kBands);
        for (int b = 0; b < kBands; ++b) {
            QVERIFY(std::abs(stored.calibration.darkDn[b] - darkOf(b)) < 0.6);
            const double expected = kWhiteReflectance / (kWhiteDn * responseOf(b));
            QVERIFY2(std::abs(stored.calibration.gain[b] - expected) < 0.002 * expected,
                     qPrintable(QString::number(b)));
        }
        QVERIFY(dialog->summaryLabel()->text().contains("White reference"));
        QVERIFY(dialog->plot()->seriesNames().contains("Gain"));
        QCOMPARE(dialog->plot()->axisTitles().front(), QString("Gain (reflectance per DN)"));
        QVERIFY(dialog->applyButton()->isEnabled());

        QSignalSpy reclassified(&window, &MainWindow::classificationUpdated);
        QTest::mouseClick(dialog->applyButton(), Qt::LeftButton);
        QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
        // On disk and in memory alike: the flight is raw counts with this calibration.
        const spectramap::Flight onDisk = spectramap::loadFlight((folder + "/flight.json").toStdString());
        QCOMPARE(onDisk.radiometry.cubeValues, spectramap::CubeValues::RawCounts);
        QVERIFY(onDisk.radiometry.calibration.has_value());
        QCOMPARE(onDisk.radiometry.calibration->calibration.gain.size(), std::size_t(kBands));
        QVERIFY(window.flight()->radiometry.calibration.has_value());
        QCOMPARE(window.flight()->radiometry.calibration->calibration.gain,
                 onDisk.radiometry.calibration->calibration.gain);
        QCOMPARE(onDisk.radiometry.calibration->calibration.referenceIntegrationMs,
                 std::optional<double>(kReferenceMs));

        // The shown frame is classified calibrated: the original frames' labels, which the raw ones were not.
        QTRY_VERIFY_WITH_TIMEOUT(reclassified.count() > 0, kTimeoutMs);
        const std::vector<std::uint16_t> calibratedLabels = labelsOf(window);
        const double calibratedAgreement = agreement(calibratedLabels, referenceLabels_[0], true);
        qInfo("labels as the original frames' outside the panels: raw %.4f, calibrated %.4f", rawAgreement,
              calibratedAgreement);
        QVERIFY2(calibratedAgreement > 0.99 && calibratedAgreement > rawAgreement + 0.05,
                 qPrintable(QString("calibrated %1, raw %2").arg(calibratedAgreement).arg(rawAgreement)));
        // Its class means are reflectance too (the plot compares them with the library's).
        QVERIFY(!window.classification()->classMeans.empty());
        for (const auto& mean : window.classification()->classMeans)
            QVERIFY(*std::max_element(mean.second.begin(), mean.second.end()) < 1.0);
        // Frame 1 was taken at twice the exposure: scaled by its own integration time.
        window.frameList()->setCurrentRow(1);
        QVERIFY(window.classification() == nullptr ||
                window.classification()->cube == window.currentCubeShared());
        const double frame1 = agreement(labelsOf(window), referenceLabels_[1]);
        QVERIFY2(frame1 > 0.99, qPrintable(QString::number(frame1)));

        // The plot: a picked pixel raw and calibrated side by side, each with its own axis, and the gain.
        window.pickPixel(50, 60);
        const auto* plot = window.spectrumPlot();
        QVERIFY(plot->isCalibrated());
        QCOMPARE(plot->valueAxisTitle(), QString("Reflectance"));
        QCOMPARE(plot->rawAxisTitle(), QString("Raw (DN)"));
        QStringList axisTitles;
        for (QAbstractAxis* axis : plot->chartView()->chart()->axes(Qt::Vertical))
            axisTitles << axis->titleText();
        QVERIFY(axisTitles.contains("Reflectance") && axisTitles.contains("Raw (DN)") &&
                axisTitles.contains(spectramap::gui::SpectrumPlot::gainAxisTitle()));
        const auto curves = plot->shownCurves();
        const auto find = [&](spectramap::gui::SpectrumPlot::CurveKind kind) {
            return std::find_if(curves.begin(), curves.end(),
                                [kind](const auto& c) { return c.kind == kind; });
        };
        using Kind = spectramap::gui::SpectrumPlot::CurveKind;
        QVERIFY(find(Kind::Pixel) != curves.end() && find(Kind::RawPixel) != curves.end() &&
                find(Kind::Gain) != curves.end());
        QVERIFY(find(Kind::Pixel)->name.contains("reflectance"));
        QVERIFY(find(Kind::RawPixel)->name.contains("DN"));
        const Cube& cube = *window.currentCube();
        for (int b = 0; b < kBands; b += 7) {
            const double raw = cube.sample(50, 60, b);
            QCOMPARE(find(Kind::RawPixel)->values[b], raw);
            const double expected =
                stored.calibration.gain[b] * (raw - stored.calibration.darkDn[b]) * 10.0 / 20.0;
            QVERIFY(std::abs(find(Kind::Pixel)->values[b] - expected) < 1e-9);
        }
        // The CSV export names both, with their units.
        QTemporaryDir csvDir;
        QVERIFY(plot->exportCsv(csvDir.filePath("spectra.csv")));
        QFile csv(csvDir.filePath("spectra.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QString header = QString::fromUtf8(csv.readLine());
        QVERIFY2(header.contains("Pixel x=50 y=60 reflectance") && header.contains("raw (DN"), qPrintable(header));
        // The Accuracy dialog assesses the frame as it is classified: calibrated.
        spectramap::gui::AccuracyDialog* accuracy = window.openAccuracyAssessment(false);
        QVERIFY(accuracy && accuracy->cube());
        QCOMPARE(accuracy->cube()->sampleType(), SampleType::Float32);
        QVERIFY(std::abs(accuracy->cube()->sample(50, 60, 3) - find(Kind::Pixel)->values[3]) < 1e-5);
        accuracy->close();
        // A class from the pixel is reflectance, as the classifier compares it.
        QVERIFY(window.addClassFromPickedPixel({"picked", QColor(1, 2, 3), {}}));
        QCOMPARE(window.library().findByName("picked")->spectra.front().valueUnit,
                 std::string("reflectance"));

        // Process Flight and Live take the calibration from the flight (in memory, and the file Live
        // replays).
        QSignalSpy processed(&window, &MainWindow::processingFinished);
        QVERIFY(window.processFlight());
        QVERIFY(processed.wait(kTimeoutMs));
        QVERIFY(window.processResult() && window.processResult()->failedFrames() == 0);
        QVERIFY(window.processResult()->radiometry.calibration.has_value());
        QCOMPARE(window.processResult()->radiometry.calibration->calibration.gain, stored.calibration.gain);
        const auto processedMap = window.processResult();
        spectramap::SourceRequest replay;
        replay.path = folder.toStdString();
        replay.timing = spectramap::ReplayTiming::AsFastAsPossible;
        QSignalSpy liveDone(&window, &MainWindow::liveFinished);
        QVERIFY2(window.startLive("sources.replay", replay, 2), qPrintable(window.lastError()));
        QVERIFY(liveDone.wait(kTimeoutMs));
        QVERIFY2(liveDone.front().front().toString().isEmpty(),
                 qPrintable(liveDone.front().front().toString()));
        // (frames the pipeline could not keep up with are dropped: at least one was mapped)
        QVERIFY(window.processResult() && window.processResult() != processedMap &&
                !window.processResult()->frames.empty());
        QVERIFY(window.processResult()->radiometry.calibration.has_value());
        QCOMPARE(window.processResult()->radiometry.calibration->calibration.gain, stored.calibration.gain);

        // The session remembers what the dialog was given.
        const QJsonObject inputs = window.workspace()->sessionJson().value("calibration_inputs").toObject();
        QCOMPARE(inputs.value("white").toString(), folder + "/white.img");
        QCOMPARE(inputs.value("dark").toString(), folder + "/dark.img");
    }

    // Panels seen in the first frame, drawn on it: the empirical line.
    void panelsDrawnOnTheFrameMakeAnEmpiricalLine() {
        const QString folder = freshCopy("panels");
        MainWindow window;
        window.setDialogsEnabled(false);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY2(window.openFlight(folder + "/flight.json"), qPrintable(window.lastError()));
        labelsOf(window);
        CalibrationDialog* dialog = window.openCalibrationDialog();
        QVERIFY(dialog);
        dialog->darkEdit()->setText(folder + "/dark.img");
        auto* view = window.imageView();
        view->zoomToFit();
        // Escape gives up a drawing; a click while drawing picks no pixel.
        QTest::mouseClick(dialog->drawButton(), Qt::LeftButton);
        QVERIFY(view->isRectangleDrawing());
        QTest::mousePress(view->viewport(), Qt::LeftButton, {}, viewPointOf(view, QPoint(40, 40)));
        QVERIFY(!window.pickedPixel().has_value());
        QTest::keyClick(view, Qt::Key_Escape);
        QVERIFY(!view->isRectangleDrawing());
        QTest::mouseRelease(view->viewport(), Qt::LeftButton, {}, viewPointOf(view, QPoint(50, 50)));
        QCOMPARE(dialog->panelTable()->rowCount(), 0);
        for (const QRect& rect : {kWhitePanel, kGreyPanel, kBlackPanel}) {
            QTest::mouseClick(dialog->drawButton(), Qt::LeftButton);
            QVERIFY(view->isRectangleDrawing());
            dragRectangle(view, rect);
            QVERIFY(!view->isRectangleDrawing());
        }
        PanelTable* table = dialog->panelTable();
        QCOMPARE(table->rowCount(), 3);
        QCOMPARE(table->item(1, PanelTable::X)->text(), QString::number(kGreyPanel.x()));
        QCOMPARE(table->item(1, PanelTable::Width)->text(), QString::number(kGreyPanel.width()));
        QCOMPARE(table->item(0, PanelTable::Frame)->text(), QString("0"));
        QCOMPARE(view->outlineCount(), 3);  // each outlined on the frame
        nameThePanels(*table);
        // Another frame shows none of them.
        window.frameList()->setCurrentRow(1);
        QTRY_COMPARE_WITH_TIMEOUT(view->outlineCount(), 0, kTimeoutMs);
        window.frameList()->setCurrentRow(0);
        QTRY_COMPARE_WITH_TIMEOUT(view->outlineCount(), 3, kTimeoutMs);

        // panels.json round trip.
        const QString panelsFile = folder + "/panels.json";
        QVERIFY(dialog->savePanels(panelsFile));
        const spectramap::PanelsFile saved = spectramap::loadPanelsFile(panelsFile.toStdString());
        QCOMPARE(saved.panels.size(), std::size_t(3));
        QCOMPARE(saved.panels[1].name, std::string("grey"));
        QCOMPARE(saved.panels[1].rect.width, kGreyPanel.width());
        QCOMPARE(*saved.panels[1].reflectance, kGreyReflectance);
        table->setRowCount(0);
        QVERIFY(dialog->loadPanels(panelsFile));
        QCOMPARE(table->rowCount(), 3);
        QCOMPARE(table->item(0, PanelTable::Name)->text(), QString("white"));

        QSignalSpy computed(dialog, &CalibrationDialog::computed);
        QTest::mouseClick(dialog->computeButton(), Qt::LeftButton);
        QVERIFY(computed.wait(kTimeoutMs));
        QVERIFY2(dialog->result().has_value(), qPrintable(messagesOf(*dialog).join('\n')));
        const spectramap::StoredCalibration& stored = dialog->result()->calibration;
        QCOMPARE(stored.method, spectramap::CalibrationMethod::EmpiricalLine);
        QCOMPARE(stored.rmsResidual.size(), std::size_t(kBands));
        // Three panels on one line: what is left is the counts' rounding, far under 0.01 reflectance.
        const double worstResidual = *std::max_element(stored.rmsResidual.begin(), stored.rmsResidual.end());
        QVERIFY2(worstResidual > 0 && worstResidual < 0.005, qPrintable(QString::number(worstResidual)));
        for (int b = 0; b < kBands; ++b) {
            const double expected = kWhiteReflectance / (kWhiteDn * responseOf(b));
            QVERIFY2(std::abs(stored.calibration.gain[b] - expected) < 0.01 * expected,
                     qPrintable(QString::number(b)));
            QVERIFY(std::abs(stored.calibration.offset[b]) < 0.01);
        }
        // The saturated pixels were left out, and said so.
        QVERIFY2(messagesOf(*dialog).join('\n').contains("saturated"),
                 qPrintable(messagesOf(*dialog).join('\n')));
        QVERIFY(dialog->summaryLabel()->text().contains("Empirical line"));
        QVERIFY(dialog->summaryLabel()->text().contains("RMS residual"));
        const QStringList series = dialog->plot()->seriesNames();
        QVERIFY(series.contains("Gain") && series.contains("Offset") && series.contains("RMS residual"));
        QCOMPARE(dialog->plot()->axisTitles().size(), 2);

        // An edit after Compute needs a new Compute before Apply.
        table->item(1, PanelTable::Reflectance)->setText("0.31");
        QVERIFY(!dialog->applyButton()->isEnabled());
        table->item(1, PanelTable::Reflectance)->setText(QString::number(kGreyReflectance));
        QTest::mouseClick(dialog->computeButton(), Qt::LeftButton);
        QVERIFY(computed.wait(kTimeoutMs));
        QVERIFY(dialog->applyButton()->isEnabled());
        QVERIFY(dialog->applyResult());
        const spectramap::Flight onDisk = spectramap::loadFlight((folder + "/flight.json").toStdString());
        QVERIFY(onDisk.radiometry.calibration.has_value());
        QCOMPARE(onDisk.radiometry.calibration->method, spectramap::CalibrationMethod::EmpiricalLine);
        QCOMPARE(onDisk.radiometry.calibration->rmsResidual.size(), std::size_t(kBands));
        const double calibrated = agreement(labelsAfterRun(window), referenceLabels_[0], true);
        QVERIFY2(calibrated > 0.99, qPrintable(QString::number(calibrated)));

        // Reopened (a new session on the same flight), the calibration is the flight's.
        MainWindow again;
        again.setDialogsEnabled(false);
        QVERIFY(again.openFlight(folder + "/flight.json"));
        QCOMPARE(again.flight()->radiometry.calibration->calibration.gain, stored.calibration.gain);
        dialog->close();
        QTRY_VERIFY(window.calibrationDialog() == nullptr);
        QCOMPARE(view->outlineCount(), 0);
    }

    // The session's inputs come back with a recovered session (and fill the dialog again).
    void aRecoveredSessionRemembersTheInputs() {
        const QString folder = freshCopy("session");
        QJsonObject session;
        {
            MainWindow window;
            window.setDialogsEnabled(false);
            QVERIFY(window.openFlight(folder + "/flight.json"));
            CalibrationDialog* dialog = window.openCalibrationDialog();
            dialog->whiteEdit()->setText(folder + "/white.img");
            dialog->whiteExposureSpin()->setValue(kReferenceMs);
            dialog->addDrawnPanel(0, kGreyPanel);
            dialog->panelTable()
                ->item(0, PanelTable::Reflectance)
                ->setText(QString::number(kGreyReflectance));
            QSignalSpy computed(dialog, &CalibrationDialog::computed);
            QVERIFY(dialog->compute());
            QVERIFY(computed.wait(kTimeoutMs));
            QVERIFY2(dialog->result().has_value(), qPrintable(messagesOf(*dialog).join('\n')));
            session = window.workspace()->sessionJson();
        }
        QVERIFY(session.contains("calibration_inputs"));
        MainWindow window;
        window.setDialogsEnabled(false);
        QTemporaryDir autosaveFolder;  // discarded by the recovery
        spectramap::gui::RecoverableSession recoverable{
            autosaveFolder.path(), QDateTime::currentDateTimeUtc(), session, {}, {}};
        QVERIFY2(window.recoverSession(recoverable), qPrintable(window.lastError()));
        CalibrationDialog* dialog = window.openCalibrationDialog();
        QVERIFY(dialog);
        QCOMPARE(dialog->whiteEdit()->text(), folder + "/white.img");
        QCOMPARE(dialog->whiteExposureSpin()->value(), kReferenceMs);
        QCOMPARE(dialog->panelTable()->rowCount(), 1);
        QCOMPARE(dialog->panelTable()->item(0, PanelTable::X)->text(), QString::number(kGreyPanel.x()));
        // Another flight is another session: these inputs are not its.
        QVERIFY(window.workspace()->sessionJson().contains("calibration_inputs"));
        QVERIFY(window.openFlight(demoFlight_));
        QVERIFY(window.calibrationDialog() == nullptr || !window.calibrationDialog()->isVisible());
        QVERIFY(!window.workspace()->sessionJson().contains("calibration_inputs"));
    }

    // Bad inputs are errors in the dialog (and the window's error dialog), never a crash; nothing is applied.
    void badInputsAreErrorsInTheDialog() {
        const QString folder = freshCopy("bad");
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY(window.openFlight(folder + "/flight.json"));
        CalibrationDialog* dialog = window.openCalibrationDialog();
        QSignalSpy computed(dialog, &CalibrationDialog::computed);
        const auto computeFails = [&](const QString& expected) {
            window.findChild<QObject*>();  // keep the window's event loop turning
            QTest::mouseClick(dialog->computeButton(), Qt::LeftButton);
            QVERIFY(computed.count() > 0 || computed.wait(kTimeoutMs));
            computed.clear();
            QVERIFY(!dialog->result().has_value());
            QVERIFY(!dialog->applyButton()->isEnabled());
            const QString messages = messagesOf(*dialog).join('\n');
            QVERIFY2(messages.contains(expected), qPrintable(messages));
            QVERIFY2(window.lastError().contains(expected), qPrintable(window.lastError()));
        };
        computeFails("needs a white-reference cube or at least one panel");
        // White at or below dark in every band: the dark cube given as the white one.
        dialog->darkEdit()->setText(folder + "/dark.img");
        dialog->whiteEdit()->setText(folder + "/dark.img");
        computeFails("bands");
        dialog->whiteEdit()->setText(folder + "/missing.img");
        computeFails("missing.img");
        dialog->whiteEdit()->clear();
        dialog->addDrawnPanel(0, QRect(90, 90, 20, 20));  // past the frame's edge
        computeFails("panel 1");
        dialog->panelTable()->item(0, PanelTable::Width)->setText("wide");
        computeFails("Panel row 1");
        QVERIFY(!dialog->loadPanels(folder + "/flight.json"));  // not a panels file
        QVERIFY(!window.lastError().isEmpty());
        const spectramap::Flight onDisk = spectramap::loadFlight((folder + "/flight.json").toStdString());
        QVERIFY(!onDisk.radiometry.calibration.has_value());
        QVERIFY(!window.flight()->radiometry.calibration.has_value());
    }

    // The white panel's reflectance as a spectrum file (CSV), resampled to the bands; one that does not cover
    // them is an error naming the file.
    void aWhiteSpectrumFileGivesTheReflectancePerBand() {
        const QString folder = freshCopy("spectrum");
        const auto writeSpectrum = [&](const QString& name, double fromNm, double toNm) {
            QFile file(folder + "/" + name);
            [&] { QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Text)); }();
            QString header = "name", row = "white panel";
            for (double nm = fromNm; nm <= toNm + 1e-9; nm += 10) {
                header += QString(",%1").arg(nm);
                row += QString(",%1").arg(0.8 + 0.15 * (nm - 300) / 750);  // 0.8 at 300 nm, 0.95 at 1050 nm
            }
            file.write((header + "\n" + row + "\n").toUtf8());
            return folder + "/" + name;
        };
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY(window.openFlight(folder + "/flight.json"));
        CalibrationDialog* dialog = window.openCalibrationDialog();
        dialog->darkEdit()->setText(folder + "/dark.img");
        dialog->whiteEdit()->setText(folder + "/white.img");
        dialog->whiteExposureSpin()->setValue(kReferenceMs);
        QTest::mouseClick(dialog->whiteSpectrumButton(), Qt::LeftButton);
        QVERIFY(dialog->whiteSpectrumEdit()->isEnabled() && !dialog->whiteReflectanceSpin()->isEnabled());
        dialog->whiteSpectrumEdit()->setText(writeSpectrum("white_panel.csv", 300, 1050));
        QSignalSpy computed(dialog, &CalibrationDialog::computed);
        QVERIFY(dialog->compute());
        QVERIFY(computed.wait(kTimeoutMs));
        QVERIFY2(dialog->result().has_value(), qPrintable(messagesOf(*dialog).join('\n')));
        const auto& gain = dialog->result()->calibration.calibration.gain;
        const std::vector<double> wavelengths = spectramap::demoBandCentresNm(kBands);
        for (int b : {0, kBands / 2, kBands - 1}) {
            const double reflectance = 0.8 + 0.15 * (wavelengths[b] - 300) / 750;
            const double expected = reflectance / (kWhiteDn * responseOf(b));
            QVERIFY2(std::abs(gain[b] - expected) < 0.005 * expected, qPrintable(QString::number(b)));
        }
        dialog->whiteSpectrumEdit()->setText(writeSpectrum("short.csv", 500, 800));  // not 350..1000 nm
        QVERIFY(dialog->compute());
        QVERIFY(computed.wait(kTimeoutMs));
        QVERIFY(!dialog->result().has_value());
        QVERIFY2(messagesOf(*dialog).join('\n').contains("short.csv"),
                 qPrintable(messagesOf(*dialog).join('\n')));
    }

    void noFlightNoDialog() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY(window.openCalibrationDialog() == nullptr);
        QVERIFY(window.lastError().contains("Open a flight"));
    }

    // PNGs for a person to look at (run under Xvfb by gui.calibration.screenshots.xvfb).
    void writesScreenshots() {
        const QString folder = freshCopy("screenshots");
        MainWindow window;
        window.setDialogsEnabled(false);
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFlight(folder + "/flight.json"));
        labelsOf(window);
        CalibrationDialog* dialog = window.openCalibrationDialog();
        dialog->darkEdit()->setText(folder + "/dark.img");
        for (const QRect& rect : {kWhitePanel, kGreyPanel, kBlackPanel}) dialog->addDrawnPanel(0, rect);
        nameThePanels(*dialog->panelTable());
        QSignalSpy computed(dialog, &CalibrationDialog::computed);
        QVERIFY(dialog->compute());
        QVERIFY(computed.wait(kTimeoutMs));
        QVERIFY(dialog->result().has_value());
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        QTest::qWait(200);
        const QDir out(SPECTRAMAP_GUI_SCREENSHOT_DIR);
        QVERIFY(dialog->grab().save(out.filePath("calibration_dialog.png")));
        QSignalSpy reclassified(&window, &MainWindow::classificationUpdated);
        QVERIFY(dialog->applyResult());
        QTRY_VERIFY_WITH_TIMEOUT(reclassified.count() > 0, kTimeoutMs);
        window.pickPixel(60, 70);
        QTest::qWait(200);
        QVERIFY(window.grab().save(out.filePath("calibration_workstation.png")));
        QVERIFY(window.spectrumPlot()->grab().save(out.filePath("calibration_spectral_plot.png")));
        QVERIFY(window.spectrumPlot()->exportPng(out.filePath("calibration_spectral_plot_export.png"),
                                                 QSize(1400, 600), 120));
    }

  private:
    // A copy of the raw flight for one test (Apply writes its flight file).
    QString freshCopy(const QString& name) {
        const fs::path from = fs::path(rawFlight_.toStdString()).parent_path();
        const fs::path to = fs::path(dir_.path().toStdString()) / name.toStdString();
        fs::copy(from, to, fs::copy_options::recursive);
        return QString::fromStdString(to.string());
    }
    // The shown frame's labels after the classification the last change started.
    std::vector<std::uint16_t> labelsAfterRun(MainWindow& window) {
        QSignalSpy updated(&window, &MainWindow::classificationUpdated);
        [&] { QTRY_VERIFY_WITH_TIMEOUT(updated.count() > 0, kTimeoutMs); }();
        return labelsOf(window);
    }

    QTemporaryDir dir_;
    QString rawFlight_;
    QString demoFlight_;
    std::vector<std::uint16_t> referenceLabels_[2];
};

QTEST_MAIN(CalibrationTest)
#include "test_calibration.moc"
