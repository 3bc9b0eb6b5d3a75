#include "flightjob.h"

#include <QMetaObject>
#include <QtConcurrent>

#include "plugin/pluginregistry.h"

namespace spectramap::gui {

FlightJob::FlightJob(std::shared_ptr<const PluginRegistry> registry, QObject* parent)
    : QObject(parent), registry_(std::move(registry)) {
    qRegisterMetaType<MapScene>();
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &FlightJob::onDone);
}

FlightJob::~FlightJob() {
    cancel();
    watcher_.waitForFinished();
}

bool FlightJob::start(FlightJobRequest request) {
    if (running_) return false;
    running_ = true;
    feedback_ = std::make_shared<Feedback>();
    request.options.feedback = feedback_.get();
    // The callbacks run on the worker thread: signals cross to the GUI thread queued, with copies. `this`
    // outlives the run: the destructor cancels and waits.
    FlightJob* self = this;
    auto registry = registry_;
    auto feedback = feedback_;
    watcher_.setFuture(QtConcurrent::run([self, registry, feedback, request = std::move(request)]() {
        Outcome outcome;
        try {
            const int total = static_cast<int>(request.flight.frames.size());
            int done = 0;
            auto result = std::make_shared<ProcessResult>(processFlight(
                request.flight, request.library, *registry, request.options,
                [self](int index, int count, const FlightFrame& frame) {
                    emit self->frameStarted(index, count, frame.id);
                },
                [self, &done, total](const FrameOutcome&, const SemanticMap& map) {
                    MapScene scene = MapScene::fromMap(map);
                    ++done;
                    emit self->frameDone(done - 1, total, scene);
                }));
            outcome.result = std::move(result);
        } catch (const std::exception& e) {
            outcome.error = QString::fromStdString(e.what());
        }
        return outcome;
    }));
    return true;
}

void FlightJob::cancel() {
    if (feedback_) feedback_->cancel();
}

void FlightJob::onDone() {
    running_ = false;
    const Outcome outcome = watcher_.result();
    if (outcome.result) result_ = outcome.result;
    emit finished(outcome.result && outcome.result->canceled, outcome.error);
}

}  // namespace spectramap::gui
