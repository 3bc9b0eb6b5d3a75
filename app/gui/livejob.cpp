#include "livejob.h"

#include <QElapsedTimer>

#include <cstring>

#include "cube/falsergb.h"
#include "labeloverlay.h"
#include "pipeline/liveterrain.h"
#include "plugin/pluginregistry.h"

namespace spectramap::gui {

namespace {
constexpr qint64 kBehindSceneIntervalMs = 500;
}  // namespace

LiveJob::LiveJob(std::shared_ptr<const PluginRegistry> registry, QObject* parent)
    : QObject(parent), registry_(std::move(registry)) {
    qRegisterMetaType<MapScene>();
    qRegisterMetaType<std::shared_ptr<const Cube>>("std::shared_ptr<const spectramap::Cube>");
}

LiveJob::~LiveJob() {
    stop();  // job_'s destructor waits for the run
}

bool LiveJob::start(LiveJobRequest request) {
    if (isRunning()) return false;
    stopRequested_ = false;
    displayLibrary_ = request.library;
    libraryUpdated_ = false;
    auto registry = registry_;
    // `this` outlives the run: the destructor stops and waits.
    job_.start(
        [this, registry, request = std::move(request)](JobContext& context) {
            Outcome outcome;
            try {
                std::unique_ptr<FrameSource> source = registry->openSource(request.sourceId, request.source);
                // A replayed flight's own DEM, as `live` takes it.
                LiveOptions options = request.options;
                if (const auto recording = replayedRecording(request.sourceId, request.source))
                    setLiveTerrain(options, liveDemPath({}, &*recording), &*recording);
                const FalseRgbOptions rgbOptions = request.rgb;
                // A shown cube's buffer returns to the shared cube buffer pool once the window lets it go,
                // and the source reads a later frame into it.
                QElapsedTimer sinceScene;
                RunFeedback& feedback = context.feedback();
                feedback.setFrameDoneCallback([this, rgbOptions, &sinceScene](const FrameDoneEvent& e) {
                    emit frameDone(e.stats.received, e.stats.processed, e.stats.dropped, e.latencyMs);
                    // The map scene when caught up, and while falling behind still a few times a second.
                    if (e.map && (e.queued == 0 || !sinceScene.isValid() ||
                                  sinceScene.elapsed() >= kBehindSceneIntervalMs)) {
                        emit mapGrown(MapScene::fromMap(*e.map));
                        sinceScene.start();
                    }
                    if (e.queued > 0) return;  // the frame view catches up first
                    if (!e.cube || !e.labels || e.labels->empty()) return;
                    auto cube = std::make_shared<const Cube>(std::move(*e.cube));
                    std::map<int, QColor> colours;
                    {
                        std::lock_guard<std::mutex> lock(runnerMutex_);
                        colours = LabelOverlay::classColours(displayLibrary_);
                    }
                    const RgbImage rgb = renderFalseRgb(*cube, rgbOptions);
                    emit frameShown(
                        cube, LabelOverlay::rgbImage(rgb),
                        LabelOverlay::labelImage(*e.labels, cube->width(), cube->height(), colours),
                        e.outcome.frameId);
                });
                LiveRunner runner(*source, request.library, *registry, options, &feedback);
                {
                    std::lock_guard<std::mutex> lock(runnerMutex_);
                    runner_ = &runner;
                    if (stopRequested_) runner.stop();
                    if (libraryUpdated_) runner.updateLibrary(displayLibrary_);
                }
                LiveResult live = runner.run();
                {
                    std::lock_guard<std::mutex> lock(runnerMutex_);
                    runner_ = nullptr;
                }
                outcome.stats = live.stats;
                if (live.map)
                    outcome.result = std::make_shared<ProcessResult>(
                        ProcessResult{std::move(*live.map), live.times, live.frames, live.stats,
                                      live.thresholdUsed, live.canceled, std::move(live.radiometry)});
            } catch (const std::exception& e) {
                std::lock_guard<std::mutex> lock(runnerMutex_);
                runner_ = nullptr;
                outcome.error = QString::fromStdString(e.what());
            }
            return outcome;
        },
        [this](const Outcome& outcome) { onDone(outcome); });
    return true;
}

void LiveJob::updateLibrary(const SpectralLibrary& library) {
    std::lock_guard<std::mutex> lock(runnerMutex_);
    displayLibrary_ = library;
    libraryUpdated_ = true;
    if (runner_) runner_->updateLibrary(library);
}

void LiveJob::stop() {
    std::lock_guard<std::mutex> lock(runnerMutex_);
    stopRequested_ = true;
    if (runner_) runner_->stop();
}

void LiveJob::onDone(const Outcome& outcome) {
    lastStats_ = outcome.stats;
    if (outcome.result) result_ = outcome.result;
    emit finished(outcome.error);
}

}  // namespace spectramap::gui
