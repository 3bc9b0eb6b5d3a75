#pragma once
// Accuracy assessment of the shown cube against a ground-truth raster: the confusion matrix as a heat map,
// overall accuracy, kappa, mean IoU, the unknown fraction, per-class figures and the threshold sweep. The
// work runs off the GUI thread; closing or canceling never waits for it.
#include <QDialog>
#include <QFutureWatcher>

#include <memory>
#include <optional>
#include <string>

#include "accuracyjob.h"
#include "plugin/pluginmetadata.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

class ConfusionHeatMap;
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
    void setDialogsEnabled(bool enabled) { dialogsEnabled_ = enabled; }
    QString lastError() const { return lastError_; }

    bool isBusy() const { return feedback_ != nullptr; }
    const AccuracyOutcome* outcome() const { return outcome_ ? &*outcome_ : nullptr; }
    // The threshold the figures are shown at (natural unit): the classifier's, or the one chosen on the plot.
    double figuresThreshold() const { return figuresThreshold_; }
    void chooseDisplayThreshold(double displayValue);  // what a click on the sweep plot does

    // The figures, per-class table and sweep as CSV (sections separated by a blank line).
    QString figuresCsv() const;
    bool exportCsv(const QString& path);  // false (and the error shown) when it cannot be written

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
    void onDone();
    void showFigures();
    void setBusy(bool busy);
    void showError(const QString& message);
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
    ConfusionHeatMap* heatMap_ = nullptr;
    SweepPlot* plot_ = nullptr;

    std::unique_ptr<QFutureWatcher<AccuracyOutcome>> watcher_;
    std::shared_ptr<Feedback> feedback_;  // of the running job; null when idle
    std::optional<AccuracyOutcome> outcome_;
    std::optional<ConfusionMatrix> shownMatrix_;  // at figuresThreshold_, set by showFigures
    bool dialogsEnabled_ = true;
    QString lastError_;
};

}  // namespace spectramap::gui

namespace spectramap::gui {
class ClassificationPanel;
// For the main window's Tools menu: a non-modal dialog (deleted on close) for `cube` with the panel's
// classifier and threshold; "Use This Threshold" sets the panel's threshold.
AccuracyDialog* openAccuracyDialog(QWidget* parent, std::shared_ptr<const Cube> cube,
                                   const SpectralLibrary& library,
                                   std::shared_ptr<const PluginRegistry> registry,
                                   ClassificationPanel* panel);
}  // namespace spectramap::gui
