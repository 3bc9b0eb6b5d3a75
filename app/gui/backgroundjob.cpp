#include "backgroundjob.h"

#include <QDeadlineTimer>
#include <QEventLoop>
#include <QTimer>

#include <algorithm>

namespace spectramap::gui {

void JobContext::post(std::function<void()> onGuiThread) const {
    QPointer<BackgroundJob> job = job_;
    const int ticket = ticket_;
    if (!job) return;
    QMetaObject::invokeMethod(
        job.data(),
        [job, ticket, onGuiThread = std::move(onGuiThread)] {
            if (job && job->isCurrent(ticket)) onGuiThread();
        },
        Qt::QueuedConnection);
}

BackgroundJob::BackgroundJob(QObject* parent) : QObject(parent) {}

BackgroundJob::~BackgroundJob() {
    for (auto& [watcher, feedback] : watchers_) feedback->cancel();
    for (auto& [watcher, feedback] : watchers_) {
        watcher->disconnect(this);
        if (!detachOnDestroy_) watcher->waitForFinished();
        delete watcher;  // a running future ends on its own; nothing receives its result
    }
}

void BackgroundJob::watch(int ticket, QFuture<Delivery> future, std::shared_ptr<RunFeedback> feedback) {
    auto* watcher = new QFutureWatcher<Delivery>();
    watchers_.emplace_back(watcher, std::move(feedback));
    connect(watcher, &QFutureWatcher<Delivery>::finished, this, [this, ticket, watcher] { finish(ticket, watcher); });
    watcher->setFuture(std::move(future));
}

void BackgroundJob::finish(int ticket, QFutureWatcher<Delivery>* watcher) {
    const Delivery delivery = watcher->result();
    watchers_.erase(std::remove_if(watchers_.begin(), watchers_.end(),
                                   [watcher](const auto& entry) { return entry.first == watcher; }),
                    watchers_.end());
    watcher->deleteLater();
    if (ticket != current_) return;  // superseded or dropped: stale
    current_ = 0;
    feedback_.reset();
    if (delivery) delivery();
    emit finished(ticket, static_cast<bool>(delivery));
}

void BackgroundJob::emitProgress(int ticket, double percent) {
    if (ticket == current_) emit progressChanged(percent);
}

void BackgroundJob::cancel() {
    if (feedback_) feedback_->cancel();
}

void BackgroundJob::drop() {
    if (!current_) return;
    cancel();
    const int ticket = current_;
    current_ = 0;
    feedback_.reset();
    emit finished(ticket, false);
}

bool BackgroundJob::waitFor(int ticket) {
    if (!isCurrent(ticket)) return false;
    bool delivered = false;
    QEventLoop loop;
    const auto onFinished = connect(this, &BackgroundJob::finished, &loop, [&](int t, bool d) {
        if (t != ticket) return;
        delivered = d;
        loop.quit();
    });
    const auto onStarted = connect(this, &BackgroundJob::started, &loop, [&](int t) {
        if (t != ticket) loop.quit();  // superseded: its result will be dropped
    });
    loop.exec();
    disconnect(onFinished);
    disconnect(onStarted);
    return delivered;
}

bool BackgroundJob::waitForIdle(int timeoutMs) {
    QDeadlineTimer deadline(timeoutMs < 0 ? QDeadlineTimer::Forever : QDeadlineTimer(timeoutMs));
    QEventLoop loop;
    const auto quit = connect(this, &BackgroundJob::finished, &loop, [&loop, this] {
        if (!isRunning()) loop.quit();
    });
    QTimer timer;
    if (!deadline.isForever()) {
        connect(&timer, &QTimer::timeout, &loop, &QEventLoop::quit);
        timer.setSingleShot(true);
        timer.start(static_cast<int>(std::max<qint64>(0, deadline.remainingTime())));
    }
    if (isRunning()) loop.exec();
    disconnect(quit);
    return !isRunning();
}

}  // namespace spectramap::gui
