#include "spectrumplot.h"

#include <QBuffer>
#include <QMessageBox>
#include <QPainter>
#include <QSvgGenerator>

#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QFile>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLegend>
#include <QLineSeries>
#include <QMouseEvent>
#include <QTextStream>
#include <QToolButton>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include "util/atomicfile.h"
#include "util/error.h"

namespace spectramap::gui {

namespace {
// Pinned curves: colours far from the usual class colours, and a line style each, so they read apart in
// print.
const QColor kPinColours[] = {QColor(0, 0, 0),      QColor(230, 25, 75),  QColor(0, 130, 200),
                              QColor(60, 180, 75),  QColor(145, 30, 180), QColor(245, 130, 48),
                              QColor(70, 240, 240), QColor(128, 128, 0)};
const Qt::PenStyle kPinStyles[] = {Qt::DashLine, Qt::DotLine, Qt::DashDotLine, Qt::DashDotDotLine};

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
    chart_->legend()->setVisible(true);
    chart_->legend()->setAlignment(Qt::AlignRight);
    // Many curves at once: a compact legend still fits beside a short plot (Qt hides one that does not fit).
    QFont legendFont = chart_->legend()->font();
    legendFont.setPointSizeF(std::max(6.0, legendFont.pointSizeF() - 2.0));
    chart_->legend()->setFont(legendFont);
    chart_->setMargins(QMargins(4, 4, 4, 4));
    auto* xAxis = new QValueAxis;
    xAxis->setTitleText(tr("Wavelength (nm)"));
    auto* yAxis = new QValueAxis;
    yAxis->setTitleText(tr("Value"));
    chart_->addAxis(xAxis, Qt::AlignBottom);
    chart_->addAxis(yAxis, Qt::AlignLeft);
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
    connect(pngButton, &QToolButton::clicked, this, [this] { exportWithDialog(true); });
    connect(csvButton, &QToolButton::clicked, this, [this] { exportWithDialog(false); });

    auto* tools = new QHBoxLayout;
    tools->addWidget(pinButton_);
    tools->addWidget(clearButton);
    tools->addWidget(referencesCheck_);
    tools->addWidget(meansCheck_);
    tools->addStretch(1);
    tools->addWidget(pngButton);
    tools->addWidget(csvButton);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(tools);
    layout->addWidget(view_, 1);
}

void SpectrumPlot::setPixelSpectrum(const QString& name, const std::vector<double>& wavelengthsNm,
                                    const std::vector<double>& values) {
    std::erase_if(curves_, [](const Curve& c) { return c.kind == CurveKind::Pixel; });
    Curve curve{name, CurveKind::Pixel, wavelengthsNm, values, Qt::black, Qt::SolidLine};
    curves_.insert(curves_.begin(), std::move(curve));
    pinButton_->setEnabled(true);
    rebuild();
}

bool SpectrumPlot::pinPixel() {
    const auto pixel = std::find_if(curves_.begin(), curves_.end(),
                                    [](const Curve& c) { return c.kind == CurveKind::Pixel; });
    if (pixel == curves_.end()) return false;
    Curve pinned = *pixel;
    pinned.kind = CurveKind::Pinned;
    pinned.name = tr("Pin %1: %2").arg(pinCount_ + 1).arg(pixel->name);
    pinned.colour = kPinColours[(pinCount_ + 1) % std::size(kPinColours)];
    pinned.style = kPinStyles[pinCount_ % std::size(kPinStyles)];
    ++pinCount_;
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
    curves_.push_back(Curve{name, CurveKind::Reference, wavelengthsNm, values, colour, Qt::SolidLine});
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
            (c.kind != CurveKind::ClassMean || classMeansVisible_))
            shown.push_back(c);
    return shown;
}

int SpectrumPlot::curveCount() const {
    return static_cast<int>(chart_->series().size());
}

QStringList SpectrumPlot::curveNames() const {
    QStringList names;
    for (auto* s : chart_->series()) names << s->name();
    return names;
}

void SpectrumPlot::rebuild() {
    chart_->removeAllSeries();
    bool allHaveWavelengths = true;
    for (const Curve& curve : shownCurves()) {
        auto* series = new QLineSeries;
        series->setName(curve.name);
        const bool haveWavelengths = curve.wavelengthsNm.size() == curve.values.size();
        allHaveWavelengths = allHaveWavelengths && haveWavelengths;
        QList<QPointF> points;
        points.reserve(static_cast<qsizetype>(curve.values.size()));
        for (std::size_t i = 0; i < curve.values.size(); ++i)
            points.append(
                QPointF(haveWavelengths ? curve.wavelengthsNm[i] : static_cast<double>(i), curve.values[i]));
        series->replace(points);
        QPen pen(curve.colour);
        pen.setStyle(curve.style);
        pen.setWidthF(curve.kind == CurveKind::Pixel ? 2.5 : curve.kind == CurveKind::Pinned ? 2.0 : 1.5);
        series->setPen(pen);
        chart_->addSeries(series);
        series->attachAxis(chart_->axes(Qt::Horizontal).front());
        series->attachAxis(chart_->axes(Qt::Vertical).front());
    }
    chart_->axes(Qt::Horizontal)
        .front()
        ->setTitleText(allHaveWavelengths ? tr("Wavelength (nm)") : tr("Band"));
    rescaleAxes();
}

void SpectrumPlot::rescaleAxes() {
    double xMin = 0, xMax = 1, yMin = 0, yMax = 1;
    bool first = true;
    for (auto* s : chart_->series()) {
        for (const QPointF& p : static_cast<QLineSeries*>(s)->points()) {
            if (first) {
                xMin = xMax = p.x();
                yMin = yMax = p.y();
                first = false;
            }
            xMin = std::min(xMin, p.x());
            xMax = std::max(xMax, p.x());
            yMin = std::min(yMin, p.y());
            yMax = std::max(yMax, p.y());
        }
    }
    if (xMax <= xMin) xMax = xMin + 1;
    if (yMax <= yMin) yMax = yMin + 1;
    chart_->axes(Qt::Horizontal).front()->setRange(xMin, xMax);
    chart_->axes(Qt::Vertical).front()->setRange(std::min(0.0, yMin), yMax * 1.05);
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

bool SpectrumPlot::exportPng(const QString& path) const {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    if (!view_->grab().save(&buffer, "PNG")) return false;
    return saveAtomically(path, bytes);
}

bool SpectrumPlot::exportSvg(const QString& path) const {
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(view_->size());
    generator.setViewBox(QRect(QPoint(0, 0), view_->size()));
    generator.setTitle(tr("Spectra"));
    generator.setDescription(tr("Spectral plot exported by Spectramap"));
    {
        QPainter painter(&generator);
        view_->render(&painter);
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
    else
        ok = exportPng(path);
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
