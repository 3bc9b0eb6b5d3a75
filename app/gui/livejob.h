#pragma once
// The workstation's Live mode: frames from a camera-source plugin (a live camera, or a recording replayed
// at its own pace) go through the pipeline as they arrive, on a worker thread (LiveRunner); the map canvas
// grows with every stitched frame and the counters (received, processed, dropped, rate) are shown. Stop
// ends the run after the frame in progress and keeps the complete map.
#include <QImage>
#include <QObject>

#include <memory>
#include <mutex>

#include "backgroundjob.h"
#include "cube/falsergb.h"
#include "mapscene.h"
#include "pipeline/flightprocessor.h"
#include "pipeline/liverunner.h"
#include "source/sourcerequest.h"

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

struct LiveJobRequest {
    std::string sourceId;  // "sources.replay", "sources.cuvis"
    SourceRequest source;
    SpectralLibrary library;
    LiveOptions options;
    FalseRgbOptions rgb;  // how the frame view renders each frame
};

class LiveJob : public QObject {
    Q_OBJECT
  public:
    explicit LiveJob(std::shared_ptr<const PluginRegistry> registry, QObject* parent = nullptr);
    ~LiveJob() override;  // stops and waits

    bool start(LiveJobRequest request);  // false while a run goes
    void stop();
    // A class added during the run takes effect from the next frame.
    void updateLibrary(const SpectralLibrary& library);
    bool isRunning() const { return job_.isRunning(); }
    // The last run's map and figures (nullptr before, or when no frame was processed).
    std::shared_ptr<const ProcessResult> result() const { return result_; }
    const LiveStats& lastStats() const { return lastStats_; }

  signals:
    // After every frame: the run's counters.
    void frameDone(qint64 received, qint64 processed, qint64 dropped, double latencyMs);
    // The map so far as a scene for the canvas: after a frame when none is waiting, and at most twice a
    // second while frames wait (building it takes the pipeline's thread; the canvas needs only the newest).
    void mapGrown(const spectramap::gui::MapScene& scene);
    // The frame just mapped, for the frame view (skipped while frames are waiting, to keep up).
    void frameShown(std::shared_ptr<const spectramap::Cube> cube, const QImage& rgb, const QImage& overlay,
                    int frameId);
    void finished(const QString& error);

  private:
    struct Outcome {
        std::shared_ptr<ProcessResult> result;
        LiveStats stats;
        QString error;
    };
    void onDone(const Outcome& outcome);

    std::shared_ptr<const PluginRegistry> registry_;
    std::mutex runnerMutex_;
    LiveRunner* runner_ = nullptr;  // while run() goes, for stop()
    bool stopRequested_ = false;
    SpectralLibrary displayLibrary_;  // for the overlay's colours; guarded by runnerMutex_
    bool libraryUpdated_ = false;     // an update before the runner existed; guarded by runnerMutex_
    std::shared_ptr<const ProcessResult> result_;
    LiveStats lastStats_;
    BackgroundJob job_;  // last: destroyed (stopped and waited for) first
};

}  // namespace spectramap::gui
