// The spectral plot's pins, legend, value unit and image export, and the picked-pixel marker on the frame,
// driven on the offscreen platform.
#include <QChart>
#include <QChartView>
#include <QGraphicsItem>
#include <QLabel>
#include <QLineSeries>
#include <QListWidget>
#include <QPainter>
#include <QProcess>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>

#include <set>

#include "cube/cube.h"
#include "imageview.h"
#include "mainwindow.h"
#include "plotexportdialog.h"
#include "plotlegend.h"
#include "guitestsupport.h"
#include "spectrumplot.h"

using spectramap::Cube;
using spectramap::SampleType;
using spectramap::gui::SpectrumPlot;

namespace {

SpectrumPlot::Curve curve(const QString& name, const QColor& colour, double level, int bands = 50) {
    SpectrumPlot::Curve c;
    c.name = name;
    c.colour = colour;
    for (int b = 0; b < bands; ++b) {
        c.wavelengthsNm.push_back(400.0 + 10.0 * b);
        c.values.push_back(level + 0.002 * b);
    }
    return c;
}

double distance(const QColor& a, const QColor& b) {
    return std::hypot(a.red() - b.red(), a.green() - b.green(), a.blue() - b.blue());
}

int countColour(const QImage& image, const QColor& colour, int tolerance = 40) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) n += distance(image.pixelColor(x, y), colour) < tolerance;
    return n;
}

QString yTitle(const SpectrumPlot& plot) {
    return plot.chartView()->chart()->axes(Qt::Vertical).front()->titleText();
}

// A plot with library references in the colours the old pin palette used, so a pin could be taken for one.
void fillPlot(SpectrumPlot& plot, int references) {
    const QColor colours[] = {QColor(230, 25, 75),  QColor(0, 130, 200),  QColor(60, 180, 75),
                              QColor(96, 96, 96),   QColor(140, 80, 20),  QColor(20, 110, 110),
                              QColor(120, 40, 110), QColor(110, 110, 0),  QColor(70, 70, 150),
                              QColor(245, 130, 48), QColor(70, 240, 240), QColor(128, 128, 0)};
    std::vector<SpectrumPlot::Curve> refs;
    for (int i = 0; i < references; ++i)
        refs.push_back(
            curve(QString("Reference %1").arg(i + 1), colours[i % std::size(colours)], 0.1 + 0.05 * i));
    plot.setReferences(std::move(refs));
    const auto pixel = curve("pixel", Qt::black, 0.3);
    plot.setPixelSpectrum("Pixel x=1 y=2", pixel.wavelengthsNm, pixel.values);
}

}  // namespace

class SpectrumPlotTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase() {
        spectramap::test::useTestSettings("SpectramapTest");
        QVERIFY(spectramap::test::runCli(
            {"demo-data", "--out", demoDir_.path(), "--frames", "2", "--size", "64x64"}));
    }

    // Pins: a palette and a marker of their own, never a class colour, never the class means' dashes.
    void pinsHaveTheirOwnStyle() {
        SpectrumPlot plot;
        fillPlot(plot, 12);
        std::vector<SpectrumPlot::Curve> means{curve("Mean tarp (9 px)", QColor(230, 25, 75), 0.2)};
        plot.setClassMeans(means);
        plot.setClassMeansVisible(true);
        for (int i = 0; i < 4; ++i) QVERIFY(plot.pinPixel());
        std::vector<QColor> classColours, pinColours;
        std::set<int> markers;
        for (const auto& c : plot.shownCurves()) {
            if (c.kind == SpectrumPlot::CurveKind::Pinned) {
                pinColours.push_back(c.colour);
                QCOMPARE(c.style, Qt::SolidLine);
                markers.insert((c.pin - 1) % SpectrumPlot::kMarkerShapes);
            } else if (c.kind != SpectrumPlot::CurveKind::Pixel) {
                classColours.push_back(c.colour);
                if (c.kind == SpectrumPlot::CurveKind::ClassMean) QCOMPARE(c.style, Qt::DashLine);
            }
        }
        QCOMPARE(pinColours.size(), std::size_t(4));
        QCOMPARE(markers.size(), std::size_t(4));  // a marker shape each
        for (std::size_t i = 0; i < pinColours.size(); ++i) {
            for (const QColor& cls : classColours)
                QVERIFY2(distance(pinColours[i], cls) >= 60,
                         qPrintable(pinColours[i].name() + " is close to the class colour " + cls.name()));
            for (std::size_t j = i + 1; j < pinColours.size(); ++j) QVERIFY(pinColours[i] != pinColours[j]);
        }
        // The markers are drawn: one marker series per pin, not counted as curves.
        int scatter = 0;
        for (auto* s : plot.chartView()->chart()->series())
            scatter += s->type() == QAbstractSeries::SeriesTypeScatter;
        QCOMPARE(scatter, 4);
        QCOMPARE(plot.curveCount(), 12 + 1 + 1 + 4);
    }

    // A cube whose spectrometers overlap (VNIR 420-1000 nm, then SWIR from 900 nm, as EnMAP): each curve is
    // one line per spectrometer, each rising in wavelength, never a line back across the overlap; it is
    // still one curve in the legend, and its CSV has every band.
    void overlappingSpectrometersDrawOneLineEach() {
        SpectrumPlot plot;
        plot.resize(600, 300);
        std::vector<double> wl, values;
        for (double w = 420; w <= 1000; w += 10) wl.push_back(w);
        for (double w = 903; w <= 2443; w += 10) wl.push_back(w);
        for (double w : wl) values.push_back(0.1 + 0.0001 * w);
        plot.setPixelSpectrum("Pixel x=1 y=2", wl, values);
        QCOMPARE(plot.curveCount(), 1);
        QCOMPARE(plot.curveNames(), QStringList{"Pixel x=1 y=2"});
        int lines = 0, points = 0;
        for (auto* s : plot.chartView()->chart()->series()) {
            auto* line = qobject_cast<QLineSeries*>(s);
            if (!line || s->type() != QAbstractSeries::SeriesTypeLine) continue;
            ++lines;
            points += static_cast<int>(line->count());
            for (qsizetype i = 1; i < line->count(); ++i)
                QVERIFY2(
                    line->at(i).x() > line->at(i - 1).x(),
                    qPrintable(QString("%1 nm follows %2 nm").arg(line->at(i).x()).arg(line->at(i - 1).x())));
        }
        QCOMPARE(lines, 2);
        QCOMPARE(points, static_cast<int>(wl.size()));
        QTemporaryDir dir;
        QVERIFY(plot.exportCsv(dir.filePath("plot.csv")));
        QFile csv(dir.filePath("plot.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        // The header, then a row per band.
        QCOMPARE(static_cast<std::size_t>(csv.readAll().count('\n')), wl.size() + 1);
    }

    // The legend lists every curve, however many (Qt Charts' own legend dropped those past about 8).
    void legendListsEveryCurve() {
        SpectrumPlot plot;
        plot.resize(500, 260);
        fillPlot(plot, 20);
        QVERIFY(plot.pinPixel());
        QCOMPARE(plot.legendList()->count(), 22);
        QStringList names;
        for (int i = 0; i < plot.legendList()->count(); ++i) names << plot.legendList()->item(i)->text();
        QCOMPARE(names, plot.curveNames());
        QVERIFY(!plot.legendList()->item(21)->icon().isNull());
    }

    // The exported figure's legend too: 40 entries in a short area wrap into columns, each one drawn.
    void exportedLegendDrawsEveryEntry() {
        std::vector<spectramap::gui::LegendEntry> entries;
        for (int i = 0; i < 40; ++i)
            entries.push_back({QString("Curve %1").arg(i), QPen(QColor::fromHsv(i * 9, 255, 230), 3), -1});
        QImage image(900, 200, QImage::Format_RGB32);
        image.fill(Qt::white);
        QPainter painter(&image);
        const double width =
            spectramap::gui::layoutLegend(&painter, QRectF(0, 0, 900, 200), 900, entries, QFont());
        painter.end();
        QVERIFY(width > 0 && width <= 900);
        for (const auto& e : entries)
            QVERIFY2(countColour(image, e.pen.color(), 12) > 5, qPrintable(e.name + " is not drawn"));
    }

    void valueAxisShowsTheCubeUnit() {
        SpectrumPlot plot;
        QCOMPARE(yTitle(plot), QString("Value (no unit)"));
        Cube counts(4, 4, 3, SampleType::UInt16);
        plot.setShownCube("Frame 1", counts);
        QCOMPARE(yTitle(plot), QString("Digital number (DN)"));
        Cube reflectance(4, 4, 3, SampleType::UInt16);
        reflectance.metadata().sourceFields["reflectance_scale_factor"] = "10000";
        plot.setShownCube("Frame 2", reflectance);
        QCOMPARE(yTitle(plot), QString("Reflectance x 10000"));
        Cube radiance(4, 4, 3, SampleType::Float32);
        radiance.metadata().sourceFields["data units"] = "W/(m2 sr um)";
        plot.setShownCube("Frame 3", radiance);
        QCOMPARE(yTitle(plot), QString("Radiance (W/(m2 sr um))"));
        QCOMPARE(SpectrumPlot::valueAxisTitle({spectramap::ValueUnit::Kind::Reflectance, "", 1.0}),
                 QString("Reflectance"));
    }

    // A print-size image: the pixels asked for, the resolution recorded, lines drawn at that size.
    void exportsAPngOfAnySizeAndResolution() {
        SpectrumPlot plot;
        plot.resize(480, 300);
        fillPlot(plot, 3);
        QVERIFY(plot.pinPixel());
        QTemporaryDir dir;
        const QString path = dir.filePath("plot.png");
        QVERIFY(plot.exportPng(path, QSize(2400, 1500), 300));
        const QImage image(path);
        QCOMPARE(image.size(), QSize(2400, 1500));
        QVERIFY(std::abs(image.dotsPerMeterX() - 300 / 0.0254) < 2);
        // Reference 1 is (230, 25, 75): its line and legend swatch, scaled for 300 dpi, cover many pixels.
        QVERIFY2(countColour(image, QColor(230, 25, 75)) > 3000,
                 qPrintable(QString::number(countColour(image, QColor(230, 25, 75)))));
        const QColor pin = plot.shownCurves().back().colour;
        QVERIFY(countColour(image, pin, 20) > 1000);
        QVERIFY(QFile::copy(path, QDir(SPECTRAMAP_GUI_SCREENSHOT_DIR).filePath("plot_export_300dpi.png")) ||
                QFile::exists(QDir(SPECTRAMAP_GUI_SCREENSHOT_DIR).filePath("plot_export_300dpi.png")));
    }

    void theSizeDialogShowsThePrintSize() {
        spectramap::gui::PlotExportDialog dialog;
        QCOMPARE(dialog.imageSize().dpi, 300.0);
        QVERIFY(dialog.imageSize().pixels.width() >= 3000);
        dialog.widthSpin()->setValue(3000);
        dialog.heightSpin()->setValue(1800);
        QCOMPARE(dialog.printSizeLabel()->text(), QString("25.4 x 15.2 cm"));
        dialog.dpiSpin()->setValue(600);
        QCOMPARE(dialog.printSizeLabel()->text(), QString("12.7 x 7.6 cm"));
    }

    // Picking marks the pixel on the frame; another frame drops the pick (plot and marker), pins stay with
    // the frame they came from in their name.
    void switchingFramesClearsThePick() {
        spectramap::gui::MainWindow window;
        window.setDialogsEnabled(false);
        window.resize(1400, 900);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY2(window.openFlight(demoDir_.path()), qPrintable(window.lastError()));
        auto* plot = window.spectrumPlot();
        auto* view = window.imageView();
        QVERIFY(!view->pickedPixel());
        window.pickPixel(20, 20);
        QCOMPARE(view->pickedPixel(), std::optional<QPoint>(QPoint(20, 20)));
        QVERIFY(plot->pinPixel());
        window.pickPixel(45, 40);
        QCOMPARE(view->pickedPixel(), std::optional<QPoint>(QPoint(45, 40)));
        // The marker sits on the pixel's centre and is drawn over the frame.
        QGraphicsItem* marker = nullptr;
        for (QGraphicsItem* item : view->scene()->items())
            if (item->zValue() == 5 && item->isVisible()) marker = item;
        QVERIFY(marker);
        QCOMPARE(marker->pos(), QPointF(45.5, 40.5));
        QTest::qWait(150);
        const QDir out(SPECTRAMAP_GUI_SCREENSHOT_DIR);
        QVERIFY(window.grab().save(out.filePath("plot_pins_and_pick_marker.png")));
        QVERIFY(plot->grab().save(out.filePath("plot_pins_legend.png")));
        const QStringList before = plot->curveNames();
        QVERIFY(before.contains("Pixel x=45 y=40"));
        const QString pinName = before.filter("Pin 1").value(0);
        QVERIFY2(pinName.startsWith("Pin 1: Pixel x=20 y=20 (Frame "), qPrintable(pinName));

        window.frameList()->setCurrentRow(1);
        QTRY_VERIFY(!plot->curveNames().contains("Pixel x=45 y=40"));
        QVERIFY(plot->curveNames().filter(QRegularExpression("^Pixel x=")).isEmpty());
        QCOMPARE(plot->curveNames().filter("Pin 1"), QStringList{pinName});
        QVERIFY(!view->pickedPixel());
        QVERIFY(!marker->isVisible());
        QVERIFY(!plot->pinPixel());  // nothing picked in this frame yet
    }

  private:
    QTemporaryDir demoDir_;
};

QTEST_MAIN(SpectrumPlotTest)
#include "test_spectrumplot.moc"
