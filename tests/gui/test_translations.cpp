// The workstation in English, German and Spanish: menus and dialogs with one mnemonic per entry and no letter
// twice in one menu or dialog, every mnemonic label tied to a field, plugin names in the user's language.
#include <QAbstractButton>
#include <QComboBox>
#include <QLabel>
#include <QLocale>
#include <QMenu>
#include <QMenuBar>
#include <QRegularExpression>
#include <QTranslator>
#include <QtTest>

#include <memory>

#include "exportdialog.h"
#include "importflightdialog.h"
#include "livedialog.h"
#include "mainwindow.h"
#include "plotexportdialog.h"
#include "plugin/pluginregistry.h"
#include "testsettings.h"

using spectramap::gui::MainWindow;

namespace {

// The mnemonic letters of a text ('&&' is a literal ampersand).
QList<QChar> mnemonicLetters(const QString& text) {
    QList<QChar> letters;
    for (int i = 0; i + 1 < text.size(); ++i) {
        if (text[i] != '&') continue;
        if (text[i + 1] == '&') {
            ++i;
            continue;
        }
        letters << text[i + 1].toLower();
    }
    return letters;
}

// Problems of a set of entries shown together (one menu, one dialog): more than one mnemonic in an entry, a
// letter taken twice, remains of an escaped ampersand.
QStringList mnemonicProblems(const QString& where, const QStringList& texts) {
    QStringList problems;
    QHash<QChar, QString> owner;
    static const QRegularExpression entity("&?(amp|lt|gt|quot);");
    for (const QString& text : texts) {
        if (entity.match(text).hasMatch()) problems << where + ": \"" + text + "\" holds an escaped entity";
        const QList<QChar> letters = mnemonicLetters(text);
        if (letters.size() > 1) problems << where + ": \"" + text + "\" has several mnemonics";
        if (letters.isEmpty()) continue;
        if (owner.contains(letters.front()))
            problems << where + ": \"" + text + "\" and \"" + owner[letters.front()] +
                            "\" share the mnemonic " + letters.front();
        owner[letters.front()] = text;
    }
    return problems;
}

QStringList menuProblems(const QString& where, const QList<QAction*>& actions) {
    QStringList texts, problems;
    for (QAction* action : actions) {
        if (action->isSeparator() || action->text().isEmpty()) continue;
        texts << action->text();
        if (QMenu* sub = action->menu())
            problems += menuProblems(where + " > " + action->text(), sub->actions());
    }
    return mnemonicProblems(where, texts) + problems;
}

// A dialog: every label with a mnemonic has a buddy (else the '&' shows as text), no letter twice.
QStringList dialogProblems(const QString& where, const QWidget& dialog) {
    QStringList texts, problems;
    for (const QLabel* label : dialog.findChildren<QLabel*>()) {
        if (mnemonicLetters(label->text()).isEmpty()) continue;
        texts << label->text();
        if (!label->buddy()) problems << where + ": the label \"" + label->text() + "\" has no buddy";
    }
    for (const QAbstractButton* button : dialog.findChildren<QAbstractButton*>())
        if (!button->text().isEmpty()) texts << button->text();
    return mnemonicProblems(where, texts) + problems;
}

}  // namespace

class TranslationsTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() { spectramap::test::useTestSettings("SpectramapTest"); }

    void mnemonics_data() {
        QTest::addColumn<QString>("language");
        QTest::newRow("en") << "en";
        QTest::newRow("de") << "de";
        QTest::newRow("es") << "es";
    }

    void mnemonics() {
        QFETCH(QString, language);
        QTranslator translator;
        if (language != "en") {
            QVERIFY(translator.load(QString(SPECTRAMAP_QM_DIR) + "/spectramap_" + language + ".qm"));
            QCoreApplication::installTranslator(&translator);
        }
        const auto uninstall =
            qScopeGuard([&translator] { QCoreApplication::removeTranslator(&translator); });
        MainWindow window;
        window.setDialogsEnabled(false);
        QStringList problems = menuProblems("menu bar", window.menuBar()->actions());
        spectramap::gui::ExportDialog exportDialog(QDir::tempPath(), "map");
        problems += dialogProblems("Export Map", exportDialog);
        spectramap::gui::LiveDialog liveDialog(window.pluginRegistry(), QString());
        problems += dialogProblems("Live Mapping", liveDialog);
        spectramap::gui::PlotExportDialog plotDialog;
        problems += dialogProblems("Plot Image Size", plotDialog);
        spectramap::gui::ImportFlightDialog importDialog;
        problems += dialogProblems("Import Flight", importDialog);
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
        if (language == "de") {
            QStringList titles;
            for (QAction* action : window.menuBar()->actions()) titles << action->text();
            QVERIFY2(titles.contains("&Datei"), qPrintable(titles.join('|')));
        }
    }

    // Plugin names come from the plugins' own metadata ("name[de]"), in the user's language.
    void pluginNamesInTheUsersLanguage() {
        const QLocale previous;
        const auto restore = qScopeGuard([previous] { QLocale::setDefault(previous); });
        MainWindow window;
        const auto& registry = window.pluginRegistry();
        if (registry.loadedIds("source").empty()) QSKIP("no source plugins built");
        auto sourceNames = [&registry] {
            spectramap::gui::LiveDialog dialog(registry, QString());
            QStringList names;
            auto* combo = dialog.findChildren<QComboBox*>().value(0);
            for (int i = 0; combo && i < combo->count(); ++i) names << combo->itemText(i);
            return names;
        };
        QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
        QVERIFY2(sourceNames().contains("Dateiwiedergabe"), qPrintable(sourceNames().join('|')));
        QLocale::setDefault(QLocale(QLocale::Spanish, QLocale::Spain));
        QVERIFY2(sourceNames().contains("Reproducción de archivos"), qPrintable(sourceNames().join('|')));
        QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
        QVERIFY(sourceNames().contains("File replay"));
    }
};

QTEST_MAIN(TranslationsTest)
#include "test_translations.moc"
