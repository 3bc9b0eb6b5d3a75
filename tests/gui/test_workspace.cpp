// The session state and the work off the GUI thread: the Workspace (state, and its session JSON read back,
// old files included), the BackgroundJob (newest result only, cancel, drop, errors, progress) and opening
// user files off the GUI thread (the event loop keeps running while a file is slow, a superseded open is
// dropped, a FIFO is refused at once).
#include <QDir>
#include <QElapsedTimer>
#include <QProgressDialog>
#include <QSemaphore>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <sys/stat.h>

#include <atomic>
#include <thread>

#include "backgroundjob.h"
#include "classificationpanel.h"
#include "guitestsupport.h"
#include "imageview.h"
#include "librarydocument.h"
#include "mainwindow.h"
#include "util/error.h"
#include "workspace.h"

using namespace spectramap;
using namespace spectramap::gui;

namespace {
std::shared_ptr<const Cube> smallCube(int width, int height) {
    return std::make_shared<const Cube>(height, width, 4, SampleType::Float32);
}

// Counts paint events of a widget: proof that the window was drawn while something else went on.
class PaintCounter : public QObject {
  public:
    int paints = 0;
    bool eventFilter(QObject*, QEvent* event) override {
        if (event->type() == QEvent::Paint) ++paints;
        return false;
    }
};
}  // namespace

class WorkspaceTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        test::useTestSettings("SpectramapWorkspaceTest");
        qputenv("SPECTRAMAP_AUTOSAVE_DIR", QDir(autosave_.path()).absolutePath().toUtf8());
        QVERIFY(test::runCli({"demo-data", "--out", demo_.path(), "--frames", "2", "--size", "48x48"}));
        const QDir frames(demo_.filePath("frames"));
        const QStringList headers = frames.entryList({"*.hdr"}, QDir::Files, QDir::Name);
        QVERIFY2(headers.size() >= 2, qPrintable(headers.join(",")));
        cubeA_ = frames.filePath(headers[0]);
        cubeB_ = frames.filePath(headers[1]);
    }

    void workspaceKeepsTheSessionState() {
        Workspace workspace;
        QSignalSpy changed(&workspace, &Workspace::sessionChanged);
        const auto cube = smallCube(8, 6);
        workspace.setCube(cube, "/data/a.hdr", "a.hdr", -1);
        QCOMPARE(workspace.cube(), cube);
        QVERIFY(workspace.setPickedPixel(QPoint(7, 5)));
        QVERIFY(!workspace.setPickedPixel(QPoint(8, 0)));  // outside the cube: refused, the pick stays
        QCOMPARE(*workspace.pickedPixel(), QPoint(7, 5));

        ClassificationOutcome outcome;
        outcome.cube = smallCube(8, 6);  // another cube: a stale result
        QVERIFY(!workspace.setClassification(outcome));
        QVERIFY(!workspace.classification());
        outcome.cube = cube;
        QVERIFY(workspace.setClassification(outcome));
        QVERIFY(workspace.classification());

        // A new cube: the pick and the classification belonged to the old one.
        workspace.setCube(smallCube(4, 4), "/data/b.hdr", "b.hdr", -1);
        QVERIFY(!workspace.pickedPixel());
        QVERIFY(!workspace.classification());

        // A live frame keeps a pick that still lies on it.
        QVERIFY(workspace.setPickedPixel(QPoint(3, 3)));
        workspace.setLiveCube(smallCube(10, 10), 4);
        QCOMPARE(*workspace.pickedPixel(), QPoint(3, 3));
        workspace.setLiveCube(smallCube(2, 2), 5);
        QVERIFY(!workspace.pickedPixel());

        auto result = std::make_shared<ProcessResult>(ProcessResult{SemanticMap(UtmZone{32, true})});
        workspace.setMap(result, "classifiers.sid");
        QCOMPARE(workspace.mapClassifierId(), std::string("classifiers.sid"));
        QVERIFY(!workspace.isMapUnexported());  // an empty map is nothing to lose
        QVERIFY(workspace.map());
        workspace.clearMap();
        QVERIFY(!workspace.map());
        QVERIFY(changed.count() >= 3);
        QVERIFY(changed.last().at(0).toBool());  // the map changed: the autosave writes it again
    }

    void sessionJsonRoundTrips() {
        Workspace workspace;
        workspace.setCube(smallCube(4, 4), "/data/lone.hdr", "lone.hdr", -1);
        ClassificationSettings settings;
        settings.pipeline.classify.classifierId = "classifiers.scm";
        settings.pipeline.classify.threshold = 0.12;
        settings.thresholdDisplay = 0.12;
        settings.pipeline.classify.classThresholds = {{2, 0.05}, {7, 0.3}};
        settings.pipeline.segment.minAreaM2 = 1.5;
        settings.pipeline.segment.majorityPx = 3;
        settings.pipeline.segment.approximation = ApproximationMethod::DouglasPeucker;
        settings.pipeline.segment.tolerancePx = 3.5;
        workspace.setClassificationSettings(settings);
        QCOMPARE(workspace.classificationSettings(), settings);

        const QJsonObject json = workspace.sessionJson();
        QCOMPARE(json.value("classifier").toString(), QString("classifiers.scm"));
        const SessionFile file = SessionFile::fromJson(json);
        QCOMPARE(file.cubePath, QString("/data/lone.hdr"));
        QVERIFY(file.flightPath.isEmpty());
        QCOMPARE(file.settings.pipeline.classify.classifierId, settings.pipeline.classify.classifierId);
        QCOMPARE(file.settings.thresholdDisplay, settings.thresholdDisplay);
        QCOMPARE(file.settings.pipeline.classify.classThresholds, settings.pipeline.classify.classThresholds);
        QCOMPARE(file.settings.pipeline.segment.minAreaM2, settings.pipeline.segment.minAreaM2);
        QVERIFY(file.settings.pipeline.segment.approximation == settings.pipeline.segment.approximation);
        QCOMPARE(file.settings.pipeline.segment.tolerancePx, settings.pipeline.segment.tolerancePx);
        QVERIFY2(file.settings == settings,
                 "the whole value round-trips (threshold, heading, keep going too)");

        // Exact boundaries survive too (nullopt is not "missing").
        settings.pipeline.segment.approximation.reset();
        QJsonObject exact;
        settings.writeJson(exact);
        QVERIFY(!SessionFile::fromJson(exact).settings.pipeline.segment.approximation);
    }

    void oldSessionFilesNameTheMeasure() {
        QJsonObject old;
        old["classifier"] = "sam";
        QCOMPARE(SessionFile::fromJson(old).settings.pipeline.classify.classifierId,
                 std::string("classifiers.sam"));
        QJsonObject older;
        older["measure"] = "SID";
        QCOMPARE(SessionFile::fromJson(older).settings.pipeline.classify.classifierId,
                 std::string("classifiers.sid"));
        QJsonObject plugin;
        plugin["classifier"] = "classifiers.chebyshev";  // any plugin id is kept as it is
        QCOMPARE(SessionFile::fromJson(plugin).settings.pipeline.classify.classifierId,
                 std::string("classifiers.chebyshev"));
    }

    // The approximation is stored by its name (as the CLI's --approx); files with the old codes still read.
    void sessionFilesNameTheApproximation() {
        spectramap::gui::ClassificationSettings settings;
        settings.pipeline.segment.approximation = spectramap::ApproximationMethod::DouglasPeucker;
        QJsonObject written;
        settings.writeJson(written);
        QCOMPARE(written.value("approximation").toString(), QString("dp"));
        settings.pipeline.segment.approximation.reset();
        settings.writeJson(written);
        QCOMPARE(written.value("approximation").toString(), QString("none"));
        QJsonObject named;
        named["approximation"] = "dp";
        QCOMPARE(SessionFile::fromJson(named).settings.pipeline.segment.approximation,
                 std::optional(spectramap::ApproximationMethod::DouglasPeucker));
        QJsonObject coded;
        coded["approximation"] = 0;
        QCOMPARE(SessionFile::fromJson(coded).settings.pipeline.segment.approximation, std::nullopt);
        coded["approximation"] = 2;
        QCOMPARE(SessionFile::fromJson(coded).settings.pipeline.segment.approximation,
                 std::optional(spectramap::ApproximationMethod::DouglasPeucker));
        QJsonObject unknown;
        unknown["approximation"] = "spline";  // not a choice: the default stays
        QCOMPARE(SessionFile::fromJson(unknown).settings.pipeline.segment.approximation,
                 std::optional(spectramap::ApproximationMethod::Thickness));
    }

    void panelSettingsRoundTrip() {
        MainWindow window;
        window.setDialogsEnabled(false);
        ClassificationPanel* panel = window.classificationPanel();
        QSignalSpy changed(panel, &ClassificationPanel::settingsChanged);
        ClassificationSettings s = panel->settings();
        QCOMPARE(s.pipeline.classify.classifierId, std::string("classifiers.sam"));
        s.pipeline.classify.classifierId = "classifiers.euclidean";
        s.pipeline.segment.minAreaM2 = 2.5;
        s.pipeline.segment.majorityPx = 5;
        s.pipeline.segment.tolerancePx = 4;
        s.pipeline.segment.approximation = ApproximationMethod::DouglasPeucker;
        panel->setSettings(s);
        QVERIFY(changed.count() > 0);
        const ClassificationSettings back = panel->settings();
        QCOMPARE(back.pipeline.classify.classifierId, s.pipeline.classify.classifierId);
        QCOMPARE(back.pipeline.segment.minAreaM2, 2.5);
        QCOMPARE(back.pipeline.segment.majorityPx, 5);
        QCOMPARE(back.pipeline.segment.tolerancePx, 4.0);
        QVERIFY(back.pipeline.segment.approximation == s.pipeline.segment.approximation);
        // The workspace follows the panel (what the autosave writes).
        QCOMPARE(window.workspace()->classificationSettings().pipeline.classify.classifierId,
                 s.pipeline.classify.classifierId);
    }

    void jobDeliversOnlyTheNewestResult() {
        BackgroundJob job;
        QSemaphore releaseFirst;
        QStringList delivered;
        const int first = job.start(
            [&releaseFirst](JobContext&) {
                releaseFirst.acquire();
                return QString("first");
            },
            [&delivered](const QString& v) { delivered << v; });
        const int second = job.start([](JobContext&) { return QString("second"); },
                                     [&delivered](const QString& v) { delivered << v; });
        QVERIFY(!job.isCurrent(first));
        QVERIFY(job.waitFor(second));
        releaseFirst.release();
        QTest::qWait(100);  // the first run ends now: its result must not arrive
        QCOMPARE(delivered, QStringList{"second"});
        QVERIFY(!job.isRunning());
    }

    void jobCancelDropAndErrors() {
        BackgroundJob job;
        QStringList failures;
        bool delivered = false;
        // An error is handed to the failure callback with its text.
        int ticket = job.start([](JobContext&) -> int { throw Error("/data/x.hdr: is a FIFO"); },
                               [&delivered](int) { delivered = true; },
                               [&failures](const QString& m) { failures << m; });
        QVERIFY(!job.waitFor(ticket) || !failures.isEmpty());
        QCOMPARE(failures, QStringList{"/data/x.hdr: is a FIFO"});
        QVERIFY(!delivered);

        // Cancel: a work that stops with Canceled hands back nothing.
        QSignalSpy finished(&job, &BackgroundJob::finished);
        ticket = job.start(
            [](JobContext& context) -> int {
                while (true) {
                    throwIfCanceled(&context.feedback());
                    std::this_thread::sleep_for(std::chrono::milliseconds(5));
                }
            },
            [&delivered](int) { delivered = true; });
        QTimer::singleShot(50, &job, [&job] { job.cancel(); });
        QVERIFY(!job.waitFor(ticket));
        QVERIFY(!delivered);
        QCOMPARE(finished.count(), 1);
        QCOMPARE(finished.last().at(1).toBool(), false);

        // Cancel of a work that returns what it has (a partial map): that is delivered.
        int partial = -1;
        ticket = job.start(
            [](JobContext& context) {
                int frames = 0;
                while (!context.isCanceled()) {
                    ++frames;
                    std::this_thread::sleep_for(std::chrono::milliseconds(5));
                }
                return frames;
            },
            [&partial](int frames) { partial = frames; });
        QTimer::singleShot(50, &job, [&job] { job.cancel(); });
        QVERIFY(job.waitFor(ticket));
        QVERIFY(partial > 0);

        // Drop: the result of a work that finishes normally is not delivered.
        QSemaphore release;
        ticket = job.start(
            [&release](JobContext&) {
                release.acquire();
                return 1;
            },
            [&delivered](int) { delivered = true; });
        job.drop();
        QVERIFY(!job.isRunning());
        release.release();
        QTest::qWait(100);
        QVERIFY(!delivered);
    }

    void jobReportsProgressAndIntermediateResults() {
        BackgroundJob job;
        QSignalSpy progress(&job, &BackgroundJob::progressChanged);
        QList<int> posted;
        const int ticket = job.start(
            [&posted](JobContext& context) {
                context.feedback().setProgress(50);
                for (int i = 0; i < 3; ++i) context.post([&posted, i] { posted << i; });
                return 0;
            },
            [](int) {});
        QVERIFY(job.waitFor(ticket));
        QTRY_COMPARE(progress.count(), 1);
        QCOMPARE(progress.first().at(0).toDouble(), 50.0);
        QCOMPARE(posted, (QList<int>{0, 1, 2}));
    }

    // The window is drawn and timers fire while a file takes seconds to read; the cube arrives afterwards.
    void slowOpenKeepsTheWindowResponsive() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        PaintCounter painter;
        window.imageView()->viewport()->installEventFilter(&painter);
        std::atomic<bool> reading{false};
        window.setOpenHookForTests([&reading](const QString&) {
            reading = true;
            std::this_thread::sleep_for(std::chrono::milliseconds(1500));
        });
        int ticks = 0, ticksWhileReading = 0;
        bool progressShown = false;
        QTimer timer;
        timer.setInterval(20);
        connect(&timer, &QTimer::timeout, &window, [&] {
            ++ticks;
            if (reading && !window.currentCube()) ++ticksWhileReading;
            for (QProgressDialog* dialog : window.findChildren<QProgressDialog*>())
                if (dialog->isVisible() && dialog->labelText().startsWith("Opening")) progressShown = true;
            window.imageView()->viewport()->update();
        });
        timer.start();
        QElapsedTimer clock;
        clock.start();
        QVERIFY2(window.openCube(cubeA_), qPrintable(window.lastError()));
        QVERIFY(clock.elapsed() >= 1400);
        QVERIFY(window.currentCube() != nullptr);  // the result arrived after the wait
        QVERIFY2(ticksWhileReading >= 20, qPrintable(QString::number(ticksWhileReading)));
        QVERIFY2(painter.paints >= 5, qPrintable(QString::number(painter.paints)));
        QVERIFY(progressShown);  // a slow open says what it waits for, with Cancel
    }

    // The user opens another cube while the first is still being read: the first one's result is dropped.
    void supersededOpenIsDropped() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QSemaphore releaseA;
        const QString a = cubeA_;
        window.setOpenHookForTests([&releaseA, a](const QString& path) {
            if (path == a) releaseA.acquire();
        });
        bool openedB = false;
        QTimer::singleShot(100, &window, [&] {
            openedB = window.openCube(cubeB_);
            releaseA.release();  // A's read ends only after B is shown
        });
        QVERIFY(!window.openCube(cubeA_));
        QVERIFY(window.lastError().isEmpty());  // superseded is not an error
        QVERIFY(openedB);
        QTest::qWait(200);  // A's read has ended by now; its cube must not replace B's
        QCOMPARE(window.workspace()->cubePath(), cubeB_);
    }

    void canceledOpenShowsNothing() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QSemaphore release;
        window.setOpenHookForTests([&release](const QString&) { release.acquire(); });
        QTimer::singleShot(100, &window, [&] {
            QVERIFY(window.isOpening());
            window.cancelOpening();
            release.release();
        });
        QVERIFY(!window.openCube(cubeA_));
        QTest::qWait(100);
        QVERIFY(!window.currentCube());
        QVERIFY(!window.isOpening());
    }

    // A FIFO (a cube's header, a flight, a library) is refused before open(), which would block for ever,
    // and the error arrives in the usual dialog.
    void fifoIsRefusedWithoutBlocking() {
        QTemporaryDir dir;
        const QString fifo = dir.filePath("cube.hdr");
        QCOMPARE(::mkfifo(fifo.toLocal8Bit().constData(), 0600), 0);
        MainWindow window;
        window.setDialogsEnabled(false);
        QElapsedTimer clock;
        clock.start();
        QVERIFY(!window.openCube(fifo));
        QVERIFY2(window.lastError().contains("FIFO"), qPrintable(window.lastError()));
        QVERIFY(!window.openFlight(fifo));
        QVERIFY2(window.lastError().contains("FIFO"), qPrintable(window.lastError()));
        QVERIFY(!window.importLibrary(fifo));
        QVERIFY2(window.lastError().contains("FIFO"), qPrintable(window.lastError()));
        const QString fifoJson = dir.filePath("flight.json");  // openPath reads a JSON file's head to tell
        QCOMPARE(::mkfifo(fifoJson.toLocal8Bit().constData(), 0600), 0);  // a flight from a library
        QVERIFY(!window.openPath(fifoJson));
        QVERIFY(!window.lastError().isEmpty());
        QVERIFY(clock.elapsed() < 10000);
        QVERIFY(!window.isOpening());
    }

  private:
    QTemporaryDir demo_;
    QTemporaryDir autosave_;
    QString cubeA_, cubeB_;
};

QTEST_MAIN(WorkspaceTest)
#include "test_workspace.moc"
