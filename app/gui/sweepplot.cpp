#include "sweepplot.h"

#include <QChart>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMouseEvent>
#include <QValueAxis>

#include <cmath>

namespace spectramap::gui {

namespace {
QLineSeries* makeSeries(const QString& name, const QColor& colour, Qt::PenStyle style = Qt::SolidLine) {
    auto* series = new QLineSeries;
    series->setName(name);
    QPen pen(colour, 2.2);
    pen.setStyle(style);
    series->setPen(pen);
    return series;
}
}  // namespace

SweepPlot::SweepPlot(QWidget* parent) : QChartView(parent) {
    auto* chart = new QChart;
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->legend()->setAlignment(Qt::AlignBottom);
    // Colours as the CLI's sweep PNG: OA blue, kappa green, unknown orange.
    oa_ = makeSeries(tr("Overall accuracy"), QColor(31, 119, 180));
    kappa_ = makeSeries(tr("Kappa"), QColor(44, 160, 44));
    unknown_ = makeSeries(tr("Unknown fraction"), QColor(255, 127, 14));
    markerLine_ = makeSeries(tr("Chosen threshold"), QColor(200, 30, 30), Qt::DashLine);
    xAxis_ = new QValueAxis;
    xAxis_->setTitleText(tr("Threshold"));
    xAxis_->setLabelFormat("%.3g");
    yAxis_ = new QValueAxis;
    yAxis_->setRange(0.0, 1.0);
    yAxis_->setTickCount(6);
    yAxis_->setLabelFormat("%.1f");
    yAxis_->setTitleText(tr("Fraction (0 to 1)"));
    chart->addAxis(xAxis_, Qt::AlignBottom);
    chart->addAxis(yAxis_, Qt::AlignLeft);
    for (QLineSeries* s : {oa_, kappa_, unknown_, markerLine_}) {
        chart->addSeries(s);
        s->attachAxis(xAxis_);
        s->attachAxis(yAxis_);
    }
    setChart(chart);
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(360, 260);
    setToolTip(tr("Click to choose a threshold"));
}

void SweepPlot::setSweep(const std::vector<SweepRow>& rows, const ThresholdInfo& info) {
    QList<QPointF> oa, kappa, unknown;
    for (const SweepRow& row : rows) {
        const double t = info.toDisplay(row.threshold);
        // NaN (undefined, e.g. nothing accepted) breaks a line series: such points are left out.
        if (std::isfinite(row.overallAccuracy)) oa << QPointF(t, row.overallAccuracy);
        if (std::isfinite(row.kappa)) kappa << QPointF(t, std::max(row.kappa, 0.0));
        if (std::isfinite(row.unknownFraction)) unknown << QPointF(t, row.unknownFraction);
    }
    oa_->replace(oa);
    kappa_->replace(kappa);
    unknown_->replace(unknown);
    const QString unit = QString::fromStdString(info.displayUnit);
    xAxis_->setTitleText(unit.isEmpty() ? tr("Threshold") : tr("Threshold (%1)").arg(unit));
    if (!rows.empty()) {
        const double lo = info.toDisplay(rows.front().threshold), hi = info.toDisplay(rows.back().threshold);
        xAxis_->setRange(lo, hi > lo ? hi : lo + 1.0);
        xAxis_->applyNiceNumbers();
    }
    setMarker(marker_);
}

void SweepPlot::setMarker(double displayThreshold) {
    marker_ = displayThreshold;
    markerLine_->replace(QList<QPointF>{{displayThreshold, 0.0}, {displayThreshold, 1.0}});
}

void SweepPlot::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton && chart()->plotArea().contains(event->position())) {
        const double t = chart()->mapToValue(event->position(), oa_).x();
        setMarker(t);
        emit thresholdClicked(t);
        event->accept();
        return;
    }
    QChartView::mousePressEvent(event);
}

}  // namespace spectramap::gui
