#pragma once
// The spectral plot panel: wavelength (nm) against data value for the picked pixel, pinned pixels and the
// library's references at once, with a legend, distinct colours and line styles, and PNG / SVG / CSV export.
#include <QColor>
#include <QWidget>

#include <vector>

class QChart;
class QChartView;
class QCheckBox;
class QToolButton;

namespace spectramap::gui {

class SpectrumPlot : public QWidget {
    Q_OBJECT
  public:
    enum class CurveKind { Pixel, Pinned, Reference, ClassMean };
    struct Curve {
        QString name;
        CurveKind kind = CurveKind::Reference;
        std::vector<double> wavelengthsNm;  // empty or one per value; empty: the x axis is the band index
        std::vector<double> values;
        QColor colour;
        Qt::PenStyle style = Qt::SolidLine;
    };

    explicit SpectrumPlot(QWidget* parent = nullptr);

    // The picked pixel's curve (replaces the previous pick).
    void setPixelSpectrum(const QString& name, const std::vector<double>& wavelengthsNm,
                          const std::vector<double>& values);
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
    bool exportPng(const QString& path) const;
    bool exportSvg(const QString& path) const;
    QChartView* chartView() const { return view_; }

  signals:
    void wavelengthHovered(double wavelengthNm);  // NaN when outside the plot

  protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

  private:
    void rebuild();
    void rescaleAxes();
    void exportWithDialog(bool png);

    std::vector<Curve> curves_;
    bool referencesVisible_ = true;
    bool classMeansVisible_ = false;
    int pinCount_ = 0;
    QChart* chart_ = nullptr;
    QChartView* view_ = nullptr;
    QToolButton* pinButton_ = nullptr;
    QCheckBox* referencesCheck_ = nullptr;
    QCheckBox* meansCheck_ = nullptr;
};

}  // namespace spectramap::gui
