#include "calibrationplot.h"

#include <QChart>
#include <QLineSeries>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace spectramap::gui {

namespace {
// The series over the bands, with the range of its finite values widened into [lo, hi].
QLineSeries* bandSeries(const QString& name, const std::vector<double>& values, const std::vector<double>& xs,
                        const QPen& pen, double& lo, double& hi) {
    auto* series = new QLineSeries;
    series->setName(name);
    series->setPen(pen);
    for (std::size_t b = 0; b < values.size(); ++b) {
        if (!std::isfinite(values[b])) continue;
        series->append(xs[b], values[b]);
        lo = std::min(lo, values[b]);
        hi = std::max(hi, values[b]);
    }
    return series;
}

// From 0 (or below it, for negative values) to a little over the largest value, on round ticks.
void setPaddedRange(QValueAxis* axis, double lo, double hi) {
    if (!(hi > lo)) hi = lo + (lo == 0 ? 1.0 : std::abs(lo));
    const double pad = 0.05 * (hi - lo);
    axis->setRange(lo >= 0 ? 0.0 : lo - pad, hi <= 0 ? 0.0 : hi + pad);
    axis->applyNiceNumbers();
}
}  // namespace

CalibrationPlot::CalibrationPlot(QWidget* parent) : QChartView(new QChart, parent) {
    setObjectName("calibrationPlot");
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(420, 260);
    chart()->setMargins(QMargins(4, 4, 4, 4));
    clear();
}

void CalibrationPlot::clear() {
    chart()->removeAllSeries();
    for (QAbstractAxis* axis : chart()->axes()) {
        chart()->removeAxis(axis);
        delete axis;
    }
    chart()->setTitle(tr("Compute a calibration to see its gain per band"));
    chart()->legend()->setVisible(false);
}

void CalibrationPlot::setCalibration(const StoredCalibration& stored,
                                     const std::vector<double>& wavelengthsNm) {
    clear();
    const RadiometricCalibration& c = stored.calibration;
    const bool haveWavelengths = wavelengthsNm.size() == c.gain.size();
    std::vector<double> xs(c.gain.size());
    for (std::size_t b = 0; b < xs.size(); ++b) xs[b] = haveWavelengths ? wavelengthsNm[b] : double(b + 1);
    auto* x = new QValueAxis;
    x->setTitleText(haveWavelengths ? tr("Wavelength (nm)") : tr("Band"));
    if (!xs.empty()) x->setRange(xs.front(), std::max(xs.back(), xs.front() + 1));
    chart()->addAxis(x, Qt::AlignBottom);

    auto* gainAxis = new QValueAxis;
    gainAxis->setTitleText(tr("Gain (reflectance per DN)"));
    gainAxis->setLabelFormat(QStringLiteral("%.2g"));
    chart()->addAxis(gainAxis, Qt::AlignLeft);
    double lo = 0, hi = 0;
    QPen gainPen(QColor(30, 90, 200), 2);
    QLineSeries* gain = bandSeries(tr("Gain"), c.gain, xs, gainPen, lo, hi);
    chart()->addSeries(gain);
    gain->attachAxis(x);
    gain->attachAxis(gainAxis);
    setPaddedRange(gainAxis, lo, hi);

    const bool line = stored.method == CalibrationMethod::EmpiricalLine;
    if (line) {
        // Offset and residual share a unit (reflectance), so one axis on the right.
        auto* reflectanceAxis = new QValueAxis;
        reflectanceAxis->setTitleText(tr("Offset, RMS residual (reflectance)"));
        reflectanceAxis->setLabelFormat(QStringLiteral("%.2g"));
        chart()->addAxis(reflectanceAxis, Qt::AlignRight);
        double rlo = 0, rhi = 0;
        QPen offsetPen(QColor(20, 140, 60), 1.5, Qt::DashLine);
        QPen residualPen(QColor(200, 40, 40), 1.5, Qt::DotLine);
        for (QLineSeries* s :
             {bandSeries(tr("Offset"), c.offset, xs, offsetPen, rlo, rhi),
              bandSeries(tr("RMS residual"), stored.rmsResidual, xs, residualPen, rlo, rhi)}) {
            chart()->addSeries(s);
            s->attachAxis(x);
            s->attachAxis(reflectanceAxis);
        }
        setPaddedRange(reflectanceAxis, rlo, rhi);
    }
    chart()->setTitle(line ? tr("Empirical line: gain, offset and residual per band")
                           : tr("White reference: gain per band"));
    chart()->legend()->setVisible(true);
    chart()->legend()->setAlignment(Qt::AlignBottom);
}

QStringList CalibrationPlot::seriesNames() const {
    QStringList names;
    for (QAbstractSeries* s : chart()->series()) names << s->name();
    return names;
}

QStringList CalibrationPlot::axisTitles() const {
    QStringList titles;
    for (Qt::Alignment side : {Qt::AlignLeft, Qt::AlignRight})
        for (QAbstractAxis* axis : chart()->axes(Qt::Vertical))
            if (axis->alignment() == side) titles << axis->titleText();
    return titles;
}

}  // namespace spectramap::gui
