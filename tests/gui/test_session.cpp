// The workstation's session as a field team meets it: opening another flight starts a new session (no old map,
// the flight's library), a path is opened by what it is, the status after processing and cancel tells the
// truth, and work that would be lost (an unexported map) is named before closing.
#include <QApplication>
#include <QMessageBox>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include "exportdialog.h"
#include "guitestsupport.h"
#include "mainwindow.h"
#include "mapcanvas.h"
#include "spectral/libraryjson.h"

using spectramap::gui::MainWindow;

using spectramap::test::pointInside;
using spectramap::test::runCli;

namespace {
constexpr int kTimeoutMs = 120000;


QString statusOf(const MainWindow& window) {
    return window.statusBar()->currentMessage();
}
}  // namespace

class SessionTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        spectramap::test::useTestSettings("SpectramapSessionTest");
        QVERIFY(flightA_.isValid() && flightB_.isValid());
        QVERIFY(runCli({"demo-data", "--out", flightA_.path(), "--frames", "6", "--size", "96x96"}));
        QVERIFY(runCli({"demo-data", "--out", flightB_.path(), "--frames", "2", "--size", "64x64", "--seed",
                        "7", "--bands", "60"}));
    }

    void openingAnotherFlightStartsANewSession() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openFlight(flightA_.path()), qPrintable(window.lastError()));
        QCOMPARE(window.libraryPath(), QFileInfo(flightA_.filePath("library.json")).absoluteFilePath());
        QSignalSpy done(&window, &MainWindow::processingFinished);
        QVERIFY(window.processFlight());
        QVERIFY(done.wait(kTimeoutMs));
        QVERIFY(window.processResult() && !window.processResult()->map.features().empty());

        QVERIFY2(window.openFlight(flightB_.path()), qPrintable(window.lastError()));
        // The previous flight's map is gone: nothing shown, nothing to export into the new flight's folder.
        QVERIFY(window.processResult() == nullptr);
        QVERIFY(window.mapCanvas()->scene().footprints.empty());
        QVERIFY(window.mapCanvas()->scene().features.empty());
        spectramap::gui::ExportChoice choice{spectramap::MapExportFormat::GeoPackage,
                                             flightB_.filePath("stale.gpkg"), {}};
        QVERIFY(!window.exportMap(choice));
        QVERIFY(!QFile::exists(choice.path));
        // The flight's own library, as --flight gives it.
        QCOMPARE(window.libraryPath(), QFileInfo(flightB_.filePath("library.json")).absoluteFilePath());
        QVERIFY(window.library() == spectramap::loadLibraryJson(flightB_.filePath("library.json").toStdString()));
        QCOMPARE(window.currentCube()->bands(), 60);
    }

    void aBrokenFlightKeepsTheSession() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY(window.openFlight(flightA_.path()));
        QTemporaryDir broken;
        QFile file(broken.filePath("flight.json"));
        QVERIFY(file.open(QIODevice::WriteOnly));
        file.write("{\"version\": 1, \"frames\": [");
        file.close();
        QVERIFY(!window.openFlight(broken.path()));
        QVERIFY(window.lastError().contains(broken.filePath("flight.json")));
        QCOMPARE(window.flight()->frames.size(), std::size_t(6));
    }

    void opensAPathByWhatItIs() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openPath(flightA_.path()), qPrintable(window.lastError()));  // a flight folder
        QVERIFY(window.flight().has_value());
        QVERIFY2(window.openPath(flightB_.filePath("flight.json")), qPrintable(window.lastError()));
        QCOMPARE(window.flight()->frames.size(), std::size_t(2));
        QVERIFY2(window.openPath(flightA_.filePath("library.json")), qPrintable(window.lastError()));
        QCOMPARE(window.libraryPath(), QFileInfo(flightA_.filePath("library.json")).absoluteFilePath());
        QVERIFY2(window.openPath(flightA_.filePath("frames/frame_001.hdr")), qPrintable(window.lastError()));
        QVERIFY(!window.flight().has_value());
        QCOMPARE(window.currentCube()->width(), 96);

        QTemporaryDir empty;
        QVERIFY(!window.openPath(empty.path()));
        QVERIFY2(window.lastError().contains(empty.path()) && window.lastError().contains("flight.json"),
                 qPrintable(window.lastError()));
        QVERIFY(!window.openPath(empty.filePath("missing.hdr")));
        QVERIFY(window.lastError().contains("missing.hdr"));
    }

    void theFinalStatusIsTheRunsOutcome() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFlight(flightA_.path()));
        for (int run = 0; run < 3; ++run) {
            QSignalSpy done(&window, &MainWindow::processingFinished);
            QVERIFY(window.processFlight());
            QVERIFY(done.wait(kTimeoutMs));
            QTest::qWait(100);  // any progress still queued must not overwrite the final status
            QVERIFY2(statusOf(window).startsWith("Processed 6 frame(s):"), qPrintable(statusOf(window)));
            QVERIFY(window.progressDialog() == nullptr);
        }
    }

    void cancelSaysSoAtOnceAndEndsWithTheFramesDone() {
        QTemporaryDir longFlight;
        QVERIFY(runCli({"demo-data", "--out", longFlight.path(), "--frames", "12", "--size", "160x160"}));
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY(window.openFlight(longFlight.path()));
        QSignalSpy done(&window, &MainWindow::processingFinished);
        QVERIFY(window.processFlight());
        QTRY_VERIFY_WITH_TIMEOUT(window.mapCanvas()->scene().footprints.size() >= 1, kTimeoutMs);
        auto* cancel = window.progressDialog()->findChild<QPushButton*>();
        QVERIFY(cancel);
        QTest::mouseClick(cancel, Qt::LeftButton);
        QVERIFY2(statusOf(window).startsWith("Canceling"), qPrintable(statusOf(window)));
        QVERIFY(done.wait(kTimeoutMs));
        QTest::qWait(100);
        QVERIFY2(statusOf(window).startsWith("Canceled after"), qPrintable(statusOf(window)));
        QVERIFY(!window.isProcessing());
        QVERIFY(window.processResult()->frames.size() < 12);
        // Ready for the next run straight away.
        QVERIFY(window.processFlight());
        QVERIFY(done.wait(kTimeoutMs));
    }

    void unexportedMapIsNamedBeforeClosing() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY(window.openFlight(flightA_.path()));
        QVERIFY(window.unsavedWork().isEmpty());
        QSignalSpy done(&window, &MainWindow::processingFinished);
        QVERIFY(window.processFlight());
        QVERIFY(done.wait(kTimeoutMs));
        QVERIFY2(window.unsavedWork().join("\n").contains("map"), qPrintable(window.unsavedWork().join("\n")));

        // Closing asks about the map; Cancel keeps the window.
        window.setDialogsEnabled(true);
        QString asked;
        QTimer::singleShot(200, [&asked] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                asked = box->text();
                box->button(QMessageBox::Cancel)->click();
            }
        });
        QVERIFY(!window.close());
        QVERIFY2(asked.contains("map") && asked.contains("not been exported"), qPrintable(asked));
        QVERIFY(window.isVisible());

        // Once exported, nothing is left to lose.
        QTemporaryDir dir;
        QVERIFY(window.exportMap({spectramap::MapExportFormat::GeoPackage, dir.filePath("m.gpkg"), {}}));
        QVERIFY(window.unsavedWork().isEmpty());
        window.setDialogsEnabled(false);
    }

  private:
    QTemporaryDir flightA_;
    QTemporaryDir flightB_;
};

QTEST_MAIN(SessionTest)
#include "test_session.moc"
