#pragma once
// Accuracy assessment, two tabs. Frame: the shown cube against a ground-truth raster of its size, the
// confusion matrix as a heat map, overall accuracy, kappa, mean IoU, the unknown fraction, per-class figures
// and the threshold sweep; a truth without class names gets a class mapping table the user fills. Map: the
// processed flight's stitched map against a georeferenced truth (MapAccuracyPanel); a map-level truth given
// to the Frame tab switches there. The work runs off the GUI thread; closing or canceling never waits for it.
// The truth paths are remembered between openings.
#include <QDialog>

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "accuracyjob.h"
#include "backgroundjob.h"
#include "map/semanticmap.h"
#include "plugin/pluginmetadata.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QGroupBox;
class QTabWidget;
class QTableWidget;

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

class ConfusionHeatMap;
class MapAccuracyPanel;
class SweepPlot;

class AccuracyDialog : public QDialog {
    Q_OBJECT
  public:
    // `threshold` in the classifier's natural unit; `info` gives its display unit and range.
    AccuracyDialog(std::shared_ptr<const Cube> cube, SpectralLibrary library,
                   std::shared_ptr<const PluginRegistry> registry, std::string classifierId, double threshold,
                   ThresholdInfo info, QWidget* parent = nullptr);
    ~AccuracyDialog() override;

    // Tests run without modal dialogs: errors are shown in the dialog only (and kept in lastError()).
    void setDialogsEnabled(bool enabled);
    QString lastError() const { return lastError_; }

    bool isBusy() const { return job_->isRunning(); }
    // The frame assessed: the shown cube, calibrated when its flight is.
    const std::shared_ptr<const Cube>& cube() const { return cube_; }
    const AccuracyOutcome* outcome() const { return outcome_ ? &*outcome_ : nullptr; }
    // The threshold the figures are shown at (natural unit): the classifier's, or the one chosen on the plot.
    double figuresThreshold() const { return figuresThreshold_; }
    void chooseDisplayThreshold(double displayValue);  // what a click on the sweep plot does

    // The figures, per-class table and sweep as CSV (sections separated by a blank line).
    QString figuresCsv() const;
    bool exportCsv(const QString& path);  // false (and the error shown) when it cannot be written

    // The stitched map for the Map tab (nullptr: none processed yet); showMapTab brings that tab forward.
    void setMap(std::shared_ptr<const SemanticMap> map);
    void showMapTab();
    QTabWidget* tabs() const { return tabs_; }
    MapAccuracyPanel* mapPanel() const { return mapPanel_; }

    // The class mapping table (shown for a truth without class names): one row per truth value, column 1 a
    // combo box of the library's classes (data: class id, 0 for none, -1 not chosen yet).
    QGroupBox* classMappingBox() const { return mappingBox_; }
    QTableWidget* classMappingTable() const { return mappingTable_; }
    // Chooses the library class `classId` (0: none) for `truthValue` as the combo box would.
    bool chooseLibraryClass(int truthValue, int classId);
    QLabel* matchedByLabel() const { return matchedByLabel_; }

    QLineEdit* truthPathEdit() const { return truthEdit_; }
    QComboBox* referencesCombo() const { return referencesCombo_; }
    QDoubleSpinBox* sweepFromSpin() const { return fromSpin_; }
    QDoubleSpinBox* sweepToSpin() const { return toSpin_; }
    QDoubleSpinBox* sweepStepSpin() const { return stepSpin_; }
    QPushButton* evaluateButton() const { return evaluateButton_; }
    QPushButton* cancelButton() const { return cancelButton_; }
    QPushButton* exportButton() const { return exportButton_; }
    QPushButton* useThresholdButton() const { return useThresholdButton_; }
    QProgressBar* progressBar() const { return progress_; }
    QLabel* messageLabel() const { return message_; }
    QLabel* overallAccuracyLabel() const { return oaLabel_; }
    QLabel* kappaLabel() const { return kappaLabel_; }
    QLabel* meanIouLabel() const { return iouLabel_; }
    QLabel* unknownLabel() const { return unknownLabel_; }
    QTableWidget* perClassTable() const { return table_; }
    ConfusionHeatMap* heatMap() const { return heatMap_; }
    SweepPlot* sweepPlot() const { return plot_; }

  public slots:
    void evaluate();
    void cancel();

  signals:
    // A run ended: with a result, an error or canceled.
    void evaluationFinished(bool ok);
    // "Use This Threshold": the threshold chosen on the sweep plot, natural unit.
    void thresholdChosen(double threshold);

  protected:
    void reject() override;  // Esc / Close: cancels the run, never waits

  private:
    void onDone(AccuracyOutcome outcome);
    void showClassMapping(const std::vector<EvaluationClass>& truthClasses, const QString& truthPath);
    bool classMappingInUse() const;  // the table belongs to the truth and references chosen now
    void updateClassMappingVisibility();
    std::optional<std::map<int, int>> chosenClassMapping(bool& complete) const;
    void showFigures();
    void setBusy(bool busy);
    void showError(const QString& message, bool warn = true);
    QString displayText(double natural) const;

    std::shared_ptr<const Cube> cube_;
    SpectralLibrary library_;
    std::shared_ptr<const PluginRegistry> registry_;
    std::string classifierId_;
    double threshold_ = 0;
    double figuresThreshold_ = 0;
    ThresholdInfo info_;

    QLineEdit* truthEdit_ = nullptr;
    QComboBox* referencesCombo_ = nullptr;
    QDoubleSpinBox* fromSpin_ = nullptr;
    QDoubleSpinBox* toSpin_ = nullptr;
    QDoubleSpinBox* stepSpin_ = nullptr;
    QPushButton* evaluateButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QPushButton* exportButton_ = nullptr;
    QPushButton* useThresholdButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* message_ = nullptr;
    QLabel* oaLabel_ = nullptr;
    QLabel* kappaLabel_ = nullptr;
    QLabel* iouLabel_ = nullptr;
    QLabel* unknownLabel_ = nullptr;
    QLabel* figuresAtLabel_ = nullptr;
    QTableWidget* table_ = nullptr;
    QLabel* matchedByLabel_ = nullptr;
    QGroupBox* mappingBox_ = nullptr;
    QTableWidget* mappingTable_ = nullptr;
    QString mappingFor_;  // the truth path the mapping table was made for
    QTabWidget* tabs_ = nullptr;
    MapAccuracyPanel* mapPanel_ = nullptr;
    QString evaluatedTruth_;  // the truth path of the run in flight or last run
    ConfusionHeatMap* heatMap_ = nullptr;
    SweepPlot* plot_ = nullptr;

    BackgroundJob* job_ = nullptr;
    std::optional<AccuracyOutcome> outcome_;
    std::optional<ConfusionMatrix> shownMatrix_;  // at figuresThreshold_, set by showFigures
    bool dialogsEnabled_ = true;
    QString lastError_;
};

}  // namespace spectramap::gui

namespace spectramap::gui {
class ClassificationPanel;
// For the main window's Tools and Map menus: a non-modal dialog (deleted on close) for `cube` (may be null:
// the Map tab only) with the panel's classifier and threshold, and the processed `map` (may be null); "Use
// This Threshold" sets the panel's threshold.
AccuracyDialog* openAccuracyDialog(QWidget* parent, std::shared_ptr<const Cube> cube,
                                   const SpectralLibrary& library,
                                   std::shared_ptr<const PluginRegistry> registry, ClassificationPanel* panel,
                                   std::shared_ptr<const SemanticMap> map = nullptr);
}  // namespace spectramap::gui
