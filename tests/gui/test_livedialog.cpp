// The Live dialog builds its settings form from what the chosen source plugin declares for the chosen target:
// the Cuvis plugin (as the tests build it, against the fake SDK) gets one field per option that applies, at
// its default, in the right kind of widget; the replay, which declares none, gets no form. The values go
// into the request the registry checks.
#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QPushButton>
#include <QtTest>

#include "livedialog.h"
#include "plugin/pluginregistry.h"
#include "sourceoptionsform.h"

using spectramap::gui::LiveDialog;
using spectramap::gui::SourceOptionsForm;

class LiveDialogTest : public QObject {
    Q_OBJECT
  private slots:
    void buildsTheFormFromTheDeclaredOptions() {
        const spectramap::PluginRegistry registry;
        QVERIFY2(registry.isLoaded("sources.cuvis"), "the fake-SDK Cuvis plugin is not on the plugin path");
        LiveDialog dialog(registry, QString());
        SourceOptionsForm* form = dialog.sourceOptionsForm();

        // The replay takes no settings: no form.
        QVERIFY(dialog.sourceCombo()->findData(QStringLiteral("sources.replay")) >= 0);
        QCOMPARE(dialog.choice().sourceId, std::string("sources.replay"));
        QCOMPARE(form->rowCount(), 0);
        QVERIFY(dialog.choice().request.options.empty());

        dialog.sourceCombo()->setCurrentIndex(
            dialog.sourceCombo()->findData(QStringLiteral("sources.cuvis")));
        const auto& declared = registry.loadedRecord("sources.cuvis").sourceOptions;
        using Target = spectramap::SourceRequest::Target;
        // A recording (the first target) gets only what applies to it: no frame rate, trigger or references.
        QCOMPARE(dialog.choice().request.target, Target::Recording);
        QCOMPARE(form->rowCount(),
                 static_cast<int>(spectramap::sourceOptionsFor(declared, Target::Recording).size()));
        QVERIFY(form->field("settings-dir") && !form->field("fps") && !form->field("processing"));
        QVERIFY(!dialog.choice().request.options.count("processing"));

        // A live camera gets every option the plugin declares.
        dialog.targetCombo()->setCurrentIndex(
            dialog.targetCombo()->findData(static_cast<int>(Target::Camera)));
        QCOMPARE(form->rowCount(), static_cast<int>(declared.size()));
        QVERIFY(declared.size() >= 10);
        for (const spectramap::SourceOptionInfo& option : declared) {
            QWidget* field = form->field(option.key);
            QVERIFY2(field, option.key.c_str());
            QVERIFY2(!field->toolTip().isEmpty(), option.key.c_str());  // the plugin's description
            if (option.type == spectramap::SourceOptionInfo::Type::Choice) {
                auto* combo = qobject_cast<QComboBox*>(field);
                QVERIFY2(combo, option.key.c_str());
                QCOMPARE(combo->count(), static_cast<int>(option.allowedValues.size()));
            } else {
                QVERIFY2(qobject_cast<QLineEdit*>(field) || qobject_cast<QCheckBox*>(field),
                         option.key.c_str());
            }
        }
        // A reference session is browsed for as a file.
        QCOMPARE(form->findChild<QPushButton*>("sourceOptionBrowse:dark")->toolTip(),
                 QString("Choose a file"));

        // At first every option with a default is given at that default, the rest unset.
        spectramap::SourceOptions values = dialog.choice().request.options;
        for (const spectramap::SourceOptionInfo& option : declared)
            QCOMPARE(values.count(option.key) == 1, option.defaultValue.has_value());
        QCOMPARE(values.at("processing"), std::string("raw"));
        QVERIFY(!values.count("dark"));

        // A person changes three: the request carries them, and the registry accepts it.
        qobject_cast<QComboBox*>(form->field("processing"))->setCurrentText("dark");
        auto* integration = qobject_cast<QLineEdit*>(form->field("integration-ms"));
        integration->clear();
        QTest::keyClicks(integration, "25");
        QTest::keyClicks(qobject_cast<QLineEdit*>(form->field("dark")), "/data/dark.cu3s");
        values = dialog.choice().request.options;
        dialog.adjustSize();  // for a person to look at: the form as the user filled it
        QVERIFY(dialog.grab().save(QString(SPECTRAMAP_GUI_SCREENSHOT_DIR) + "/live_dialog_cuvis.png"));
        QCOMPARE(values.at("processing"), std::string("dark"));
        QCOMPARE(values.at("integration-ms"), std::string("25"));
        QCOMPARE(values.at("dark"), std::string("/data/dark.cu3s"));
        const auto resolved = spectramap::resolveSourceOptions(declared, values, Target::Camera);
        QCOMPARE(resolved.at("integration-ms"), std::string("25"));

        // Over to the simulated camera (no factory calibration) and back: what was typed is kept.
        dialog.targetCombo()->setCurrentIndex(
            dialog.targetCombo()->findData(static_cast<int>(Target::SimulatedCamera)));
        QVERIFY(!form->field("factory-dir"));
        QCOMPARE(dialog.choice().request.options.at("integration-ms"), std::string("25"));
        dialog.targetCombo()->setCurrentIndex(
            dialog.targetCombo()->findData(static_cast<int>(Target::Recording)));
        QVERIFY(!dialog.choice().request.options.count("integration-ms"));
        dialog.targetCombo()->setCurrentIndex(
            dialog.targetCombo()->findData(static_cast<int>(Target::Camera)));
        QCOMPARE(dialog.choice().request.options, values);
        integration = qobject_cast<QLineEdit*>(form->field("integration-ms"));

        // A number field takes no letters.
        integration->clear();
        QTest::keyClicks(integration, "fast");
        QVERIFY(dialog.choice().request.options.count("integration-ms") == 0);

        // Back to the replay: the form goes.
        dialog.sourceCombo()->setCurrentIndex(
            dialog.sourceCombo()->findData(QStringLiteral("sources.replay")));
        QCOMPARE(form->rowCount(), 0);
        // And to the Cuvis plugin again: a new form at its defaults (what was typed belonged to the other
        // visit).
        dialog.sourceCombo()->setCurrentIndex(
            dialog.sourceCombo()->findData(QStringLiteral("sources.cuvis")));
        QCOMPARE(form->rowCount(), static_cast<int>(declared.size()));
        QCOMPARE(dialog.choice().request.options.at("integration-ms"), std::string("10"));
        QCOMPARE(dialog.choice().request.options.at("processing"), std::string("raw"));
        QVERIFY(!dialog.choice().request.options.count("dark"));
    }
};

QTEST_MAIN(LiveDialogTest)
#include "test_livedialog.moc"
