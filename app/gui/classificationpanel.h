#pragma once
// The classification dock's controls: classifier (from the loaded plugins), threshold in the plugin's display
// unit (slider and spin box), overlay opacity, edge toggle, legend and a status line. Changes are debounced
// into one runRequested() signal; the panel itself classifies nothing.
#include <QWidget>

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "classificationsettings.h"
#include "classify/spectralclassifier.h"
#include "plugin/pluginmetadata.h"
#include "segment/boundaryapproximation.h"
#include "spectral/spectrallibrary.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;
class QLabel;
class QListWidget;
class QSlider;
class QTimer;

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

class BandSelectionForm;
class ClassThresholdTable;

class ClassificationPanel : public QWidget {
    Q_OBJECT
  public:
    static constexpr int kDebounceMs = 150;

    explicit ClassificationPanel(QWidget* parent = nullptr);
    // Lists the registry's loaded classifiers; selects SAM when there is one.
    void setRegistry(const PluginRegistry& registry);

    // Everything the classification is run with, as one value; setSettings selects the classifier (when
    // loaded), then sets its threshold and the rest. settingsChanged() follows any change, at once.
    ClassificationSettings settings() const;
    void setSettings(const ClassificationSettings& settings);

    std::string classifierId() const;
    bool selectClassifier(const std::string& id);
    double threshold() const;  // in the classifier's natural unit (what its scores come in)
    void setDisplayThreshold(double value);
    double displayThreshold() const;
    double overlayOpacity() const;  // 0..1
    bool edgesShown() const;
    // Per-class overrides: class id -> threshold in natural units.
    std::map<int, double> classThresholds() const;
    ClassThresholdTable* classThresholdTable() const { return classThresholds_; }
    BandSelectionForm* bandSelectionForm() const { return bandSelection_; }
    // The shown cube and its own band mask (or why it has none), for the Bands tab's list of the bands left
    // out.
    void setShownCube(std::shared_ptr<const Cube> cube, std::optional<BandMask> dataBands,
                      const QString& problem);

    // Vectorizing the shown frame: the area filter (m^2 on the ground, 0 = off), the approximation
    // (nullopt = exact pixel boundaries) and its tolerance, and which polygons to draw.
    double minAreaM2() const;
    std::optional<ApproximationMethod> approximation() const;
    double tolerancePx() const;
    bool exactPolygonsShown() const;
    bool approximatedPolygonsShown() const;
    // Height and field of view for the area filter: from the flight's telemetry when it has some (then the
    // spin boxes show it read-only), else what the user enters for a lone cube.
    void setFrameGeometry(std::optional<double> heightAglM, std::optional<double> fovDeg);
    double heightAglM() const;
    double fovDeg() const;
    QDoubleSpinBox* minAreaSpinBox() const { return minAreaSpin_; }
    QSpinBox* majoritySpinBox() const { return majoritySpin_; }
    QComboBox* approximationCombo() const { return approximationCombo_; }
    QDoubleSpinBox* toleranceSpinBox() const { return toleranceSpin_; }
    QCheckBox* exactPolygonsCheckBox() const { return exactPolygonsCheck_; }
    QCheckBox* approximatedPolygonsCheckBox() const { return approxPolygonsCheck_; }

    // The legend: unknown first, then every class; with a result, the share of pixels of each.
    void setLegend(const SpectralLibrary& library, const ClassificationResult* result = nullptr);
    void setStatus(const QString& text);
    QString status() const;

    // Starts (or restarts) the debounce timer; runRequested() follows when it runs out.
    void scheduleRun();

    QComboBox* classifierCombo() const { return classifierCombo_; }
    QDoubleSpinBox* thresholdSpinBox() const { return thresholdSpin_; }
    QSlider* thresholdSlider() const { return thresholdSlider_; }
    QSlider* opacitySlider() const { return opacitySlider_; }
    QCheckBox* edgesCheckBox() const { return edgesCheck_; }
    QListWidget* legendList() const { return legend_; }

  signals:
    void settingsChanged();
    void runRequested();
    void opacityChanged(double opacity);
    void edgesToggled(bool shown);
    void polygonsToggled();

  private:
    void classifierChanged();
    double sliderTopDisplay() const;
    void syncSliderFromSpin();
    void syncSpinFromSlider(int position);

    const PluginRegistry* registry_ = nullptr;
    std::optional<ThresholdInfo> thresholdInfo_;
    QComboBox* classifierCombo_ = nullptr;
    QLabel* unitLabel_ = nullptr;
    QDoubleSpinBox* thresholdSpin_ = nullptr;
    QSlider* thresholdSlider_ = nullptr;
    QSlider* opacitySlider_ = nullptr;
    QCheckBox* edgesCheck_ = nullptr;
    ClassThresholdTable* classThresholds_ = nullptr;
    BandSelectionForm* bandSelection_ = nullptr;
    QDoubleSpinBox* minAreaSpin_ = nullptr;
    QSpinBox* majoritySpin_ = nullptr;
    QComboBox* approximationCombo_ = nullptr;
    QDoubleSpinBox* toleranceSpin_ = nullptr;
    QCheckBox* exactPolygonsCheck_ = nullptr;
    QCheckBox* approxPolygonsCheck_ = nullptr;
    QDoubleSpinBox* heightSpin_ = nullptr;
    QDoubleSpinBox* fovSpin_ = nullptr;
    QListWidget* legend_ = nullptr;
    QLabel* statusLabel_ = nullptr;
    QTimer* debounce_ = nullptr;
};

}  // namespace spectramap::gui
