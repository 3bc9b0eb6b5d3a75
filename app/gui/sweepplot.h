#pragma once
// The threshold sweep as a chart: overall accuracy, kappa and the unknown fraction (0..1) against the
// threshold in the classifier's display unit, with a vertical marker at the chosen threshold. A click on the
// plot area chooses the threshold there.
#include <QChartView>

#include <vector>

#include "evaluate/thresholdsweep.h"
#include "plugin/pluginmetadata.h"

class QLineSeries;
class QValueAxis;

namespace spectramap::gui {

class SweepPlot : public QChartView {
    Q_OBJECT
  public:
    explicit SweepPlot(QWidget* parent = nullptr);

    // Rows in the natural unit; shown in `info`'s display unit.
    void setSweep(const std::vector<SweepRow>& rows, const ThresholdInfo& info);
    void setMarker(double displayThreshold);

    QLineSeries* overallAccuracySeries() const { return oa_; }
    QLineSeries* kappaSeries() const { return kappa_; }
    QLineSeries* unknownSeries() const { return unknown_; }
    QLineSeries* markerSeries() const { return markerLine_; }
    QValueAxis* thresholdAxis() const { return xAxis_; }

  signals:
    void thresholdClicked(double displayThreshold);

  protected:
    void mousePressEvent(QMouseEvent* event) override;

  private:
    QLineSeries* oa_ = nullptr;
    QLineSeries* kappa_ = nullptr;
    QLineSeries* unknown_ = nullptr;
    QLineSeries* markerLine_ = nullptr;
    QValueAxis* xAxis_ = nullptr;
    QValueAxis* yAxis_ = nullptr;
    double marker_ = 0;
};

}  // namespace spectramap::gui
