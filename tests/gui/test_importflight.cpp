// File > Import Flight... as a person uses it, on what a field team brings home (`demo-data --terrain`: the
// cubes with the camera's record, 2.5 s behind GPS, the drone's PX4 log and the DEM), plus one frame the log
// does not cover: the form filled, Preview (the time offset found, the frames kept and the one left out with
// its reason, the track and the footprints on the dialog's map canvas), Save Flight... (the flight file
// written, opened in the workstation and processed). Bad inputs (a log that is none, a folder without
// telemetry.csv, a camera record without GPS to estimate the offset from) end in the window's error, with
// nothing written. The same for a Cuvis camera session (.cu3s) read through the fake-SDK Cuvis plugin, its
// settings from the form the plugin declares; without the plugin, choosing a session is an error naming it.
#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPointer>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTextStream>
#include <QtTest>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <set>

#include "cube/cubereader.h"
#include "guitestsupport.h"
#include "importflightdialog.h"
#include "mainwindow.h"
#include "mapcanvas.h"
#include "plugin/pluginregistry.h"
#include "sessionsourcesettings.h"
#include "sourceoptionsform.h"
#include "workspace.h"

using spectramap::gui::ImportFlightDialog;
using spectramap::gui::MainWindow;
namespace fs = std::filesystem;

namespace {
constexpr int kTimeoutMs = 120000;
constexpr int kFrames = 16;
constexpr double kTrueOffsetS = 2.5;  // demo-data --terrain: camera clock + 2.5 s = GPS time
// make_import_case --session: 12 frames, frame 3 without a fix, the last (id 12) 60 s after the log.
constexpr int kSessionFrames = 12;

// The product's plugins with the Cuvis plugin as the tests build it, against the fake SDK, first.
std::shared_ptr<spectramap::PluginRegistry> fakeCuvisRegistry() {
    return std::make_shared<spectramap::PluginRegistry>(
        std::vector<fs::path>{SPECTRAMAP_FAKE_CUVIS_PLUGIN_DIR, SPECTRAMAP_PLUGIN_BUILD_DIR});
}
}  // namespace

class ImportFlightTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        spectramap::test::useTestSettings("spectramap-import-flight-test");
        QVERIFY(dir_.isValid());
        demo_ = dir_.filePath("demo");
        QVERIFY(spectramap::test::runCli({"demo-data", "--terrain", "--out", demo_, "--size", "48x48",
                                          "--bands", "8", "--frames", QString::number(kFrames)}));
        // A frame two minutes after the last one, with no GPS fix: the log does not cover it.
        QFile csv(demo_ + "/frames/telemetry.csv");
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QStringList lines = QString::fromUtf8(csv.readAll()).split('\n', Qt::SkipEmptyParts);
        csv.close();
        const QStringList last = lines.back().split(',');
        const QDateTime lastTime = QDateTime::fromString(last[1], Qt::ISODateWithMs);
        QVERIFY(lastTime.isValid());
        lines << last[0] + "," + lastTime.addSecs(120).toString(Qt::ISODateWithMs) + ",,,";
        QVERIFY(csv.open(QIODevice::Append));
        QTextStream(&csv) << lines.back() << "\n";
        csv.close();
        // The same frames, the camera without GPS (no fixes to estimate the offset from).
        QVERIFY(QDir().mkpath(dir_.filePath("nogps")));
        QFile plain(dir_.filePath("nogps/telemetry.csv"));
        QVERIFY(plain.open(QIODevice::WriteOnly));
        QTextStream out(&plain);
        out << "cube,time_utc\n";
        for (int i = 1; i < lines.size(); ++i) {
            const QStringList cells = lines[i].split(',');
            out << demo_ << "/frames/" << cells[0] << "," << cells[1] << "\n";
        }
        plain.close();
        QVERIFY(QDir().mkpath(dir_.filePath("empty")));
        QFile bad(dir_.filePath("bad.ulg"));
        QVERIFY(bad.open(QIODevice::WriteOnly));
        bad.write("this is no flight log\n");
        bad.close();
        // The field flight as a camera session of the fake Cuvis SDK (tests/support/importsession.h).
        session_ = dir_.filePath("session");
        QProcess make;
        make.start(SPECTRAMAP_MAKE_IMPORT_CASE, {session_, "--session"});
        QVERIFY(make.waitForFinished(kTimeoutMs) && make.exitStatus() == QProcess::NormalExit &&
                make.exitCode() == 0);
        QVERIFY(QFile::exists(session_ + "/flight.cu3s"));
    }

    void previewsSavesAndOpensTheFlight() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QAction* action = window.findChild<QAction*>("importFlightAction");
        QVERIFY(action);
        action->trigger();
        QPointer<ImportFlightDialog> dialog = window.importFlightDialog();
        QVERIFY(dialog);
        QVERIFY(dialog->isVisible());
        QVERIFY(!dialog->saveButton()->isEnabled());  // nothing previewed yet
        fill(*dialog, demo_ + "/frames", demo_ + "/log.ulg", demo_ + "/dem.tif");

        previewEstimatesTheOffset(*dialog, window, kFrames);
        if (QTest::currentTestFailed()) return;
        QSignalSpy previewed(dialog.data(), &ImportFlightDialog::previewed);
        const spectramap::FlightImport& import = dialog->result()->import;
        QVERIFY(dialog->logLabel()->text().contains("PX4 ULog"));
        QVERIFY(dialog->heightLabel()->text().contains("dem.tif"));
        QCOMPARE(dialog->framesLabel()->text(), QString("16 kept, 1 left out"));
        QCOMPARE(static_cast<int>(import.flight.frames.size()), kFrames);
        QCOMPARE(dialog->leftOutTable()->rowCount(), 1);
        QCOMPARE(dialog->leftOutTable()->item(0, 0)->text(), QString("16"));
        QVERIFY(dialog->leftOutTable()->item(0, 1)->text().startsWith("after the log"));
        QCOMPARE(dialog->messageList()->count(), 1);
        QCOMPARE(dialog->messageList()->item(0)->text(), QString("No warnings from the log or the track."));

        // On the canvas: the track as a line, every kept frame's footprint with its id, around its camera.
        const spectramap::gui::MapScene& scene = dialog->mapCanvas()->scene();
        QCOMPARE(scene.track.size(), static_cast<qsizetype>(import.trackPositions.size()));
        QVERIFY(scene.track.size() > 100);
        QCOMPARE(static_cast<int>(scene.footprints.size()), kFrames);
        std::set<int> ids;
        for (std::size_t i = 0; i < scene.footprints.size(); ++i) {
            const spectramap::gui::MapSceneFootprint& footprint = scene.footprints[i];
            ids.insert(footprint.frameId);
            const spectramap::FramePose& pose = import.flight.frames[i].pose;
            const spectramap::UtmPoint camera = scene.zone.forward(pose.latitudeDeg, pose.longitudeDeg);
            QVERIFY(footprint.polygon.containsPoint({camera.eastingM, camera.northingM}, Qt::OddEvenFill));
            // 2 h tan(17.5 deg) wide at about 40 m over the terrain: 25 m, give or take the hill and bank.
            const QRectF box = footprint.polygon.boundingRect();
            QVERIFY2(box.width() > 22 && box.width() < 28, qPrintable(QString::number(box.width())));
        }
        QCOMPARE(ids.size(), std::size_t(kFrames));
        QVERIFY(scene.bounds.contains(scene.track.boundingRect()));
        dialog->mapCanvas()->grab();  // paints
        QVERIFY(dialog->mapCanvas()->frameLabelsDrawn() > 0);

        // An edited input makes the preview stale: no saving what was not previewed.
        dialog->maxGapSpin()->setValue(2.0);
        QVERIFY(!dialog->saveButton()->isEnabled());
        QVERIFY(!dialog->save(dir_.filePath("stale.json")));
        QVERIFY(!QFile::exists(dir_.filePath("stale.json")));
        QTest::mouseClick(dialog->previewButton(), Qt::LeftButton);
        QVERIFY(previewed.wait(kTimeoutMs));
        QVERIFY(dialog->saveButton()->isEnabled());

        // Save Flight... into another folder: the cube and DEM paths relative to it; opened in the window.
        QVERIFY(QDir().mkpath(dir_.filePath("out")));
        const QString flightFile = dir_.filePath("out/imported.json");
        QString suggested;
        dialog->setSavePathPrompt([&suggested, flightFile](const QString& s) {
            suggested = s;
            return flightFile;
        });
        QSignalSpy saved(dialog.data(), &ImportFlightDialog::saved);
        QTest::mouseClick(dialog->saveButton(), Qt::LeftButton);
        QVERIFY(saved.wait(kTimeoutMs) || saved.count() == 1);
        QCOMPARE(suggested, QDir(demo_ + "/frames").filePath("flight.json"));
        QVERIFY(QFile::exists(flightFile));
        QTRY_VERIFY_WITH_TIMEOUT(window.flight().has_value(), kTimeoutMs);
        QCOMPARE(QString::fromStdString(window.flight()->file.string()), flightFile);
        QCOMPARE(static_cast<int>(window.flight()->frames.size()), kFrames);
        QCOMPARE(window.flight()->frames.front().cube.string(), std::string("../demo/frames/frame_000.img"));
        QCOMPARE(window.flight()->dem.string(), std::string("../demo/dem.tif"));
        QCOMPARE(window.frameList()->count(), kFrames);
        QTRY_VERIFY(!dialog);  // done: it closed

        // Ready for Map > Process Flight: every kept frame on the map.
        processesTheFlight(window, demo_ + "/library.json", kFrames);
    }

    void remembersTheInputs() {
        {
            ImportFlightDialog dialog;
            fill(dialog, demo_ + "/frames", demo_ + "/log.ulg", demo_ + "/dem.tif");
            dialog.givenOffsetButton()->setChecked(true);
            dialog.offsetSpin()->setValue(2.5);
            dialog.boresightSpins()[1]->setValue(-1.5);
            dialog.strictCheck()->setChecked(false);
            QSignalSpy previewed(&dialog, &ImportFlightDialog::previewed);
            QVERIFY(dialog.preview());
            QVERIFY(previewed.wait(kTimeoutMs));
            QVERIFY(dialog.result().has_value());
            QVERIFY(dialog.offsetLabel()->text().contains("given"));
            QCOMPARE(dialog.result()->import.timeOffset.offsetS, 2.5);
            // Saved where the preview was imported for (the CLI's default, in the frames folder): the
            // previewed flight itself, paths relative to that folder; no window to open it.
            const QString file = demo_ + "/frames/flight.json";
            QSignalSpy saved(&dialog, &ImportFlightDialog::saved);
            QVERIFY(dialog.save(file));
            QVERIFY(saved.wait(kTimeoutMs));
            const spectramap::Flight flight = spectramap::loadFlight(file.toStdString());
            QCOMPARE(static_cast<int>(flight.frames.size()), kFrames);
            QCOMPARE(flight.frames.front().cube.string(), std::string("frame_000.img"));
            QCOMPARE(flight.dem.string(), std::string("../dem.tif"));
            QVERIFY(QFile::remove(file));
        }
        ImportFlightDialog again;
        QCOMPARE(again.framesEdit()->text(), demo_ + "/frames");
        QCOMPARE(again.logEdit()->text(), demo_ + "/log.ulg");
        QCOMPARE(again.demEdit()->text(), demo_ + "/dem.tif");
        QVERIFY(again.givenOffsetButton()->isChecked());
        QCOMPARE(again.offsetSpin()->value(), 2.5);
        QCOMPARE(again.boresightSpins()[1]->value(), -1.5);
        QVERIFY(again.fovCheck()->isChecked());
        QCOMPARE(again.fovSpin()->value(), 35.0);
        QVERIFY(!again.saveButton()->isEnabled());
    }

    void badInputsAreErrorsAndWriteNothing() {
        MainWindow window;
        window.setDialogsEnabled(false);
        ImportFlightDialog* dialog = window.openImportFlightDialog();
        QVERIFY(dialog);
        QCOMPARE(window.openImportFlightDialog(), dialog);  // one at a time
        dialog->estimateOffsetButton()->setChecked(true);   // the last test remembered a given one
        dialog->boresightSpins()[1]->setValue(0);
        QSignalSpy previewed(dialog, &ImportFlightDialog::previewed);
        const auto previewFails = [&](const QString& frames, const QString& log, const QString& expected) {
            fill(*dialog, frames, log, QString());
            const qsizetype before = previewed.count();  // a form that does not read ends at once
            QTest::mouseClick(dialog->previewButton(), Qt::LeftButton);
            QTRY_VERIFY_WITH_TIMEOUT(previewed.count() > before, kTimeoutMs);
            QVERIFY(!dialog->result().has_value());
            QVERIFY2(window.lastError().contains(expected), qPrintable(window.lastError()));
            QCOMPARE(dialog->statusLabel()->text(), window.lastError());
            QVERIFY(dialog->mapCanvas()->scene().empty());
            QVERIFY(!dialog->saveButton()->isEnabled());
            QVERIFY(!dialog->save(dir_.filePath("bad.json")));
            QVERIFY(!QFile::exists(dir_.filePath("bad.json")));
        };
        // A log that is none.
        previewFails(demo_ + "/frames", dir_.filePath("bad.ulg"), "bad.ulg: is not a ULog");
        // A folder without the camera's record.
        previewFails(dir_.filePath("empty"), demo_ + "/log.ulg", "telemetry.csv");
        // No camera fixes: the offset cannot be estimated.
        previewFails(dir_.filePath("nogps"), demo_ + "/log.ulg", "has no GPS fixes");
        // Named CSV columns without the time, latitude and longitude.
        dialog->logColumnsCombo()->setCurrentIndex(1);
        QVERIFY(dialog->logColumnEdit("time")->isVisibleTo(dialog));
        QVERIFY(dialog->logColumnEdit("time")->isEnabled());
        previewFails(demo_ + "/frames", demo_ + "/log.ulg", "time, latitude and longitude");
        dialog->logColumnsCombo()->setCurrentIndex(0);
        // Strict: the frame the log does not cover is an error.
        dialog->strictCheck()->setChecked(true);
        previewFails(demo_ + "/frames", demo_ + "/log.ulg", "1 of 17 frames are not covered");
        dialog->strictCheck()->setChecked(false);
        // The same camera record without GPS imports with the offset given.
        fill(*dialog, dir_.filePath("nogps"), demo_ + "/log.ulg", QString());
        dialog->givenOffsetButton()->setChecked(true);
        dialog->offsetSpin()->setValue(kTrueOffsetS);
        QVERIFY(dialog->preview());
        QVERIFY(previewed.wait(kTimeoutMs));
        QVERIFY(dialog->result().has_value());
        QCOMPARE(dialog->framesLabel()->text(), QString("16 kept, 1 left out"));
        QVERIFY(dialog->heightLabel()->text().contains("take-off"));
        QCOMPARE(static_cast<int>(dialog->mapCanvas()->scene().footprints.size()), kFrames);
    }

    // A CSV flight record with columns of its own names: mapped in the form, no attitude (the heading is the
    // course over ground, with the track's warning in the list).
    void namedCsvColumns() {
        ImportFlightDialog dialog;
        dialog.setErrorSink([](const QString&, const QString& message) { QFAIL(qPrintable(message)); });
        fill(dialog, demo_ + "/frames", demo_ + "/log.ulg", QString());
        dialog.estimateOffsetButton()->setChecked(true);
        dialog.logColumnsCombo()->setCurrentIndex(0);
        QSignalSpy previewed(&dialog, &ImportFlightDialog::previewed);
        QVERIFY(dialog.preview());
        QVERIFY(previewed.wait(kTimeoutMs));
        QVERIFY(dialog.result().has_value());
        // The ULog's positions as a CSV record: epoch seconds, degrees, metres.
        QFile csv(dir_.filePath("record.csv"));
        QVERIFY(csv.open(QIODevice::WriteOnly));
        QTextStream out(&csv);
        out << "t_s,lat_deg,lon_deg,alt_m\n";
        for (const spectramap::LogPositionSample& p : dialog.result()->import.trackPositions)
            out << QString::number(p.timeUtcUs / 1e6, 'f', 3) << "," << QString::number(p.latitudeDeg, 'f', 9)
                << "," << QString::number(p.longitudeDeg, 'f', 9) << ","
                << QString::number(p.altitudeMslM, 'f', 3) << "\n";
        csv.close();

        dialog.logEdit()->setText(dir_.filePath("record.csv"));
        dialog.logColumnsCombo()->setCurrentIndex(1);
        for (const auto& [role, column] : {std::pair{"time", "t_s"}, std::pair{"lat", "lat_deg"},
                                           std::pair{"lon", "lon_deg"}, std::pair{"alt", "alt_m"}})
            QTest::keyClicks(dialog.logColumnEdit(role), column);
        QVERIFY(dialog.preview());
        QVERIFY(previewed.wait(kTimeoutMs));
        QVERIFY(dialog.result().has_value());
        QCOMPARE(dialog.logLabel()->text(), QString("CSV (record.csv)"));
        QVERIFY(std::fabs(dialog.result()->import.timeOffset.offsetS - kTrueOffsetS) < 0.010);
        QCOMPARE(dialog.framesLabel()->text(), QString("16 kept, 1 left out"));
        bool courseWarning = false;
        for (int i = 0; i < dialog.messageList()->count(); ++i)
            courseWarning |= dialog.messageList()->item(i)->text().startsWith("Warning:") &&
                             dialog.messageList()->item(i)->text().contains("course over ground");
        QVERIFY(courseWarning);
        QCOMPARE(static_cast<int>(dialog.mapCanvas()->scene().footprints.size()), kFrames);
    }

    // A camera session: the Frames field takes the .cu3s, the Cuvis plugin's settings are asked for (its
    // declared options), the preview shows what a folder's does, Save writes session frames, and the flight
    // opens and processes through the plugin with the settings the dialog was given.
    void importsACameraSession() {
        const std::shared_ptr<spectramap::PluginRegistry> registry = fakeCuvisRegistry();
        QVERIFY2(registry->isLoaded("sources.cuvis"), "the fake-SDK Cuvis plugin is not on the plugin path");
        MainWindow window(nullptr, registry);
        window.setDialogsEnabled(false);
        window.show();
        ImportFlightDialog* dialog = window.openImportFlightDialog();
        QVERIFY(dialog);
        dialog->estimateOffsetButton()->setChecked(true);
        dialog->boresightSpins()[1]->setValue(0);
        dialog->logColumnsCombo()->setCurrentIndex(0);
        fill(*dialog, demo_ + "/frames", session_ + "/log.ulg", QString());
        QVERIFY(!dialog->sessionBox()->isVisibleTo(dialog));  // a folder takes no plugin settings
        fill(*dialog, session_ + "/flight.cu3s", session_ + "/log.ulg", QString());
        QVERIFY(dialog->sessionBox()->isVisibleTo(dialog));
        QVERIFY(dialog->framesEdit()->toolTip().contains(".cu3s"));
        QVERIFY(dialog->sessionHintLabel()->text().contains("sources.cuvis"));
        // The form is the plugin's declaration for a recording: a field per option that applies to a
        // session (settings-dir, height-agl), none of a live camera's (frame rate, trigger, references).
        spectramap::gui::SourceOptionsForm* form = dialog->sessionOptionsForm();
        const auto& declared = registry->loadedRecord("sources.cuvis").sourceOptions;
        int forRecordings = 0;
        for (const spectramap::SourceOptionInfo& option : declared) {
            const bool applies =
                spectramap::sourceOptionAppliesTo(option, spectramap::SourceRequest::Target::Recording);
            forRecordings += applies;
            QVERIFY2((form->field(option.key) != nullptr) == applies, option.key.c_str());
        }
        QCOMPARE(form->rowCount(), forRecordings);
        QVERIFY(form->field("height-agl"));
        QVERIFY(!form->field("fps") && !form->field("factory-dir") && !form->field("dark"));
        auto* settingsDir = qobject_cast<QLineEdit*>(form->field("settings-dir"));
        QVERIFY(settingsDir);
        // A settings folder is browsed for as a folder.
        QCOMPARE(form->findChild<QPushButton*>("sourceOptionBrowse:settings-dir")->toolTip(),
                 QString("Choose a folder"));
        settingsDir->clear();
        QTest::keyClicks(settingsDir, session_ + "/demo");  // any folder is the fake SDK's settings

        previewEstimatesTheOffset(*dialog, window, 10);  // frame 3 and the late frame 12 have no fix
        if (QTest::currentTestFailed()) return;
        QSignalSpy previewed(dialog, &ImportFlightDialog::previewed);
        const spectramap::FlightImport& import = dialog->result()->import;
        QCOMPARE(dialog->framesLabel()->text(), QString("11 kept, 1 left out"));
        QCOMPARE(dialog->leftOutTable()->rowCount(), 1);
        QCOMPARE(dialog->leftOutTable()->item(0, 0)->text(), QString::number(kSessionFrames));
        QVERIFY2(dialog->leftOutTable()->item(0, 1)->text().startsWith("after the log"),
                 qPrintable(dialog->leftOutTable()->item(0, 1)->text()));
        const spectramap::gui::MapScene& scene = dialog->mapCanvas()->scene();
        QVERIFY(scene.track.size() > 100);
        QCOMPARE(static_cast<int>(scene.footprints.size()), kSessionFrames - 1);
        std::set<int> ids;
        for (const spectramap::gui::MapSceneFootprint& footprint : scene.footprints)
            ids.insert(footprint.frameId);
        QCOMPARE(ids.size(), std::size_t(kSessionFrames - 1));
        QVERIFY(!ids.count(kSessionFrames));
        // The flight's frames name the session's measurements (measurement 1 is a gap).
        for (const spectramap::FlightFrame& frame : import.flight.frames) {
            QVERIFY(frame.sessionFrame.has_value());
            QCOMPARE(frame.cube.filename().string(), std::string("flight.cu3s"));
        }
        // The plugin's settings are inputs too: an edit makes the preview stale.
        QTest::keyClicks(settingsDir, "/");
        QVERIFY(!dialog->saveButton()->isEnabled());
        settingsDir->setText(session_ + "/demo");
        QTest::mouseClick(dialog->previewButton(), Qt::LeftButton);
        QVERIFY(previewed.wait(kTimeoutMs));
        QVERIFY(dialog->isPreviewCurrent());

        // Saved beside the session by default (when no save folder is remembered), here into another
        // folder; opened in the window.
        QSettings().remove("importFlight/saveDir");
        const QString flightFile = dir_.filePath("session-out/imported.json");
        QVERIFY(QDir().mkpath(dir_.filePath("session-out")));
        QString suggested;
        dialog->setSavePathPrompt([&suggested, flightFile](const QString& s) {
            suggested = s;
            return flightFile;
        });
        QSignalSpy saved(dialog, &ImportFlightDialog::saved);
        QTest::mouseClick(dialog->saveButton(), Qt::LeftButton);
        QVERIFY(saved.wait(kTimeoutMs) || saved.count() == 1);
        QCOMPARE(suggested, QDir(session_).filePath("flight.json"));
        QTRY_VERIFY_WITH_TIMEOUT(window.flight().has_value(), kTimeoutMs);
        QCOMPARE(QString::fromStdString(window.flight()->file.string()), flightFile);
        QCOMPARE(static_cast<int>(window.flight()->frames.size()), kSessionFrames - 1);
        for (const spectramap::FlightFrame& frame : window.flight()->frames) {
            QVERIFY(frame.sessionFrame.has_value());
            QCOMPARE(frame.cube.string(), std::string("../session/flight.cu3s"));
        }
        // The frame view reads a session frame through the plugin too, with the dialog's settings: the demo
        // cube the measurement holds (measurement 3 = demo frame 2), named by the session and measurement.
        QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
        window.frameList()->setCurrentRow(2);
        QTRY_VERIFY_WITH_TIMEOUT(window.workspace()->cubePath().endsWith("flight.cu3s #3"), kTimeoutMs);
        QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
        const spectramap::Cube demoFrame =
            spectramap::readCube((session_ + "/demo/frames/frame_002.img").toStdString());
        QVERIFY(window.currentCube());
        QCOMPARE(window.currentCube()->byteSize(), demoFrame.byteSize());
        QVERIFY(std::memcmp(window.currentCube()->bytes(), demoFrame.bytes(), demoFrame.byteSize()) == 0);

        // Map > Process Flight reads the session frames through the plugin, with the dialog's settings.
        processesTheFlight(window, session_ + "/demo/library.json", kSessionFrames - 1);
        if (QTest::currentTestFailed()) return;

        // The inputs are remembered, the plugin's settings with them. A live camera's setting remembered by
        // an earlier version (its form showed them all) is passed over: the plugin would refuse it.
        QSettings().setValue("sessionSourceOptions/sources.cuvis/processing", "dark");
        const spectramap::SourceOptions remembered =
            spectramap::gui::rememberedSessionSourceOptions(*registry);
        QVERIFY(!remembered.count("processing"));
        QCOMPARE(remembered.at("settings-dir"), (session_ + "/demo").toStdString());
        ImportFlightDialog again(nullptr, registry);
        QCOMPARE(again.framesEdit()->text(), session_ + "/flight.cu3s");
        QVERIFY(again.sessionBox()->isVisibleTo(&again));
        QCOMPARE(qobject_cast<QLineEdit*>(again.sessionOptionsForm()->field("settings-dir"))->text(),
                 session_ + "/demo");
    }

    // Without the Cuvis plugin a session cannot be read: the dialog says so when one is chosen, and Preview
    // is an error naming the plugin, with nothing to save.
    void sessionWithoutThePluginIsAnError() {
        ImportFlightDialog dialog(nullptr,
                                  std::make_shared<spectramap::PluginRegistry>(std::vector<fs::path>{}));
        QStringList errors;
        dialog.setErrorSink([&errors](const QString&, const QString& message) { errors << message; });
        fill(dialog, session_ + "/flight.cu3s", session_ + "/log.ulg", QString());
        QVERIFY(dialog.sessionBox()->isVisibleTo(&dialog));
        QCOMPARE(dialog.sessionOptionsForm()->rowCount(), 0);
        QVERIFY(dialog.sessionHintLabel()->text().contains("sources.cuvis"));
        QVERIFY(dialog.sessionHintLabel()->text().contains("not loaded"));
        QSignalSpy previewed(&dialog, &ImportFlightDialog::previewed);
        QVERIFY(dialog.preview());
        QTRY_VERIFY_WITH_TIMEOUT(previewed.count() == 1, kTimeoutMs);
        QVERIFY(!dialog.result().has_value());
        QCOMPARE(errors.size(), 1);
        QVERIFY2(errors.front().contains("flight.cu3s") && errors.front().contains("sources.cuvis"),
                 qPrintable(errors.front()));
        QCOMPARE(dialog.statusLabel()->text(), errors.front());
        QVERIFY(!dialog.saveButton()->isEnabled());
        QVERIFY(!dialog.save(dir_.filePath("nosession.json")));
        QVERIFY(!QFile::exists(dir_.filePath("nosession.json")));
        // A file that is neither: the same error as the CLI's.
        fill(dialog, session_ + "/log.ulg", session_ + "/log.ulg", QString());
        QVERIFY(!dialog.sessionBox()->isVisibleTo(&dialog));
        QVERIFY(dialog.preview());
        QTRY_VERIFY_WITH_TIMEOUT(previewed.count() == 2, kTimeoutMs);
        QVERIFY2(
            errors.back().contains("log.ulg: neither a folder of frames (with telemetry.csv) nor a camera "
                                   "session file (.cu3s)"),
            qPrintable(errors.back()));
    }

    // The dialog with its preview, for a person to look at (run under Xvfb by
    // gui.import-flight.screenshots.xvfb).
    void writesScreenshots() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        ImportFlightDialog* dialog = window.openImportFlightDialog();
        fill(*dialog, demo_ + "/frames", demo_ + "/log.ulg", demo_ + "/dem.tif");
        dialog->estimateOffsetButton()->setChecked(true);
        dialog->boresightSpins()[1]->setValue(0);
        dialog->logColumnsCombo()->setCurrentIndex(0);  // namedCsvColumns remembered named ones
        QSignalSpy previewed(dialog, &ImportFlightDialog::previewed);
        QVERIFY(dialog->preview());
        QVERIFY(previewed.wait(kTimeoutMs));
        QVERIFY(dialog->result().has_value());
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        QTest::qWait(200);
        const QDir out(SPECTRAMAP_GUI_SCREENSHOT_DIR);
        QVERIFY(dialog->grab().save(out.filePath("import_flight_preview.png")));
        // The named CSV columns (the DJI record's names as hints).
        dialog->logColumnsCombo()->setCurrentIndex(1);
        QTest::qWait(200);
        QVERIFY(dialog->grab().save(out.filePath("import_flight_csv_columns.png")));
        // A camera session: the Cuvis plugin's settings in the form, the preview of its frames.
        ImportFlightDialog session(nullptr, fakeCuvisRegistry());
        fill(session, session_ + "/flight.cu3s", session_ + "/log.ulg", QString());
        session.logColumnsCombo()->setCurrentIndex(0);
        qobject_cast<QLineEdit*>(session.sessionOptionsForm()->field("settings-dir"))
            ->setText(session_ + "/demo");
        QSignalSpy sessionPreviewed(&session, &ImportFlightDialog::previewed);
        session.show();
        QVERIFY(session.preview());
        QVERIFY(sessionPreviewed.wait(kTimeoutMs));
        QVERIFY(session.result().has_value());
        QVERIFY(QTest::qWaitForWindowExposed(&session));
        QTest::qWait(200);
        QVERIFY(session.grab().save(out.filePath("import_flight_session.png")));
    }

  private:
    // Preview clicked: a result whose clock offset was estimated from all `fixes` camera fixes, within 10 ms
    // of the truth.
    static void previewEstimatesTheOffset(ImportFlightDialog& dialog, const MainWindow& window, int fixes) {
        QSignalSpy previewed(&dialog, &ImportFlightDialog::previewed);
        QTest::mouseClick(dialog.previewButton(), Qt::LeftButton);
        QVERIFY(previewed.wait(kTimeoutMs));
        QVERIFY2(dialog.result().has_value(), qPrintable(window.lastError()));
        const spectramap::TimeOffsetEstimate& offset = dialog.result()->import.timeOffset;
        QVERIFY(offset.estimated);
        QVERIFY2(std::fabs(offset.offsetS - kTrueOffsetS) < 0.010,
                 qPrintable(QString::number(offset.offsetS, 'f', 4)));
        const QString text = dialog.offsetLabel()->text();
        QVERIFY2(text.startsWith("2.50") &&
                     text.contains(QString("estimated from %1 of %1 camera GPS fixes").arg(fixes)),
                 qPrintable(text));
    }

    // Map > Process Flight of the window's flight with this library: footprints on the map.
    static void processesTheFlight(MainWindow& window, const QString& library, int footprints) {
        QVERIFY(window.openLibrary(library));
        QSignalSpy processed(&window, &MainWindow::processingFinished);
        QVERIFY(window.processFlight());
        QVERIFY(processed.wait(kTimeoutMs));
        QVERIFY2(processed.front().at(1).toString().isEmpty(),
                 qPrintable(processed.front().at(1).toString()));
        QCOMPARE(static_cast<int>(window.processResult()->map.footprints().size()), footprints);
    }

    // What a person types: the paths (a DEM or none), the field of view the camera record lacks.
    static void fill(ImportFlightDialog& dialog, const QString& frames, const QString& log,
                     const QString& dem) {
        for (const auto& [edit, text] :
             {std::pair{dialog.framesEdit(), frames}, std::pair{dialog.logEdit(), log},
              std::pair{dialog.demEdit(), dem}}) {
            edit->clear();
            QTest::keyClicks(edit, text);
        }
        dialog.fovCheck()->setChecked(true);
        dialog.fovSpin()->setValue(35);
    }

    QTemporaryDir dir_;
    QString demo_;
    QString session_;  // make_import_case --session: flight.cu3s, log.ulg, demo/
};

QTEST_MAIN(ImportFlightTest)
#include "test_importflight.moc"
