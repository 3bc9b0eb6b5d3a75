#include "spectrumplot.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QMessageBox>
#include <QPainter>
#include <QSvgGenerator>

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QFile>
#include <QFileDialog>
#include <QGraphicsScene>
#include <QHBoxLayout>
#include <QLegend>
#include <QLineSeries>
#include <QListWidget>
#include <QMouseEvent>
#include <QScatterSeries>
#include <QTextStream>
#include <QToolButton>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "cube/cube.h"
#include "plotexportdialog.h"
#include "plotlegend.h"
#include "spectral/bandruns.h"
#include "util/atomicfile.h"
#include "util/error.h"

namespace spectramap::gui {

namespace {
// Pinned curves: a palette of their own (muted, dark tones unlike the saturated class colours) and a marker
// each; a palette colour close to a class colour shown in the plot is skipped, so a pin never reads as a
// library reference or class mean.
const QColor kPinColours[] = {QColor(96, 96, 96),   QColor(140, 80, 20), QColor(20, 110, 110),
                              QColor(120, 40, 110), QColor(110, 110, 0), QColor(70, 70, 150),
                              QColor(170, 110, 60), QColor(60, 120, 60), QColor(150, 150, 150),
                              QColor(100, 30, 30)};
constexpr QScatterSeries::MarkerShape kChartMarkers[SpectrumPlot::kMarkerShapes] = {
    QScatterSeries::MarkerShapeCircle,   QScatterSeries::MarkerShapeRectangle,
    QScatterSeries::MarkerShapeTriangle, QScatterSeries::MarkerShapeRotatedRectangle,
    QScatterSeries::MarkerShapeStar,     QScatterSeries::MarkerShapePentagon};
constexpr double kMinColourDistance = 90.0;  // RGB distance below which two curves are hard to tell apart
constexpr int kMarkersPerCurve = 12;
// Set on the line series that carry a curve's further spectrometers (not curves of their own).
constexpr const char* kContinuedCurve = "spectramapContinuedCurve";

double colourDistance(const QColor& a, const QColor& b) {
    const double dr = a.red() - b.red(), dg = a.green() - b.green(), db = a.blue() - b.blue();
    return std::sqrt(dr * dr + dg * dg + db * db);
}

int markerOf(const SpectrumPlot::Curve& curve) {
    return curve.pin > 0 ? (curve.pin - 1) % SpectrumPlot::kMarkerShapes : -1;
}

QPen penOf(const SpectrumPlot::Curve& curve) {
    using Kind = SpectrumPlot::CurveKind;
    QPen pen(curve.colour);
    pen.setStyle(curve.style);
    pen.setWidthF(curve.kind == Kind::Pixel                                    ? 2.5
                  : curve.kind == Kind::Pinned || curve.kind == Kind::RawPixel ? 2.0
                                                                               : 1.5);
    return pen;
}

QString csvField(const QString& text) {
    if (!text.contains(',') && !text.contains('"') && !text.contains('\n')) return text;
    QString quoted = text;
    quoted.replace('"', QStringLiteral("\"\""));
    return '"' + quoted + '"';
}
}  // namespace

SpectrumPlot::SpectrumPlot(QWidget* parent) : QWidget(parent) {
    chart_ = new QChart;
    chart_->setTitle(tr("Spectra"));
    // Qt's legend drops the entries that do not fit; ours (a list beside the chart) scrolls.
    chart_->legend()->setVisible(false);
    chart_->setMargins(QMargins(4, 4, 4, 4));
    valueTitle_ = cubeTitle_ = rawTitle_ = valueAxisTitle(ValueUnit{});
    view_ = new QChartView(chart_, this);
    view_->setRenderHint(QPainter::Antialiasing);
    view_->setMouseTracking(true);
    view_->viewport()->installEventFilter(this);

    pinButton_ = new QToolButton(this);
    pinButton_->setObjectName("pinButton");
    pinButton_->setText(tr("Pin Pixel"));
    pinButton_->setToolTip(tr("Keep the picked pixel's spectrum in the plot"));
    pinButton_->setEnabled(false);
    auto* clearButton = new QToolButton(this);
    clearButton->setText(tr("Clear Pins"));
    referencesCheck_ = new QCheckBox(tr("Library references"), this);
    referencesCheck_->setChecked(true);
    meansCheck_ = new QCheckBox(tr("Class means"), this);
    gainCheck_ = new QCheckBox(tr("Calibration gain"), this);
    gainCheck_->setObjectName("gainCheck");
    gainCheck_->setToolTip(tr("The calibration's gain per band (reflectance per DN), on an axis of its own"));
    gainCheck_->setChecked(true);
    gainCheck_->setVisible(false);  // only for a calibrated frame
    meansCheck_->setToolTip(tr("Mean spectrum of the pixels classified as each class"));
    auto* pngButton = new QToolButton(this);
    pngButton->setText(tr("Export Plot..."));
    pngButton->setToolTip(tr("Save the plot as a PNG image or an SVG drawing"));
    auto* csvButton = new QToolButton(this);
    csvButton->setText(tr("Export CSV..."));
    connect(pinButton_, &QToolButton::clicked, this, &SpectrumPlot::pinPixel);
    connect(clearButton, &QToolButton::clicked, this, &SpectrumPlot::clearPinned);
    connect(referencesCheck_, &QCheckBox::toggled, this, &SpectrumPlot::setReferencesVisible);
    connect(meansCheck_, &QCheckBox::toggled, this, &SpectrumPlot::setClassMeansVisible);
    connect(gainCheck_, &QCheckBox::toggled, this, &SpectrumPlot::setGainVisible);
    connect(pngButton, &QToolButton::clicked, this, [this] { exportWithDialog(true); });
    connect(csvButton, &QToolButton::clicked, this, [this] { exportWithDialog(false); });

    auto* tools = new QHBoxLayout;
    tools->addWidget(pinButton_);
    tools->addWidget(clearButton);
    tools->addWidget(referencesCheck_);
    tools->addWidget(meansCheck_);
    tools->addWidget(gainCheck_);
    tools->addStretch(1);
    tools->addWidget(pngButton);
    tools->addWidget(csvButton);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    legend_ = new QListWidget(this);
    legend_->setObjectName("plotLegend");
    legend_->setSelectionMode(QAbstractItemView::NoSelection);
    legend_->setFocusPolicy(Qt::NoFocus);
    legend_->setIconSize(QSize(36, 14));
    legend_->setWordWrap(true);
    legend_->setMinimumWidth(140);
    legend_->setToolTip(tr("Curves in the plot"));
    legend_->setMaximumWidth(340);  // the chart keeps the room; long names wrap or scroll
    auto* plotRow = new QHBoxLayout;
    plotRow->addWidget(view_, 1);
    plotRow->addWidget(legend_);
    layout->addLayout(tools);
    layout->addLayout(plotRow, 1);
    rebuild();
}

QString SpectrumPlot::valueAxisTitle(const ValueUnit& unit) {
    const QString text = QString::fromStdString(unit.unit);
    switch (unit.kind) {
        case ValueUnit::Kind::Reflectance:
            return unit.reflectanceScale == 1.0
                       ? tr("Reflectance")
                       : tr("Reflectance x %1").arg(QString::number(unit.reflectanceScale, 'g', 10));
        case ValueUnit::Kind::Radiance:
            return text.contains(QStringLiteral("radiance"), Qt::CaseInsensitive)
                       ? text
                       : tr("Radiance (%1)").arg(text);
        case ValueUnit::Kind::DigitalNumber:
            return tr("Digital number (DN)");
        case ValueUnit::Kind::Other:
            return tr("Value (%1)").arg(text);
        case ValueUnit::Kind::Unknown:
            break;
    }
    return tr("Value (no unit)");
}

QString SpectrumPlot::gainAxisTitle() {
    return tr("Gain (per DN)");
}

void SpectrumPlot::removeKind(CurveKind kind) {
    std::erase_if(curves_, [kind](const Curve& c) { return c.kind == kind; });
}

void SpectrumPlot::setShownCube(const QString& title, const Cube& cube) {
    source_ = title;
    cubeTitle_ = valueAxisTitle(valueUnitOf(cube.metadata(), cube.sampleType()));
    rawTitle_ =
        tr("Raw (%1)")
            .arg(cubeTitle_ == valueAxisTitle(ValueUnit{ValueUnit::Kind::DigitalNumber}) ? tr("DN")
                                                                                         : cubeTitle_);
    valueTitle_ = calibrated_ ? valueAxisTitle(ValueUnit{ValueUnit::Kind::Reflectance}) : cubeTitle_;
    removeKind(CurveKind::Pixel);
    removeKind(CurveKind::RawPixel);
    pinButton_->setEnabled(false);
    rebuild();
}

void SpectrumPlot::setPixelSpectrum(const QString& name, const std::vector<double>& wavelengthsNm,
                                    const std::vector<double>& values, const std::vector<double>& rawValues) {
    removeKind(CurveKind::Pixel);
    removeKind(CurveKind::RawPixel);
    if (rawValues.empty()) {
        curves_.insert(curves_.begin(), Curve{name, CurveKind::Pixel, Axis::Value, wavelengthsNm, values,
                                              Qt::black, Qt::SolidLine, 0, source_});
    } else {
        // Side by side, each against its own axis and named with its unit.
        curves_.insert(curves_.begin(),
                       {Curve{tr("%1 reflectance").arg(name), CurveKind::Pixel, Axis::Value, wavelengthsNm,
                              values, Qt::black, Qt::SolidLine, 0, source_},
                        Curve{tr("%1 raw (DN, right axis)").arg(name), CurveKind::RawPixel, Axis::Raw,
                              wavelengthsNm, rawValues, QColor(150, 150, 150), Qt::DashDotLine, 0, source_}});
    }
    pinButton_->setEnabled(true);
    rebuild();
}

void SpectrumPlot::setCalibration(const std::vector<double>& wavelengthsNm, const std::vector<double>& gain) {
    calibrated_ = true;
    valueTitle_ = valueAxisTitle(ValueUnit{ValueUnit::Kind::Reflectance});
    removeKind(CurveKind::Gain);
    curves_.push_back(Curve{tr("Calibration gain (per DN, far right axis)"),
                            CurveKind::Gain,
                            Axis::Gain,
                            wavelengthsNm,
                            gain,
                            QColor(200, 120, 0),
                            Qt::DotLine,
                            0,
                            {}});
    gainCheck_->setVisible(true);
    rebuild();
}

void SpectrumPlot::clearCalibration() {
    calibrated_ = false;
    valueTitle_ = cubeTitle_;
    removeKind(CurveKind::Gain);
    removeKind(CurveKind::RawPixel);
    gainCheck_->setVisible(false);
    rebuild();
}

void SpectrumPlot::setGainVisible(bool visible) {
    gainVisible_ = visible;
    if (gainCheck_->isChecked() != visible) gainCheck_->setChecked(visible);
    rebuild();
}

bool SpectrumPlot::pinPixel() {
    const auto pixel = std::find_if(curves_.begin(), curves_.end(),
                                    [](const Curve& c) { return c.kind == CurveKind::Pixel; });
    if (pixel == curves_.end()) return false;
    Curve pinned = *pixel;
    pinned.kind = CurveKind::Pinned;
    ++pinCount_;
    pinned.pin = pinCount_;
    pinned.name = pixel->source.isEmpty()
                      ? tr("Pin %1: %2").arg(pinCount_).arg(pixel->name)
                      : tr("Pin %1: %2 (%3)").arg(pinCount_).arg(pixel->name, pixel->source);
    pinned.style = Qt::SolidLine;  // dashes belong to the class means
    curves_.push_back(std::move(pinned));
    rebuild();
    return true;
}

void SpectrumPlot::clearPinned() {
    std::erase_if(curves_, [](const Curve& c) { return c.kind == CurveKind::Pinned; });
    pinCount_ = 0;
    rebuild();
}

void SpectrumPlot::setReferences(std::vector<Curve> references) {
    std::erase_if(curves_, [](const Curve& c) { return c.kind == CurveKind::Reference; });
    for (Curve& curve : references) {
        curve.kind = CurveKind::Reference;
        curves_.push_back(std::move(curve));
    }
    rebuild();
}

void SpectrumPlot::setReferencesVisible(bool visible) {
    referencesVisible_ = visible;
    if (referencesCheck_->isChecked() != visible) referencesCheck_->setChecked(visible);
    rebuild();
}

void SpectrumPlot::setClassMeans(std::vector<Curve> means) {
    std::erase_if(curves_, [](const Curve& c) { return c.kind == CurveKind::ClassMean; });
    for (Curve& curve : means) {
        curve.kind = CurveKind::ClassMean;
        curve.style = Qt::DashLine;
        curves_.push_back(std::move(curve));
    }
    if (classMeansVisible_) rebuild();
}

void SpectrumPlot::setClassMeansVisible(bool visible) {
    classMeansVisible_ = visible;
    if (meansCheck_->isChecked() != visible) meansCheck_->setChecked(visible);
    rebuild();
}

void SpectrumPlot::showSpectrum(const QString& name, const std::vector<double>& wavelengthsNm,
                                const std::vector<double>& values, const QColor& colour) {
    std::erase_if(curves_, [&](const Curve& c) { return c.name == name; });
    curves_.push_back(
        Curve{name, CurveKind::Reference, Axis::Value, wavelengthsNm, values, colour, Qt::SolidLine, 0, {}});
    rebuild();
}

void SpectrumPlot::clear() {
    curves_.clear();
    pinCount_ = 0;
    pinButton_->setEnabled(false);
    rebuild();
}

std::vector<SpectrumPlot::Curve> SpectrumPlot::shownCurves() const {
    std::vector<Curve> shown;
    for (const Curve& c : curves_)
        if ((c.kind != CurveKind::Reference || referencesVisible_) &&
            (c.kind != CurveKind::ClassMean || classMeansVisible_) &&
            (c.kind != CurveKind::Gain || gainVisible_))
            shown.push_back(c);
    return shown;
}

int SpectrumPlot::curveCount() const {
    return static_cast<int>(curveNames().size());
}

QStringList SpectrumPlot::curveNames() const {
    QStringList names;
    for (auto* s : chart_->series())
        // Not the pins' marker series, nor a curve's second spectrometer.
        if (s->type() == QAbstractSeries::SeriesTypeLine && !s->property(kContinuedCurve).toBool())
            names << s->name();
    return names;
}

void SpectrumPlot::assignPinColours() {
    std::vector<QColor> taken;
    for (const Curve& c : curves_)
        if (c.kind != CurveKind::Pinned) taken.push_back(c.colour);
    // Beyond the palette, muted tones of every hue and greys: with many classes one of them stays clear.
    static const std::vector<QColor> candidates = [] {
        std::vector<QColor> all(std::begin(kPinColours), std::end(kPinColours));
        for (int value : {90, 150, 210})
            for (int hue = 0; hue < 360; hue += 30) all.push_back(QColor::fromHsv(hue, 140, value));
        for (int grey : {40, 120, 180}) all.push_back(QColor(grey, grey, grey));
        return all;
    }();
    for (Curve& pin : curves_) {
        if (pin.kind != CurveKind::Pinned) continue;
        // The first colour clear of every colour taken, starting at the pin's own palette entry so that pins
        // keep their colour while the classes stay the same; else the one farthest from all of them.
        const std::size_t n = std::size(kPinColours);
        const std::size_t start = static_cast<std::size_t>(pin.pin - 1) % n;
        QColor best = kPinColours[start];
        double bestDistance = -1.0;
        for (std::size_t k = 0; k < candidates.size(); ++k) {
            const QColor& candidate = k < n ? candidates[(start + k) % n] : candidates[k];
            double nearest = std::numeric_limits<double>::infinity();
            for (const QColor& t : taken) nearest = std::min(nearest, colourDistance(candidate, t));
            if (nearest >= kMinColourDistance) {
                best = candidate;
                break;
            }
            if (nearest > bestDistance) {
                bestDistance = nearest;
                best = candidate;
            }
        }
        pin.colour = best;
        taken.push_back(best);
    }
}

void SpectrumPlot::fillChart(QChart* chart, const std::vector<Curve>& curves) const {
    chart->removeAllSeries();
    for (QAbstractAxis* axis : chart->axes()) {
        chart->removeAxis(axis);
        delete axis;
    }
    auto* xAxis = new QValueAxis;
    chart->addAxis(xAxis, Qt::AlignBottom);
    // One value axis per unit shown: the left one always, the raw counts' and the gain's on the right.
    struct ValueAxis {
        QValueAxis* axis = nullptr;
        double min = 0, max = 1;
        bool any = false;
    };
    std::array<ValueAxis, 3> valueAxes{};
    const auto axisFor = [&](Axis which) -> ValueAxis& {
        ValueAxis& a = valueAxes[static_cast<std::size_t>(which)];
        if (!a.axis) {
            a.axis = new QValueAxis;
            chart->addAxis(a.axis, which == Axis::Value ? Qt::AlignLeft : Qt::AlignRight);
        }
        return a;
    };
    axisFor(Axis::Value);
    bool allHaveWavelengths = true;
    double xMin = 0, xMax = 1;
    bool first = true;
    auto attach = [&](QXYSeries* series, QValueAxis* yAxis) {
        chart->addSeries(series);
        series->attachAxis(xAxis);
        series->attachAxis(yAxis);
    };
    for (const Curve& curve : curves) {
        ValueAxis& y = axisFor(curve.axis);
        const bool haveWavelengths = curve.wavelengthsNm.size() == curve.values.size();
        allHaveWavelengths = allHaveWavelengths && haveWavelengths;
        QList<QPointF> points;
        points.reserve(static_cast<qsizetype>(curve.values.size()));
        for (std::size_t i = 0; i < curve.values.size(); ++i) {
            const QPointF p(haveWavelengths ? curve.wavelengthsNm[i] : static_cast<double>(i),
                            curve.values[i]);
            points.append(p);
            if (!std::isfinite(p.y())) continue;
            if (first) {
                xMin = xMax = p.x();
                first = false;
            }
            if (!y.any) {
                y.min = y.max = p.y();
                y.any = true;
            }
            xMin = std::min(xMin, p.x());
            xMax = std::max(xMax, p.x());
            y.min = std::min(y.min, p.y());
            y.max = std::max(y.max, p.y());
        }
        // One line per spectrometer where the bands overlap (VNIR, then SWIR from below the VNIR's end): one
        // line through the bands in file order would run back across the overlap.
        // A gap where a band holds no data (NaN) or a spectrum lacks bands (dropped from a library).
        const auto runs = drawnRuns(haveWavelengths ? std::span<const double>(curve.wavelengthsNm)
                                                    : std::span<const double>(),
                                    curve.values);
        for (std::size_t r = 0; r < runs.size(); ++r) {
            auto* series = new QLineSeries;
            series->setName(curve.name);
            if (r > 0) series->setProperty(kContinuedCurve, true);
            series->replace(points.mid(static_cast<qsizetype>(runs[r].first),
                                       static_cast<qsizetype>(runs[r].second - runs[r].first)));
            series->setPen(penOf(curve));
            attach(series, y.axis);
        }
        if (const int marker = markerOf(curve); marker >= 0 && !points.isEmpty()) {
            // A marker every few bands, offset per pin so that markers of pins on one line stay apart.
            auto* markers = new QScatterSeries;
            markers->setName(curve.name);
            markers->setMarkerShape(kChartMarkers[marker]);
            markers->setMarkerSize(9.0);
            markers->setColor(curve.colour);
            markers->setBorderColor(curve.colour.darker(150));
            const int step = std::max<int>(1, static_cast<int>(points.size()) / kMarkersPerCurve);
            for (int i = (curve.pin * step / 3) % step; i < points.size(); i += step)
                if (std::isfinite(points[i].y())) markers->append(points[i]);
            attach(markers, y.axis);
        }
    }
    if (xMax <= xMin) xMax = xMin + 1;
    xAxis->setRange(xMin, xMax);
    xAxis->setTitleText(allHaveWavelengths ? tr("Wavelength (nm)") : tr("Band"));
    const std::array<QString, 3> titles{valueTitle_, rawTitle_, gainAxisTitle()};
    for (std::size_t k = 0; k < valueAxes.size(); ++k) {
        ValueAxis& a = valueAxes[k];
        if (!a.axis) continue;
        if (a.max <= a.min) a.max = a.min + (a.min == 0 ? 1 : std::abs(a.min));
        a.axis->setRange(std::min(0.0, a.min), a.max * 1.05);
        a.axis->setTitleText(titles[k]);
        if (k == static_cast<std::size_t>(Axis::Value)) continue;
        a.axis->applyNiceNumbers();  // round ticks on the right: they do not line up with the left's anyway
        if (k == static_cast<std::size_t>(Axis::Gain)) a.axis->setLabelFormat(QStringLiteral("%.2g"));
    }
    chart->legend()->setVisible(false);
}

void SpectrumPlot::rebuild() {
    assignPinColours();
    const std::vector<Curve> shown = shownCurves();
    fillChart(chart_, shown);
    legend_->clear();
    for (const Curve& curve : shown) {
        auto* item =
            new QListWidgetItem(swatchIcon({curve.name, penOf(curve), markerOf(curve)}, legend_->iconSize()),
                                curve.name, legend_);
        item->setToolTip(curve.name);
    }
}

void SpectrumPlot::render(QPainter& painter, const QSizeF& size) const {
    const std::vector<Curve> shown = shownCurves();
    std::vector<LegendEntry> entries;
    for (const Curve& c : shown) entries.push_back({c.name, penOf(c), markerOf(c)});
    QFont font = legend_->font();
    const double margin = 8.0;
    const QRectF legendArea(0, margin, size.width(), size.height() - 2 * margin);
    // The legend takes what it needs on the right, up to 40 % of the width; the chart the rest.
    const double legendWidth = layoutLegend(nullptr, legendArea, size.width() * 0.4, entries, font);
    const QRectF chartRect(0, 0, size.width() - legendWidth - (legendWidth > 0 ? margin : 0), size.height());
    QChart chart;
    chart.setTitle(chart_->title());
    chart.setMargins(chart_->margins());
    chart.setBackgroundRoundness(0);
    fillChart(&chart, shown);
    QGraphicsScene scene;
    scene.addItem(&chart);
    chart.setGeometry(chartRect);
    QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);  // lay it out now: it is not shown
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(QRectF(QPointF(0, 0), size), Qt::white);
    scene.render(&painter, chartRect, chartRect);
    layoutLegend(&painter, legendArea.adjusted(chartRect.width() + margin, 0, 0, 0), size.width() * 0.4,
                 entries, font);
    painter.restore();
    scene.removeItem(&chart);
}

bool SpectrumPlot::exportCsv(const QString& path, QString* error) const {
    const std::vector<Curve> curves = shownCurves();
    bool allHaveWavelengths = true;
    for (const Curve& c : curves)
        allHaveWavelengths = allHaveWavelengths && c.wavelengthsNm.size() == c.values.size();
    // Rows: every x any curve has; wavelengths closer than kTolerance nm (the same band written with another
    // rounding, as ENVI headers do) share a row. No value is interpolated.
    constexpr double kTolerance = 1e-3;
    auto xOf = [&](const Curve& c, std::size_t i) {
        return allHaveWavelengths ? c.wavelengthsNm[i] : static_cast<double>(i);
    };
    std::vector<double> xs;
    for (const Curve& c : curves)
        for (std::size_t i = 0; i < c.values.size(); ++i) xs.push_back(xOf(c, i));
    std::sort(xs.begin(), xs.end());
    std::vector<double> rowX;
    for (double x : xs)
        if (rowX.empty() || x - rowX.back() > kTolerance) rowX.push_back(x);
    const double missing = std::numeric_limits<double>::quiet_NaN();
    std::vector<std::vector<double>> rows(rowX.size(), std::vector<double>(curves.size(), missing));
    for (std::size_t k = 0; k < curves.size(); ++k)
        for (std::size_t i = 0; i < curves[k].values.size(); ++i) {
            const double x = xOf(curves[k], i);
            const auto row = std::lower_bound(rowX.begin(), rowX.end(), x - kTolerance);
            if (row != rowX.end()) rows[row - rowX.begin()][k] = curves[k].values[i];
        }
    QString text;
    QTextStream out(&text);
    out << (allHaveWavelengths ? "wavelength_nm" : "band");
    for (const Curve& c : curves) out << ',' << csvField(c.name);
    out << '\n';
    for (std::size_t r = 0; r < rowX.size(); ++r) {
        out << QString::number(rowX[r], 'g', 10);
        for (double v : rows[r]) out << ',' << (std::isnan(v) ? QString() : QString::number(v, 'g', 10));
        out << '\n';
    }
    out.flush();
    try {  // the one staged writer: an existing file is replaced only by a complete one
        const QByteArray bytes = text.toUtf8();
        writeFileAtomically(path.toStdString(),
                            std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
    } catch (const Error& e) {
        if (error) *error = tr("Cannot write %1: %2").arg(path, QString::fromStdString(e.what()));
        return false;
    }
    return true;
}

namespace {
// Written whole or not at all: an existing file is replaced only by a complete one.
bool saveAtomically(const QString& path, const QByteArray& bytes) {
    try {
        writeFileAtomically(path.toStdString(),
                            std::string_view(bytes.constData(), static_cast<std::size_t>(bytes.size())));
        return true;
    } catch (const Error&) {
        return false;
    }
}
}  // namespace

bool SpectrumPlot::exportPng(const QString& path, QSize sizePx, double dpi) const {
    constexpr double kScreenDpi = 96.0;  // the device-independent pixel the layout is made in
    if (sizePx.isEmpty()) sizePx = view_->size() * view_->devicePixelRatioF();
    if (!(dpi > 0)) dpi = kScreenDpi;
    QImage image(sizePx, QImage::Format_RGB32);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        const double scale = dpi / kScreenDpi;
        painter.scale(scale, scale);
        render(painter, QSizeF(sizePx) / scale);
    }
    // Recorded only now: fonts painted on an image of 300 dpi would grow by the painter's scale once more.
    constexpr double kInchesPerMetre = 1.0 / 0.0254;
    image.setDotsPerMeterX(static_cast<int>(std::lround(dpi * kInchesPerMetre)));
    image.setDotsPerMeterY(static_cast<int>(std::lround(dpi * kInchesPerMetre)));
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!image.save(&buffer, "PNG")) return false;
    return saveAtomically(path, bytes);
}

bool SpectrumPlot::exportSvg(const QString& path) const {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    const QSize size = view_->size().expandedTo(QSize(640, 400)) + QSize(legend_->width(), 0);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(0, 0), size));
    generator.setTitle(tr("Spectra"));
    generator.setDescription(tr("Spectral plot exported by Spectramap"));
    {
        QPainter painter(&generator);
        render(painter, QSizeF(size));
    }
    return saveAtomically(path, bytes);
}

void SpectrumPlot::exportWithDialog(bool plot) {
    QString selectedFilter;
    const QString path =
        plot ? QFileDialog::getSaveFileName(this, tr("Export plot"), QStringLiteral("spectra.png"),
                                            tr("PNG images (*.png);;SVG drawings (*.svg)"), &selectedFilter)
             : QFileDialog::getSaveFileName(this, tr("Export spectra"), QStringLiteral("spectra.csv"),
                                            tr("CSV files (*.csv)"));
    if (path.isEmpty()) return;
    QString error;
    bool ok = false;
    if (!plot)
        ok = exportCsv(path, &error);
    else if (path.endsWith(".svg", Qt::CaseInsensitive))
        ok = exportSvg(path);
    else if (const auto size = PlotExportDialog::ask(this))
        ok = exportPng(path, size->pixels, size->dpi);
    else
        return;
    if (!ok)
        QMessageBox::critical(this, tr("Export failed"),
                              error.isEmpty() ? tr("Cannot write %1").arg(path) : error);
}

bool SpectrumPlot::eventFilter(QObject* watched, QEvent* event) {
    if (watched == view_->viewport() && event->type() == QEvent::MouseMove) {
        const QPointF pos = static_cast<QMouseEvent*>(event)->position();
        const QPointF value = chart_->mapToValue(view_->mapToScene(pos.toPoint()));
        const bool inside = chart_->plotArea().contains(view_->mapToScene(pos.toPoint()));
        emit wavelengthHovered(inside ? value.x() : std::numeric_limits<double>::quiet_NaN());
    } else if (watched == view_->viewport() && event->type() == QEvent::Leave) {
        emit wavelengthHovered(std::numeric_limits<double>::quiet_NaN());
    }
    return QWidget::eventFilter(watched, event);
}

}  // namespace spectramap::gui
