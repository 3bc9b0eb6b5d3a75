#pragma once
// The spectral plot panel: wavelength (nm) against data value for the picked pixel, pinned pixels and the
// library's references at once, with a legend that lists every curve, distinct colours and line styles, and
// PNG (any size and resolution) / SVG / CSV export. On a calibrated frame the value axis is reflectance, the
// picked pixel is shown calibrated and raw (its digital numbers on an axis of their own, on the right), and
// the calibration's per-band gain on a third axis.
#include <QColor>
#include <QWidget>

#include <vector>

#include "cube/valueunit.h"

class QChart;
class QChartView;
class QCheckBox;
class QListWidget;
class QPainter;
class QToolButton;

namespace spectramap {
class Cube;
}

namespace spectramap::gui {

class SpectrumPlot : public QWidget {
    Q_OBJECT
  public:
    enum class CurveKind { Pixel, Pinned, Reference, ClassMean, RawPixel, Gain };
    // Which value axis a curve is drawn against: the left one (the cube's unit, reflectance when calibrated),
    // the raw counts' (right) or the calibration gain's (right, outside).
    enum class Axis { Value, Raw, Gain };
    struct Curve {
        QString name;
        CurveKind kind = CurveKind::Reference;
        Axis axis = Axis::Value;
        std::vector<double> wavelengthsNm;  // empty or one per value; empty: the x axis is the band index
        std::vector<double> values;
        QColor colour;
        Qt::PenStyle style = Qt::SolidLine;
        int pin = 0;     // 1, 2, ... for pinned curves: their marker shape and colour come from this
        QString source;  // the frame or cube the curve was picked in
    };
    // Pinned curves carry a marker shape each (circle, square, triangle, diamond, star, pentagon).
    static constexpr int kMarkerShapes = 6;

    explicit SpectrumPlot(QWidget* parent = nullptr);

    // A new cube is shown: the picked pixel's curve goes (pins stay, named with their frame), the value axis
    // takes the cube's unit, and later picks are named with title.
    void setShownCube(const QString& title, const Cube& cube);
    // The value axis title for a unit: "Reflectance", "Radiance (W/...)", "Digital number (DN)", ...
    static QString valueAxisTitle(const ValueUnit& unit);
    QString valueAxisTitle() const { return valueTitle_; }
    // The picked pixel's curve (replaces the previous pick). rawValues: with a calibration, the pixel's raw
    // counts, drawn against the raw axis beside its calibrated values.
    void setPixelSpectrum(const QString& name, const std::vector<double>& wavelengthsNm,
                          const std::vector<double>& values, const std::vector<double>& rawValues = {});
    // The shown frame is calibrated: the value axis is reflectance and the gain (reflectance per DN, one per
    // band) is plotted; clearCalibration: the cube's own values again.
    void setCalibration(const std::vector<double>& wavelengthsNm, const std::vector<double>& gain);
    void clearCalibration();
    bool isCalibrated() const { return calibrated_; }
    void setGainVisible(bool visible);
    // The axis titles: the left one (valueAxisTitle()), the raw counts' and the gain's.
    QString rawAxisTitle() const { return rawTitle_; }
    static QString gainAxisTitle();
    // Keeps a copy of the picked pixel with its own colour and line style; false when nothing is picked.
    bool pinPixel();
    void clearPinned();
    // The library's references (replaces all of them).
    void setReferences(std::vector<Curve> references);
    void setReferencesVisible(bool visible);
    // Mean spectra of the classified pixels of each class (replaces all of them); hidden until switched on.
    void setClassMeans(std::vector<Curve> means);
    void setClassMeansVisible(bool visible);
    // Replaces the curve called name (or adds it as a reference).
    void showSpectrum(const QString& name, const std::vector<double>& wavelengthsNm,
                      const std::vector<double>& values, const QColor& colour);
    void clear();

    int curveCount() const;          // curves shown
    QStringList curveNames() const;  // in legend order
    std::vector<Curve> shownCurves() const;

    // wavelength_nm (or band) column, then one column per shown curve; empty cells where a curve has no
    // value.
    bool exportCsv(const QString& path, QString* error = nullptr) const;
    // An image of sizePx pixels (the plot's on-screen size when empty) for dpi dots per inch: text and lines
    // keep their printed size, so a 3000 x 1800 px image at 300 dpi is a 10 x 6 inch figure.
    bool exportPng(const QString& path, QSize sizePx = {}, double dpi = 96.0) const;
    bool exportSvg(const QString& path) const;
    QChartView* chartView() const { return view_; }
    // Every shown curve, with its pen and marker, in a scrolling list beside the chart.
    QListWidget* legendList() const { return legend_; }
    // Draws the plot with its full legend (in columns, as many as it needs) into painter over a
    // size.width() x size.height() area in device-independent pixels.
    void render(QPainter& painter, const QSizeF& size) const;

  signals:
    void wavelengthHovered(double wavelengthNm);  // NaN when outside the plot

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void rebuild();
    void assignPinColours();
    void fillChart(QChart* chart, const std::vector<Curve>& curves) const;
    void exportWithDialog(bool png);
    void removeKind(CurveKind kind);

    std::vector<Curve> curves_;
    QString source_;
    QString valueTitle_;
    QString cubeTitle_;  // the shown cube's own unit
    QString rawTitle_;
    bool calibrated_ = false;
    bool gainVisible_ = true;
    QCheckBox* gainCheck_ = nullptr;
    bool referencesVisible_ = true;
    bool classMeansVisible_ = false;
    int pinCount_ = 0;
    QChart* chart_ = nullptr;
    QChartView* view_ = nullptr;
    QListWidget* legend_ = nullptr;
    QToolButton* pinButton_ = nullptr;
    QCheckBox* referencesCheck_ = nullptr;
    QCheckBox* meansCheck_ = nullptr;
};

}  // namespace spectramap::gui
