#pragma once
// Processes a flight off the GUI thread (QtConcurrent): progress per frame, a map snapshot after every frame
// so the canvas grows while it runs, and cancel. The finished map stays here for export.
#include <QFutureWatcher>
#include <QObject>

#include <memory>

#include "mapscene.h"
#include "pipeline/flightprocessor.h"
#include "util/feedback.h"

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

struct FlightJobRequest {
    Flight flight;
    SpectralLibrary library;
    ProcessOptions options;  // options.feedback is set by the job
};

class FlightJob : public QObject {
    Q_OBJECT
  public:
    explicit FlightJob(std::shared_ptr<const PluginRegistry> registry, QObject* parent = nullptr);
    ~FlightJob() override;  // cancels and waits

    // false when a run is already going.
    bool start(FlightJobRequest request);
    void cancel();
    bool isRunning() const { return running_; }

    // The last finished run's result (also after a cancel: the frames done before it); nullptr before.
    std::shared_ptr<const ProcessResult> result() const { return result_; }
    // A result from elsewhere (a recovered session's map); ignored while a run goes.
    void setResult(std::shared_ptr<const ProcessResult> result) {
        if (!running_) result_ = std::move(result);
    }
    void clearResult() { setResult(nullptr); }

  signals:
    void frameStarted(int index, int total, int frameId);
    void frameDone(int index, int total, const spectramap::gui::MapScene& scene);
    // error is empty on success; result() holds the map (partial when canceled).
    void finished(bool canceled, const QString& error);

  private:
    struct Outcome {
        std::shared_ptr<ProcessResult> result;
        QString error;
    };
    void onDone();

    std::shared_ptr<const PluginRegistry> registry_;
    QFutureWatcher<Outcome> watcher_;
    std::shared_ptr<Feedback> feedback_;
    std::shared_ptr<const ProcessResult> result_;
    bool running_ = false;
};

}  // namespace spectramap::gui
