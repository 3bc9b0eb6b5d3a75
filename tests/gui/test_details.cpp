// The rough edges a user of ENVI or QGIS notices, each as a person would meet it: New Library, the Delete key,
// a toolbar that stays put, shortcuts, per-class threshold fields that follow the global one, a threshold
// slider fine enough near the useful range, position readouts that belong to their tab, the feature dock's
// rows and the mean score's unit, frame labels that do not pile up.
#include <QAction>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QListWidget>
#include <QProcess>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QToolBar>
#include <QUndoStack>
#include <QtTest>

#include <cmath>

#include "classificationpanel.h"
#include "classthresholdtable.h"
#include "imageview.h"
#include "librarydocument.h"
#include "guitestsupport.h"
#include "mainwindow.h"
#include "mapcanvas.h"

using spectramap::gui::MainWindow;

using spectramap::test::pointInside;
using spectramap::test::runCli;

namespace {
constexpr int kTimeoutMs = 120000;



QAction* actionNamed(QWidget* window, const QString& text) {
    for (QAction* a : window->findChildren<QAction*>())
        if (a->text() == text) return a;
    return nullptr;
}
}  // namespace

class DetailsTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        spectramap::test::useTestSettings("SpectramapDetailsTest");
        QVERIFY(flight_.isValid());
        QVERIFY(runCli({"demo-data", "--out", flight_.path(), "--frames", "3", "--size", "80x80"}));
    }

    void newLibraryAndTheDeleteKey() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));  // shortcuts reach the active window only
        QVERIFY(window.openFlight(flight_.path()));
        const std::size_t classes = window.library().size();
        QVERIFY(classes >= 3);
        QListWidget* list = window.libraryList();
        list->setFocus();
        list->setCurrentRow(0);
        const std::string first = window.library().classes().front().name;
        QTest::keyClick(list, Qt::Key_Delete);
        QCOMPARE(window.library().size(), classes - 1);
        QVERIFY(window.library().findByName(first) == nullptr);
        window.libraryDocument()->undoStack()->undo();
        QCOMPARE(window.library().size(), classes);

        QVERIFY(window.newLibrary());
        QVERIFY(window.library().empty());
        QVERIFY(window.libraryPath().isEmpty());
    }

    void toolbarKeepsItsWidthAsTheUndoTextChanges() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFlight(flight_.path()));
        auto* toolbar = window.findChild<QToolBar*>("MainToolbar");
        QVERIFY(toolbar);
        const int before = toolbar->sizeHint().width();
        const int id = window.library().classes().front().id;
        window.libraryDocument()->rename(id, "a class name long enough to widen any button that shows it");
        QCoreApplication::processEvents();
        QCOMPARE(toolbar->sizeHint().width(), before);
        auto* undo = window.findChild<QAction*>("toolbarUndo");
        QVERIFY(undo && undo->isEnabled());
        QVERIFY(undo->toolTip().contains("long enough"));
        undo->trigger();
        QCOMPARE(window.library().findById(id)->name == "a class name long enough to widen any button that shows it",
                 false);
        // Open Flight is on the toolbar, and the frequent actions have shortcuts.
        bool hasOpenFlight = false;
        for (QAction* a : toolbar->actions()) hasOpenFlight |= a->text() == "Open &Flight...";
        QVERIFY(hasOpenFlight);
        for (const QString& text : {QString("Go &Live..."), QString("Zoom to &Fit"), QString("Zoom Map to &Fit"),
                                    QString("&Add Class from Pixel..."), QString("&New Library")}) {
            QAction* a = actionNamed(&window, text);
            QVERIFY2(a && !a->shortcut().isEmpty(), qPrintable(text));
        }
    }

    void perClassFieldsFollowTheGlobalThreshold() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY(window.openFlight(flight_.path()));
        auto* panel = window.classificationPanel();
        QVERIFY(panel->selectClassifier("classifiers.sam"));
        auto* table = panel->classThresholdTable();
        QVERIFY(table->rowCount() >= 1);
        panel->setDisplayThreshold(7.5);
        auto* spin = qobject_cast<QDoubleSpinBox*>(table->cellWidget(0, 1));
        QVERIFY(spin);
        QCOMPARE(spin->value(), 7.5);
        panel->setDisplayThreshold(21.0);
        QCOMPARE(spin->value(), 21.0);
    }

    void thresholdSliderIsFineNearTheDefault() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFlight(flight_.path()));
        auto* panel = window.classificationPanel();
        QVERIFY(panel->selectClassifier("classifiers.sam"));
        QSlider* slider = panel->thresholdSlider();
        panel->setDisplayThreshold(14.1);  // the paper's default, in degrees
        // One pixel of mouse travel at the handle, as the style maps it.
        QStyleOptionSlider option;
        option.initFrom(slider);
        option.minimum = slider->minimum();
        option.maximum = slider->maximum();
        option.orientation = slider->orientation();
        const QRect groove =
            slider->style()->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderGroove, slider);
        const int span = std::max(groove.width(), 1);
        const int position = QStyle::sliderPositionFromValue(slider->minimum(), slider->maximum(),
                                                             slider->value(), span);
        const int nextValue =
            QStyle::sliderValueFromPosition(slider->minimum(), slider->maximum(), position + 1, span);
        const double before = panel->displayThreshold();
        slider->setValue(nextValue);
        const double step = std::abs(panel->displayThreshold() - before);
        QVERIFY2(step > 0 && step <= 0.4, qPrintable(QString("%1 deg per pixel over %2 px").arg(step).arg(span)));
        // The full range is still reachable by typing.
        panel->setDisplayThreshold(80.0);
        QCOMPARE(panel->displayThreshold(), 80.0);
        QCOMPARE(slider->value(), slider->maximum());
    }

    void positionReadoutsBelongToTheirTabAndTheFeatureDockFits() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openFlight(flight_.path()));
        QTest::mouseMove(window.imageView()->viewport(), window.imageView()->viewport()->rect().center());
        QTRY_VERIFY(!window.pixelPositionText().isEmpty());
        window.centralTabs()->setCurrentWidget(window.mapCanvas());
        QVERIFY2(window.pixelPositionText().isEmpty(), qPrintable(window.pixelPositionText()));

        QSignalSpy done(&window, &MainWindow::processingFinished);
        QVERIFY(window.processFlight());
        QVERIFY(done.wait(kTimeoutMs));
        const auto result = window.processResult();
        QVERIFY(result && !result->map.features().empty());
        auto* canvas = window.mapCanvas();
        const auto biggest =
            std::max_element(result->map.features().begin(), result->map.features().end(),
                             [](const auto& a, const auto& b) { return a.second.areaM2 < b.second.areaM2; });
        canvas->selectAt(canvas->toWidget(pointInside(*canvas->scene().feature(biggest->first))));
        QVERIFY(canvas->selectedFeature().has_value());
        QTableWidget* table = window.featureTable();
        QVERIFY(table->rowCount() >= 8);
        QVERIFY(table->minimumHeight() >= table->horizontalHeader()->height() +
                                               8 * table->verticalHeader()->defaultSectionSize());
        QString score;
        for (int row = 0; row < table->rowCount(); ++row)
            if (table->item(row, 0)->text() == "Mean score") score = table->item(row, 1)->text();
        QVERIFY2(score.contains("rad") && score.contains("deg"), qPrintable(score));
    }

    void frameLabelsDoNotPileUp() {
        spectramap::gui::MapCanvas canvas;
        canvas.resize(600, 400);
        spectramap::gui::MapScene scene;
        for (int loop = 0; loop < 5; ++loop)  // a looped replay: the same frames at the same places
            for (int frame = 0; frame < 3; ++frame) {
                spectramap::gui::MapSceneFootprint fp;
                fp.frameId = frame;
                fp.polygon = QPolygonF(QRectF(frame * 40.0, 0, 40, 40));
                scene.footprints.push_back(fp);
            }
        scene.bounds = QRectF(0, 0, 120, 40);
        canvas.setScene(scene);
        canvas.zoomToFit();
        canvas.grab();
        QCOMPARE(canvas.frameLabelsDrawn(), 3);
    }

  private:
    QTemporaryDir flight_;
};

QTEST_MAIN(DetailsTest)
#include "test_details.moc"
