#pragma once
// The Calibration dialog's plot of a computed calibration per band: the gain (reflectance per DN, left axis)
// and, for an empirical line, the offset and the RMS residual of the fit (reflectance, right axis).
#include <QChartView>
#include <QStringList>

#include <vector>

#include "calibrate/radiometry.h"

namespace spectramap::gui {

class CalibrationPlot : public QChartView {
    Q_OBJECT
  public:
    explicit CalibrationPlot(QWidget* parent = nullptr);
    // wavelengthsNm: one per band, else the x axis is the band number.
    void setCalibration(const StoredCalibration& calibration, const std::vector<double>& wavelengthsNm);
    void clear();
    QStringList seriesNames() const;
    // The titles of the value axes: left, then right (empty without an empirical line).
    QStringList axisTitles() const;
};

}  // namespace spectramap::gui
