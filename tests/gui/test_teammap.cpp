// The team map in the workstation, driven as a person would: Map > Open Team Map on a store of three
// overlapping flights (the list, the areas per class, toggling flights, the latest and changes layers), and
// Map > Publish Flight of a processed flight into a fresh store, read back through core/store; bad stores
// end in an error dialog's text with no password in it.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <cmath>
#include <cstdlib>
#include <numeric>

#include "backgroundjob.h"
#include "classificationpanel.h"
#include "guitestsupport.h"
#include "mainwindow.h"
#include "mapcanvas.h"
#include "store/mapstore.h"
#include "storedialog.h"
#include "teammappanel.h"
#include "teammapview.h"

using spectramap::FlightRecord;
using spectramap::MapStore;
using spectramap::SemanticMap;
using spectramap::gui::MainWindow;
using spectramap::gui::MapSceneFeature;
using spectramap::test::pointInside;
using spectramap::test::runCli;

namespace {
constexpr int kTimeoutMs = 120000;
constexpr std::int64_t kDayMs = 86400000;

// The map with its first feature of class `className` given another class of the map: what a later flight
// over the same ground would see where that ground changed (the first feature when none has that class).
SemanticMap relabelled(const SemanticMap& map, const std::string& className) {
    std::vector<spectramap::MapFeature> features;
    for (const auto& entry : map.features()) features.push_back(entry.second);
    auto it = std::find_if(features.begin(), features.end(),
                           [&](const spectramap::MapFeature& f) { return f.className == className; });
    spectramap::MapFeature& f = it == features.end() ? features.front() : *it;
    for (const spectramap::MapClass& c : map.classes())
        if (c.name != f.className) {
            f.classId = c.classId;
            f.className = c.name;
            f.colour = c.colour;
            break;
        }
    return SemanticMap::restore(map.zone(), map.classes(), map.footprints(), std::move(features));
}

// Answers the next Store dialog as a person would: looks at it, types the store (and, for a publish, the
// flight id and name) and presses its OK button.
void answerStoreDialog(const QString& store, const QString& flightId = {}, const QString& name = {},
                       std::function<void(spectramap::gui::StoreDialog&)> look = {}) {
    QTimer::singleShot(100, [=] {
        auto* dialog = qobject_cast<spectramap::gui::StoreDialog*>(QApplication::activeModalWidget());
        QVERIFY(dialog != nullptr);
        if (look) look(*dialog);
        dialog->storeEdit()->setText(store);
        if (auto* id = dialog->findChild<QLineEdit*>("flightIdEdit"); id && !flightId.isEmpty())
            id->setText(flightId);
        if (auto* edit = dialog->findChild<QLineEdit*>("flightNameEdit"); edit && !name.isEmpty())
            edit->setText(name);
        dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    });
}

QAction* action(const MainWindow& window, const char* name) {
    return window.findChild<QAction*>(name);
}

std::size_t count(const std::vector<MapSceneFeature>& features, const QString& flightId) {
    return static_cast<std::size_t>(std::count_if(
        features.begin(), features.end(),
        [&](const MapSceneFeature& f) { return f.fill == Qt::SolidPattern && f.instanceLabel == flightId; }));
}

std::size_t hatched(const std::vector<MapSceneFeature>& features) {
    return static_cast<std::size_t>(
        std::count_if(features.begin(), features.end(),
                      [](const MapSceneFeature& f) { return f.fill != Qt::SolidPattern; }));
}

}  // namespace

class TeamMapTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        spectramap::test::useTestSettings("SpectramapTeamMapTest");
        QVERIFY(dir_.isValid());
        QVERIFY(runCli({"demo-data", "--out", dir_.filePath("demo"), "--frames", "6", "--size", "64x64",
                        "--bands", "40"}));
        // The demo flight processed once in the workstation; three flights made of it: Monday's, Tuesday's
        // with one field changed, Wednesday's with another (same ground, a day apart each).
        MainWindow window;
        window.setDialogsEnabled(false);
        processDemo(window);
        map_ = std::make_shared<SemanticMap>(window.processResult()->map);
        QVERIFY(map_->features().size() >= 3);
        store_ = dir_.filePath("team.gpkg");
        const std::unique_ptr<MapStore> store = MapStore::open(store_.toStdString());
        const SemanticMap tuesday = relabelled(*map_, "water");
        const SemanticMap wednesday = relabelled(tuesday, "wood pile");
        const std::vector<std::pair<std::string, const SemanticMap*>> flights{
            {"mon", map_.get()}, {"tue", &tuesday}, {"wed", &wednesday}};
        for (std::size_t k = 0; k < flights.size(); ++k) {
            FlightRecord record = spectramap::recordForMap(*flights[k].second, flights[k].first,
                                                           "Field day " + std::to_string(k + 1));
            record.startUtcMs += static_cast<std::int64_t>(k) * kDayMs;
            record.endUtcMs += static_cast<std::int64_t>(k) * kDayMs;
            record.classifier = "classifiers.sam";
            store->publishFlight(record, *flights[k].second);
        }
    }

    void showsTheFlightsOfAStoreAndTogglesThem() {
        MainWindow window;
        showTeamMap(window);
        QCOMPARE(window.centralTabs()->currentWidget(), window.teamMapCanvas());

        // The list: every flight, oldest first, with what the store says of it.
        const std::unique_ptr<MapStore> store = MapStore::open(store_.toStdString());
        const std::vector<spectramap::FlightSummary> expected = store->listFlights();
        auto* panel = window.teamMapPanel();
        QTableWidget* table = panel->flightTable();
        QCOMPARE(table->rowCount(), 3);
        const auto& flights = panel->data().flights;
        for (int row = 0; row < 3; ++row) {
            const spectramap::FlightSummary& s = expected[row];
            QCOMPARE(table->item(row, 1)->text(), QString::fromStdString(s.record.flightId));
            QCOMPARE(table->item(row, 2)->text(), QString::fromStdString(s.record.name));
            QCOMPARE(table->item(row, 4)->text(), QString::number(s.record.frameCount));
            QCOMPARE(table->item(row, 5)->text(), QString("classifiers.sam"));
            QCOMPARE(table->item(row, 0)->checkState(), Qt::Checked);
            QCOMPARE(flights[row].classAreasM2.size(), s.classAreasM2.size());
            for (const auto& [name, areaM2] : flights[row].classAreasM2) {
                QVERIFY(std::abs(areaM2 - s.classAreasM2.at(name.toStdString())) < 1e-6);
                QVERIFY2(
                    table->item(row, 6)->text().contains(QString("%1 %2").arg(name).arg(areaM2, 0, 'f', 1)),
                    qPrintable(table->item(row, 6)->text()));
            }
        }
        QCOMPARE(table->item(0, 1)->text(), QString("mon"));
        QVERIFY(table->item(0, 3)->text().contains(" – "));

        // The canvas: every flight's features and footprints.
        auto* canvas = window.teamMapCanvas();
        const std::size_t perFlight = map_->features().size();
        QCOMPARE(canvas->scene().features.size(), 3 * perFlight);
        QCOMPARE(canvas->scene().footprints.size(), 3 * map_->footprints().size());
        QCOMPARE(count(canvas->scene().features, "tue"), perFlight);
        const int reads = window.teamMap()->readJob()->ticket();

        // Tuesday unchecked: its features leave the canvas, the others stay; checked again: back.
        table->item(1, 0)->setCheckState(Qt::Unchecked);
        QCOMPARE(count(canvas->scene().features, "tue"), std::size_t(0));
        QCOMPARE(count(canvas->scene().features, "mon"), perFlight);
        QCOMPARE(canvas->scene().features.size(), 2 * perFlight);
        QCOMPARE(canvas->scene().footprints.size(), 2 * map_->footprints().size());
        panel->footprintsBox()->click();
        QCOMPARE(canvas->scene().footprints.size(), std::size_t(0));
        panel->footprintsBox()->click();
        table->item(1, 0)->setCheckState(Qt::Checked);
        QCOMPARE(count(canvas->scene().features, "tue"), perFlight);

        // Only the latest layer: its parts, all Wednesday's (the newest covers the same ground), with the
        // store's latest areas per class in the legend.
        for (const char* id : {"mon", "tue", "wed"}) panel->setFlightShown(id, false);
        QCOMPARE(canvas->scene().features.size(), std::size_t(0));
        panel->latestBox()->click();
        const spectramap::StoreContents contents = store->readContents();
        QCOMPARE(canvas->scene().features.size(), contents.latest.size());
        QCOMPARE(count(canvas->scene().features, "wed"), contents.latest.size());
        const std::map<std::string, double> latestAreas = store->latestClassAreasM2();
        for (const auto& c : canvas->scene().classes)
            QVERIFY2(std::abs(c.areaM2 - latestAreas.at(c.name.toStdString())) < 1e-6, qPrintable(c.name));

        // The changes: hatched, one per stored transition, named from -> to with the area in the legend and
        // the tooltip.
        panel->latestBox()->click();
        panel->changesBox()->click();
        QVERIFY(!contents.changes.empty());
        QCOMPARE(hatched(canvas->scene().features), contents.changes.size());
        QCOMPARE(panel->changeTable()->rowCount(), static_cast<int>(contents.changes.size()));
        const spectramap::ClassChange& first = contents.changes.front();
        const QString transition = QString::fromStdString(first.fromClass + " → " + first.toClass);
        const auto legend = std::find_if(canvas->scene().classes.begin(), canvas->scene().classes.end(),
                                         [&](const auto& c) { return c.name == transition; });
        QVERIFY2(legend != canvas->scene().classes.end(), qPrintable(transition));
        QCOMPARE(legend->fill, Qt::BDiagPattern);
        const MapSceneFeature& change = canvas->scene().features.front();
        const QString tip = panel->describeAt(pointInside(change));
        QVERIFY2(tip.contains(change.className) && tip.contains(" → ") &&
                     tip.contains(QString::number(change.areaM2, 'f', 1)),
                 qPrintable(tip));
        QTest::mouseMove(canvas, canvas->toWidget(pointInside(change)).toPoint());
        QTRY_COMPARE(canvas->toolTip(), tip);

        // None of the toggling read the store again.
        QCOMPARE(window.teamMap()->readJob()->ticket(), reads);
    }

    void publishesTheProcessedFlightIntoAStore() {
        {
            // Nothing processed yet: a clear refusal.
            MainWindow empty;
            empty.setDialogsEnabled(false);
            QVERIFY(!empty.publishFlight(dir_.filePath("fresh/team.gpkg")));
            QVERIFY2(empty.lastError().contains("Process a flight first"), qPrintable(empty.lastError()));
        }
        MainWindow window;
        window.setDialogsEnabled(false);
        processDemo(window);

        QVERIFY(QDir(dir_.path()).mkpath("fresh"));
        const QString fresh = dir_.filePath("fresh/team.gpkg");
        const QString defaultId = window.defaultFlightId();
        QCOMPARE(defaultId, QString::fromStdString(window.flight()->name));  // as process --publish takes it
        // Map > Publish Flight...: the dialog offers the flight's name as id and name.
        QString offeredId;
        answerStoreDialog(fresh, "demo-1", "Demo north", [&](spectramap::gui::StoreDialog& dialog) {
            offeredId = dialog.findChild<QLineEdit*>("flightIdEdit")->text();
        });
        action(window, "publishFlightAction")->trigger();
        QCOMPARE(offeredId, defaultId);
        QVERIFY(window.teamMap()->waitForIdle(kTimeoutMs));
        QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
        QVERIFY2(window.statusBar()->currentMessage().startsWith("Published flight demo-1"),
                 qPrintable(window.statusBar()->currentMessage()));
        {
            const std::unique_ptr<MapStore> store = MapStore::open(fresh.toStdString());
            const auto flights = store->listFlights();
            QCOMPARE(flights.size(), std::size_t(1));
            QCOMPARE(flights[0].record.flightId, std::string("demo-1"));
            QCOMPARE(flights[0].record.name, std::string("Demo north"));
            QCOMPARE(flights[0].featureCount,
                     static_cast<int>(window.processResult()->map.features().size()));
            QCOMPARE(flights[0].record.frameCount, 6);
            QCOMPARE(flights[0].record.classifier, window.classificationPanel()->classifierId());
        }

        // With that store open, a second publish shows on the team map without opening it again.
        QVERIFY(window.openTeamMap(fresh));
        QVERIFY(window.teamMap()->waitForIdle(kTimeoutMs));
        QCOMPARE(window.teamMapPanel()->flightTable()->rowCount(), 1);
        window.teamMapPanel()->setFlightShown("demo-1", false);
        QVERIFY(window.publishFlight(fresh, "demo-2"));
        QVERIFY(!window.publishFlight(fresh, "demo-3"));  // one publish at a time
        QVERIFY2(window.lastError().contains("being published"), qPrintable(window.lastError()));
        QVERIFY(window.teamMap()->waitForIdle(kTimeoutMs));
        QTRY_COMPARE_WITH_TIMEOUT(window.teamMapPanel()->flightTable()->rowCount(), 2, kTimeoutMs);
        QVERIFY(window.teamMap()->waitForIdle(kTimeoutMs));
        QCOMPARE(window.teamMapPanel()->flightTable()->item(0, 1)->text(), QString("demo-1"));
        QCOMPARE(window.teamMapPanel()->flightTable()->item(1, 1)->text(), QString("demo-2"));
        QCOMPARE(window.teamMapPanel()->flightTable()->item(1, 2)->text(), QString("demo-2"));  // name = id
        // Read again, the flight the user unchecked stays unchecked; the new one shows.
        QCOMPARE(window.teamMapPanel()->flightTable()->item(0, 0)->checkState(), Qt::Unchecked);
        QCOMPARE(window.teamMapPanel()->flightTable()->item(1, 0)->checkState(), Qt::Checked);
        QCOMPARE(window.teamMapCanvas()->scene().features.size(),
                 window.processResult()->map.features().size());

        // Bad stores: each an error with the store named, never a crash.
        const auto failsWith = [&](bool publish, const QString& store, const QString& text) {
            const bool started = publish ? window.publishFlight(store, "demo-3") : window.openTeamMap(store);
            if (started) QVERIFY(window.teamMap()->waitForIdle(kTimeoutMs));
            QVERIFY2(window.lastError().contains(text), qPrintable(window.lastError()));
        };
        failsWith(true, dir_.filePath("no/such/folder/team.gpkg"), "does not exist");
        QFile text(dir_.filePath("notes.gpkg"));
        QVERIFY(text.open(QIODevice::WriteOnly));
        text.write("field notes, not a GeoPackage\n");
        text.close();
        failsWith(true, text.fileName(), "not a GeoPackage");
        failsWith(false, text.fileName(), "not a GeoPackage");
        failsWith(false, dir_.filePath("missing.gpkg"), "no such map store");
        failsWith(false, "", "Give a store");
        // A server that is not there: the password in the string never reaches the message.
        failsWith(false, "PG:host=127.0.0.1 port=1 dbname=team user=field password=hunter2", "password=***");
        QVERIFY(!window.lastError().contains("hunter2"));
        // Through the dialog: the store it remembers for next time is the last one without a password.
        answerStoreDialog("PG:host=127.0.0.1 port=1 dbname=team password=hunter2");
        action(window, "openTeamMapAction")->trigger();
        QVERIFY(window.teamMap()->waitForIdle(kTimeoutMs));
        QVERIFY(window.lastError().contains("password=***") && !window.lastError().contains("hunter2"));
        QCOMPARE(QSettings().value("teamMap/store").toString(), fresh);
        failsWith(true, "PG:host=127.0.0.1 port=1 dbname=team password='s3cret word'", "password=***");
        QVERIFY(!window.lastError().contains("s3cret"));
        QVERIFY(!window.statusBar()->currentMessage().contains("s3cret"));
        // The store published before is whole.
        QCOMPARE(MapStore::open(fresh.toStdString())->listFlights().size(), std::size_t(2));
    }

    // PostGIS in the throw-away cluster gui.teammap.postgis starts (skipped elsewhere).
    void publishesAndShowsAPostGisStore() {
        if (qEnvironmentVariable("SPECTRAMAP_TEST_POSTGIS") != "1")
            QSKIP("no PostgreSQL here: gui.teammap.postgis runs this inside pg_virtualenv");
        const QString store = "PG:dbname=" + qEnvironmentVariable("PGDATABASE");
        MainWindow window;
        window.setDialogsEnabled(false);
        processDemo(window);
        QVERIFY(window.publishFlight(store, "pg-1"));
        QVERIFY(window.teamMap()->waitForIdle(kTimeoutMs));
        QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
        QVERIFY(window.openTeamMap(store));
        QVERIFY(window.teamMap()->waitForIdle(kTimeoutMs));
        QCOMPARE(window.teamMapPanel()->flightTable()->rowCount(), 1);
        QCOMPARE(window.teamMapCanvas()->scene().features.size(),
                 window.processResult()->map.features().size());
        // A wrong password in the string: refused by the server, the message without it.
        const QString password = qEnvironmentVariable("PGPASSWORD");
        QVERIFY(!window.openTeamMap(store + " password=wrong" + password) ||
                window.teamMap()->waitForIdle(kTimeoutMs));
        QVERIFY2(window.lastError().contains("password=***"), qPrintable(window.lastError()));
        QVERIFY(!password.isEmpty() && !window.lastError().contains(password));
    }

    // The team map on the canvas for a person to look at (gui.teammap.screenshots.xvfb runs it on Xvfb).
    void writesScreenshots() {
        MainWindow window;
        showTeamMap(window);
        window.teamMapPanel()->setFlightShown("mon", false);
        window.teamMapPanel()->changesBox()->click();
        QTest::qWait(200);
        const QDir out(SPECTRAMAP_GUI_SCREENSHOT_DIR);
        QVERIFY(window.grab().save(out.filePath("team-map-workstation.png")));
        QVERIFY(window.teamMapCanvas()->grab().save(out.filePath("team-map-canvas.png")));
    }

  private:
    // The window shown with the three flights' store opened through Map > Open Team Map.
    void showTeamMap(MainWindow& window) {
        window.setDialogsEnabled(false);
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        answerStoreDialog(store_);  // Map > Open Team Map...
        action(window, "openTeamMapAction")->trigger();
        QVERIFY(window.teamMap()->waitForIdle(kTimeoutMs));
        QVERIFY2(window.lastError().isEmpty(), qPrintable(window.lastError()));
    }

    void processDemo(MainWindow& window) {
        QVERIFY2(window.openFlight(dir_.filePath("demo")), qPrintable(window.lastError()));
        QSignalSpy done(&window, &MainWindow::processingFinished);
        QVERIFY2(window.processFlight(), qPrintable(window.lastError()));
        QVERIFY(done.wait(kTimeoutMs));
        QVERIFY(window.processResult() && !window.processResult()->map.features().empty());
    }

    QTemporaryDir dir_;
    QString store_;
    std::shared_ptr<SemanticMap> map_;
};

QTEST_MAIN(TeamMapTest)
#include "test_teammap.moc"
