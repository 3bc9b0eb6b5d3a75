// A real scene from another sensor in the workstation, as a person would open it: an EnMAP L2A tile over
// Potsdam (224 bands, VNIR and SWIR overlapping, six bands without data in any pixel, float reflectance).
// The Bands tab lists what is left out and why, a click plots the pixel with gaps (no -32768 on the axis),
// two clicked classes classify the tile, and the dock's band selection reaches the classifier and the
// session.
#include <QLineEdit>
#include <QTabWidget>
#include <QTableWidget>
#include <QtTest>

#include <cmath>
#include <filesystem>

#include "bandselectionform.h"
#include "classificationpanel.h"
#include "guitestsupport.h"
#include "mainwindow.h"
#include "spectrumplot.h"
#include "workspace.h"

using spectramap::gui::MainWindow;
using spectramap::test::labelCount;
using spectramap::gui::SpectrumPlot;

namespace {
constexpr int kTimeoutMs = 60000;

QString enmapTile() {
    return QString(SPECTRAMAP_SHARED_DATA_DIR) + "/enmap_potsdam/images/enmap_potsdam_tile_160_160.tif";
}

void typeInto(QLineEdit* edit, const QString& text) {
    edit->setText(text);
    emit edit->editingFinished();  // what Return or leaving the field does
}

}  // namespace

class RealSceneTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        spectramap::test::useTestSettings("SpectramapRealSceneTest");
        if (!std::filesystem::exists(enmapTile().toStdString()))
            QSKIP("the shared EnMAP tiles are not here (../shared/data/enmap_potsdam)");
    }

    void opensClassifiesAndPlotsAnEnmapTile() {
        MainWindow window;
        window.setDialogsEnabled(false);
        QVERIFY2(window.openCube(enmapTile()), qPrintable(window.lastError()));
        auto* bands = window.classificationPanel()->bandSelectionForm();
        QCOMPARE(bands->summary(), QString("218 of 224 bands compared, 6 left out:"));
        QTableWidget* leftOut = bands->leftOutTable();
        QCOMPARE(leftOut->rowCount(), 6);
        for (int row = 0; row < 6; ++row)
            QCOMPARE(leftOut->item(row, 2)->text(), QString("no data in any pixel"));
        // The empty bands are the water-vapour window around 1.4 um.
        const double firstNm = leftOut->item(0, 1)->text().toDouble();
        QVERIFY2(firstNm > 1300 && firstNm < 1420, qPrintable(leftOut->item(0, 1)->text()));

        // A click: the pixel's curve has NaN (a gap) in the six bands, and no -32768 sets the value axis.
        window.pickPixel(5, 5);
        const auto curves = window.spectrumPlot()->shownCurves();
        const auto pixel = std::find_if(curves.begin(), curves.end(), [](const SpectrumPlot::Curve& c) {
            return c.kind == SpectrumPlot::CurveKind::Pixel;
        });
        QVERIFY(pixel != curves.end());
        QCOMPARE(pixel->values.size(), std::size_t(224));
        const long gaps =
            std::count_if(pixel->values.begin(), pixel->values.end(), [](double v) { return std::isnan(v); });
        QCOMPARE(gaps, 6L);
        for (double v : pixel->values) QVERIFY(std::isnan(v) || v > -1000);

        // Two classes clicked on the tile (each spectrum the 218 bands with data) classify it.
        QVERIFY2(
            window.addClassFromPickedPixel({"roof", QColor(200, 60, 60), "landscape/artificial/roof", 1}),
            qPrintable(window.lastError()));
        window.pickPixel(20, 20);
        QVERIFY2(window.addClassFromPickedPixel({"green", QColor(40, 160, 60), "landscape/vegetation", 3}),
                 qPrintable(window.lastError()));
        QCOMPARE(window.library().size(), std::size_t(2));
        for (const auto& cls : window.library().classes())
            QCOMPARE(cls.spectra.front().values.size(), std::size_t(218));
        QTRY_VERIFY_WITH_TIMEOUT(window.classification() != nullptr &&
                                     window.classification()->error.empty() &&
                                     window.classification()->result.labels.size() == 32u * 32u,
                                 kTimeoutMs);
        const int roof = window.library().findByName("roof")->id;
        const int green = window.library().findByName("green")->id;
        QTRY_VERIFY_WITH_TIMEOUT(labelCount(window, roof) > 0 && labelCount(window, green) > 0, kTimeoutMs);
        QVERIFY(labelCount(window, roof) + labelCount(window, green) > 32u * 32u / 2);

        // The dock's selection: typed, listed, classified with and kept in the session.
        typeInto(bands->excludeNmEdit(), "1300-1500");
        QCOMPARE(bands->summary(), QString("212 of 224 bands compared, 12 left out:"));
        QCOMPARE(bands->leftOutTable()->rowCount(), 12);
        QCOMPARE(
            window.workspace()->classificationSettings().pipeline.classify.bandSelection.excludeNm.size(),
            std::size_t(1));
        typeInto(bands->bandsEdit(), "1-100");
        QCOMPARE(bands->summary(), QString("100 of 224 bands compared, 124 left out:"));
        const auto selection = window.workspace()->classificationSettings().pipeline.classify.bandSelection;
        QCOMPARE(selection.useBands.size(), std::size_t(1));
        QJsonObject session;
        window.workspace()->classificationSettings().writeJson(session);
        QCOMPARE(session.value("exclude_nm").toString(), QString("1300-1500"));
        QCOMPARE(session.value("bands").toString(), QString("1-100"));
        QTRY_VERIFY_WITH_TIMEOUT(window.classification() != nullptr && window.classification()->error.empty(),
                                 kTimeoutMs);

        // A field that does not parse keeps the last good selection and says why.
        typeInto(bands->bandsEdit(), "0-3");
        QVERIFY(bands->bandsEdit()->toolTip().contains("is no band number or range"));
        QCOMPARE(window.workspace()->classificationSettings().pipeline.classify.bandSelection, selection);
        // A selection that leaves no band: the tab says so, and so does the classification.
        typeInto(bands->bandsEdit(), "130-135");
        QVERIFY2(bands->summary().startsWith("Cannot classify"), qPrintable(bands->summary()));
        QTRY_VERIFY_WITH_TIMEOUT(window.classification() == nullptr ||
                                     window.classificationPanel()->status().contains("leaves no band"),
                                 kTimeoutMs);
        QVERIFY2(window.classificationPanel()->status().contains("leaves no band"),
                 qPrintable(window.classificationPanel()->status()));
    }

    // For a person to look at (gui.realscene.screenshots.xvfb): the tile classified, the Bands tab, the plot.
    void writesScreenshots() {
        MainWindow window;
        window.setDialogsEnabled(false);
        window.resize(1500, 950);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY2(window.openCube(enmapTile()), qPrintable(window.lastError()));
        window.pickPixel(5, 5);
        QVERIFY(
            window.addClassFromPickedPixel({"roof", QColor(200, 60, 60), "landscape/artificial/roof", 1}));
        window.pickPixel(20, 20);
        QVERIFY(window.addClassFromPickedPixel({"green", QColor(40, 160, 60), "landscape/vegetation", 3}));
        QTRY_VERIFY_WITH_TIMEOUT(window.classification() != nullptr && window.classification()->error.empty(),
                                 kTimeoutMs);
        window.spectrumPlot()->pinPixel();
        window.pickPixel(12, 25);
        window.classificationPanel()->findChild<QTabWidget*>("classificationTabs")->setCurrentIndex(3);
        QTest::qWait(200);
        const QDir out(SPECTRAMAP_GUI_SCREENSHOT_DIR);
        QVERIFY(window.grab().save(out.filePath("realscene_enmap_workstation.png")));
        QVERIFY(window.spectrumPlot()->grab().save(out.filePath("realscene_enmap_plot.png")));
        QVERIFY(window.classificationPanel()->grab().save(out.filePath("realscene_enmap_bands.png")));
    }
};

QTEST_MAIN(RealSceneTest)
#include "test_realscene.moc"
