#pragma once
// The Map tab's presentation of the Workspace and its runs: processing the flight (a BackgroundJob with a
// progress dialog and cancel; the canvas grows frame by frame) and live runs (LiveJob); the map they leave
// goes to the Workspace. Also the feature table and the map position readout.
#include <QObject>
#include <QPointF>
#include <QString>

#include <functional>
#include <memory>
#include <string>

#include "exportdialog.h"
#include "flightjob.h"
#include "livejob.h"

class QLabel;
class QProgressDialog;
class QTableWidget;
class QWidget;

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

class BackgroundJob;
class MapCanvas;
class Workspace;

class MapView : public QObject {
    Q_OBJECT
  public:
    // window: the parent of the progress dialog.
    MapView(Workspace* workspace, std::shared_ptr<const PluginRegistry> registry, MapCanvas* canvas,
            QTableWidget* featureTable, QLabel* positionLabel, QWidget* window,
            std::function<bool()> dialogsEnabled);

    // Starts the run (the caller checked there is a flight, a library and no run); classifierId names
    // the classifier of the map it makes (for its score unit).
    void processFlight(FlightJobRequest request, const std::string& classifierId);
    void cancelProcessing();
    bool isProcessing() const;
    void startLive(LiveJobRequest request, const std::string& classifierId);
    void stopLive();
    bool isLive() const;
    bool isRunning() const { return isProcessing() || isLive(); }
    LiveJob* liveJob() const { return liveJob_; }
    QProgressDialog* progressDialog() const { return progressDialog_; }
    void clear();  // the canvas and the feature table
    void showMap(const SemanticMap& map);  // a map from elsewhere (a recovered session's)
    // Writes the Workspace's map; false (reported) when there is none or the write failed.
    bool exportMap(const ExportChoice& choice);
    bool exportWithDialog();
    // Offers to export an unexported map before it is let go; false when the user cancels.
    bool maybeKeepMap();

  signals:
    void statusMessage(const QString& text);
    void errorReported(const QString& title, const QString& message);
    void runningChanged(bool running);
    // After the Workspace got the run's map (also a partial one after a cancel).
    void processingFinished(bool canceled, const QString& error);
    void liveFinished(const QString& error);

  private:
    void processingDone(std::shared_ptr<const ProcessResult> result, const QString& error);
    void liveDone(const QString& error);
    void showFeature(int featureId);
    QString meanScoreText(double score) const;
    void showMapPosition(QPointF mapPoint, bool inside);

    Workspace* workspace_;
    std::shared_ptr<const PluginRegistry> registry_;
    MapCanvas* mapCanvas_;
    QTableWidget* featureTable_;
    QLabel* geoLabel_;
    QWidget* window_;
    std::function<bool()> dialogsEnabled_;
    BackgroundJob* flightJob_ = nullptr;
    LiveJob* liveJob_ = nullptr;
    QProgressDialog* progressDialog_ = nullptr;
    std::size_t framesShown_ = 0;   // frames of the running flight whose map scene the canvas shows
    bool cancelRequested_ = false;  // Cancel pressed for the running flight; its progress no longer shown
    std::string runClassifierId_;   // the classifier the running flight or live run maps with
};

}  // namespace spectramap::gui
