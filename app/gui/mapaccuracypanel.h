#pragma once
// The Accuracy dialog's Map tab: the stitched map of the processed flight against a georeferenced truth
// raster (what `spectramap-cli evaluate-map` does): overall accuracy inside the footprints, per-class IoU and
// areas, edge position error; CSV export. The comparison runs off the GUI thread; cancel never waits.
#include <QWidget>

#include <memory>
#include <optional>

#include "backgroundjob.h"
#include "mapaccuracyjob.h"

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace spectramap::gui {

class MapAccuracyPanel : public QWidget {
    Q_OBJECT
  public:
    explicit MapAccuracyPanel(QWidget* parent = nullptr);
    ~MapAccuracyPanel() override;

    // The map to assess (nullptr: none processed yet). A new map clears the figures.
    void setMap(std::shared_ptr<const SemanticMap> map);
    void setDialogsEnabled(bool enabled) { dialogsEnabled_ = enabled; }
    QString lastError() const { return lastError_; }
    bool isBusy() const { return job_->isRunning(); }
    const MapEvaluation* evaluation() const { return evaluation_ ? &*evaluation_ : nullptr; }

    // A map-level truth handed over from the Frame tab: its path, and what to do with it.
    void offerTruth(const QString& path);

    QString figuresCsv() const;
    bool exportCsv(const QString& path);  // false (and the error shown) when it cannot be written

    QLineEdit* truthPathEdit() const { return truthEdit_; }
    QLabel* mapLabel() const { return mapLabel_; }
    QPushButton* evaluateButton() const { return evaluateButton_; }
    QPushButton* cancelButton() const { return cancelButton_; }
    QPushButton* exportButton() const { return exportButton_; }
    QLabel* messageLabel() const { return message_; }
    QLabel* accuracyLabel() const { return accuracyLabel_; }
    QLabel* areaLabel() const { return areaLabel_; }
    QLabel* edgeMeanLabel() const { return edgeMeanLabel_; }
    QLabel* edgeMedianLabel() const { return edgeMedianLabel_; }
    QLabel* edgeP90Label() const { return edgeP90Label_; }
    QTableWidget* perClassTable() const { return table_; }

  public slots:
    void evaluate();
    void cancel();

  signals:
    void evaluationFinished(bool ok);

  private:
    void onDone(MapAccuracyOutcome outcome);
    void showFigures();
    void setBusy(bool busy);
    void showError(const QString& message);

    std::shared_ptr<const SemanticMap> map_;
    QLineEdit* truthEdit_ = nullptr;
    QLabel* mapLabel_ = nullptr;
    QPushButton* evaluateButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QPushButton* exportButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* message_ = nullptr;
    QLabel* accuracyLabel_ = nullptr;
    QLabel* areaLabel_ = nullptr;
    QLabel* edgeMeanLabel_ = nullptr;
    QLabel* edgeMedianLabel_ = nullptr;
    QLabel* edgeP90Label_ = nullptr;
    QTableWidget* table_ = nullptr;

    BackgroundJob* job_ = nullptr;
    std::optional<MapEvaluation> evaluation_;
    QString evaluatedTruth_;
    bool dialogsEnabled_ = true;
    QString lastError_;
};

}  // namespace spectramap::gui
