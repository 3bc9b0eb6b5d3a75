// A fifth classifier, from outside the product: the SDK's example plugin (examples/classifier-plugin, built
// here from the same sources onto SPECTRAMAP_PLUGIN_PATH) is in the workstation's classifier list with its own
// name and threshold unit, classifies the frame, and maps the flight.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "classificationpanel.h"
#include "guitestsupport.h"
#include "classify/libraryreferences.h"
#include "mainwindow.h"
#include "pipeline/flightprocessor.h"
#include "plugin/pluginregistry.h"

using spectramap::gui::MainWindow;

namespace {
constexpr int kClassifyTimeoutMs = 30000;
constexpr int kProcessTimeoutMs = 120000;
const std::string kExampleId = "classifiers.chebyshev";
}  // namespace

class ExamplePluginTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        spectramap::test::useTestSettings("SpectramapTest");
        QVERIFY(demoDir_.isValid());
        QVERIFY(spectramap::test::runCli(
            {"demo-data", "--out", demoDir_.path(), "--frames", "2", "--size", "64x64"}));
    }

    void isListedWithItsOwnUnitAndClassifies() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.show();
        QVERIFY2(window.pluginRegistry().isLoaded(kExampleId), "the example plugin is not on the plugin path");
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        auto* panel = window.classificationPanel();
        QCOMPARE(panel->classifierCombo()->findText("Normalised Chebyshev distance", Qt::MatchStartsWith) >= 0,
                 true);
        QVERIFY(panel->selectClassifier(kExampleId));
        QCOMPARE(panel->classifierId(), kExampleId);
        // The unit and default come from the plugin's metadata alone.
        QVERIFY2(panel->thresholdSpinBox()->suffix().contains("% of mean"),
                 qPrintable(panel->thresholdSpinBox()->suffix()));
        const auto& info = window.pluginRegistry().classifierThreshold(kExampleId);
        QVERIFY(std::abs(panel->threshold() - info.defaultValue) < 1e-6);
        QCOMPARE(panel->thresholdSpinBox()->maximum(), info.toDisplay(info.max));

        // The frame's labels are the plugin's own on the same cube and library.
        const spectramap::Cube& cube = *window.currentCube();
        spectramap::ClassifierSettings settings;
        settings.threshold = panel->threshold();
        const auto expected =
            window.pluginRegistry()
                .createClassifier(kExampleId)
                ->classify(cube, spectramap::referencesForCube(window.library(), cube), settings);
        QVERIFY(std::any_of(expected.labels.begin(), expected.labels.end(),
                            [](std::uint16_t label) { return label != 0; }));
        QTRY_VERIFY_WITH_TIMEOUT(window.classification() && window.classification()->result.labels == expected.labels,
                                 kClassifyTimeoutMs);
        // For a person to look at: the panel with the plugin's name, unit and the classified frame.
        QVERIFY(window.grab().save(QString(SPECTRAMAP_GUI_SCREENSHOT_DIR) + "/example_plugin_classifier.png"));

        // Process Flight maps with it.
        QVERIFY2(window.processFlight(), qPrintable(window.lastError()));
        QTRY_VERIFY_WITH_TIMEOUT(!window.isProcessing(), kProcessTimeoutMs);
        const auto result = window.processResult();
        QVERIFY(result != nullptr);
        QCOMPARE(result->failedFrames(), 0);
        QCOMPARE(static_cast<int>(result->frames.size()), 2);
        QVERIFY(!result->map.features().empty());
        QCOMPARE(result->thresholdUsed, panel->threshold());
    }

  private:
    QTemporaryDir demoDir_;
};

QTEST_MAIN(ExamplePluginTest)
#include "test_exampleplugin.moc"
