#include "livejob.h"

#include <QtConcurrent>

#include <cstring>
#include <memory>
#include <vector>

#include "cube/falsergb.h"
#include "labeloverlay.h"
#include "plugin/pluginregistry.h"

namespace spectramap::gui {

LiveJob::LiveJob(std::shared_ptr<const PluginRegistry> registry, QObject* parent)
    : QObject(parent), registry_(std::move(registry)) {
    qRegisterMetaType<MapScene>();
    qRegisterMetaType<std::shared_ptr<const Cube>>("std::shared_ptr<const spectramap::Cube>");
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &LiveJob::onDone);
}

namespace {

constexpr std::size_t kShownCubesTracked = 3;  // the window holds one, a queued signal or two may hold more

// Moves one shown cube nothing else holds any more into `slot` (which the runner hands to the source), and
// forgets the oldest beyond what the window can still be holding.
void handBackReleasedCube(std::vector<std::shared_ptr<Cube>>& shown, Cube& slot) {
    for (auto it = shown.begin(); it != shown.end(); ++it) {
        if (it->use_count() != 1) continue;
        slot = std::move(**it);
        shown.erase(it);
        break;
    }
    while (shown.size() >= kShownCubesTracked) shown.erase(shown.begin());
}

}  // namespace

LiveJob::~LiveJob() {
    stop();
    watcher_.waitForFinished();
}

bool LiveJob::start(LiveJobRequest request) {
    if (running_) return false;
    running_ = true;
    stopRequested_ = false;
    displayLibrary_ = request.library;
    libraryUpdated_ = false;
    auto registry = registry_;
    // `this` outlives the run: the destructor stops and waits.
    watcher_.setFuture(QtConcurrent::run([this, registry, request = std::move(request)]() {
        Outcome outcome;
        try {
            std::unique_ptr<FrameSource> source = registry->openSource(request.sourceId, request.source);
            LiveRunner runner(*source, request.library, *registry, request.options);
            const FalseRgbOptions rgbOptions = request.rgb;
            // Cubes shown so far that the window may still hold. Once it lets one go, its buffer goes back
            // to the source to read a later frame into: a fresh frame-sized buffer costs seconds on some
            // virtual machines, and a run would otherwise need one per frame shown.
            std::vector<std::shared_ptr<Cube>> shownBefore;
            runner.setFrameCallback([this, rgbOptions, &shownBefore](const LiveFrameEvent& e) {
                emit frameDone(MapScene::fromMap(e.map), e.stats.received, e.stats.processed, e.stats.dropped,
                               e.latencyMs);
                if (e.queued > 0 || !e.cube || !e.labels || e.labels->empty()) return;  // catch up first
                auto cube = std::make_shared<Cube>(std::move(*e.cube));
                handBackReleasedCube(shownBefore, *e.cube);
                shownBefore.push_back(cube);
                std::map<int, QColor> colours;
                {
                    std::lock_guard<std::mutex> lock(runnerMutex_);
                    colours = LabelOverlay::classColours(displayLibrary_);
                }
                const RgbImage rgb = renderFalseRgb(*cube, rgbOptions);
                emit frameShown(cube, LabelOverlay::rgbImage(rgb),
                                LabelOverlay::labelImage(*e.labels, cube->width(), cube->height(), colours),
                                e.outcome.frameId);
            });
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
                    ProcessResult{std::move(*live.map), live.times, live.frames, live.thresholdUsed, false});
        } catch (const std::exception& e) {
            std::lock_guard<std::mutex> lock(runnerMutex_);
            runner_ = nullptr;
            outcome.error = QString::fromStdString(e.what());
        }
        return outcome;
    }));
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

void LiveJob::onDone() {
    running_ = false;
    const Outcome outcome = watcher_.result();
    lastStats_ = outcome.stats;
    if (outcome.result) result_ = outcome.result;
    emit finished(outcome.error);
}

}  // namespace spectramap::gui
