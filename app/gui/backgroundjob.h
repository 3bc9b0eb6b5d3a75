#pragma once
// The one way the workstation runs work off the GUI thread (opening user files, classifying a frame,
// processing a flight, a live run, the accuracy figures): the work runs on the thread pool with a Feedback
// for progress and cancel; its result (or error) is handed to a callback on the GUI thread; a run that a
// newer one superseded, or that was canceled or dropped, hands back nothing (a stale result is never shown).
//
// The work must own what it reads (copies, shared pointers): a dropped run may still be running when its
// owner starts another. The destructor cancels and waits, so work may also use what outlives the job.
#include <QFutureWatcher>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QtConcurrent>

#include <exception>
#include <functional>
#include <memory>
#include <type_traits>
#include <utility>
#include <vector>

#include "pipeline/runfeedback.h"

namespace spectramap::gui {

class BackgroundJob;

// What a run's work gets: its RunFeedback (progress, cancel, per-frame events) and a way to hand intermediate
// results (a map that grew by a frame) to the GUI thread, where they run only while the run is still the
// current one.
class JobContext {
  public:
    JobContext(QPointer<BackgroundJob> job, int ticket, std::shared_ptr<RunFeedback> feedback)
        : job_(std::move(job)), ticket_(ticket), feedback_(std::move(feedback)) {}
    RunFeedback& feedback() const { return *feedback_; }
    bool isCanceled() const { return feedback_->isCanceled(); }
    // Thread-safe; `onGuiThread` is dropped when the run is stale by the time it would run.
    void post(std::function<void()> onGuiThread) const;

  private:
    QPointer<BackgroundJob> job_;
    int ticket_;
    std::shared_ptr<RunFeedback> feedback_;
};

class BackgroundJob : public QObject {
    Q_OBJECT
  public:
    explicit BackgroundJob(QObject* parent = nullptr);
    ~BackgroundJob() override;  // cancels every run and waits for them (unless detached)
    // Work that owns everything it uses (copies, shared pointers) need not be waited for: the destructor
    // then cancels and lets it end on its own (an accuracy run reading a slow truth file).
    void setDetachOnDestroy(bool detach) { detachOnDestroy_ = detach; }

    // Starts `work(context)` on the thread pool and supersedes the run before it (canceled, its result
    // dropped). `done(result)` or `failed(message)` follows on the GUI thread, unless the run is stale by
    // then. A work that throws Canceled (throwIfCanceled) ends as canceled: neither callback runs.
    // Returns the run's ticket.
    template <typename Work, typename Done>
    int start(Work work, Done done, std::function<void(const QString&)> failed = {});

    // Asks the current run to stop (its Feedback is canceled); a run that still returns (the frames done
    // so far) delivers that result.
    void cancel();
    // Cancels the current run and drops whatever it hands back (the user gave up on it); finished() follows
    // at once with delivered = false.
    void drop();
    bool isRunning() const { return current_ != 0; }
    int ticket() const { return ticket_; }
    // The current run's feedback (nullptr when none), e.g. for a progress dialog.
    std::shared_ptr<RunFeedback> feedback() const { return feedback_; }
    // Runs the event loop (the window stays responsive) until no run is current; false after timeoutMs.
    bool waitForIdle(int timeoutMs = -1);
    // Runs the event loop until the run `ticket` ended, was dropped or superseded; true when it delivered.
    bool waitFor(int ticket);
    // Whether `ticket` is the run whose result will be delivered.
    bool isCurrent(int ticket) const { return ticket != 0 && ticket == current_; }

  signals:
    void started(int ticket);
    // Feedback::setProgress from the work, queued to the GUI thread; only the current run's.
    void progressChanged(double percent);
    // The current run ended (after its callback ran); delivered: its result or error was handed over.
    void finished(int ticket, bool delivered);

  private:
    friend class JobContext;
    // What a run hands back: the callback with its result bound (runs on the GUI thread), or nothing.
    using Delivery = std::function<void()>;
    void watch(int ticket, QFuture<Delivery> future, std::shared_ptr<RunFeedback> feedback);
    void finish(int ticket, QFutureWatcher<Delivery>* watcher);
    void emitProgress(int ticket, double percent);

    bool detachOnDestroy_ = false;
    int ticket_ = 0;   // the newest run's ticket
    int current_ = 0;  // the run whose result will be delivered (0: none)
    std::shared_ptr<RunFeedback> feedback_;
    std::vector<std::pair<QFutureWatcher<Delivery>*, std::shared_ptr<RunFeedback>>> watchers_;
};

template <typename Work, typename Done>
int BackgroundJob::start(Work work, Done done, std::function<void(const QString&)> failed) {
    using Result = std::decay_t<std::invoke_result_t<Work&, JobContext&>>;
    if (feedback_) feedback_->cancel();  // the superseded run stops early; its result is dropped
    const int ticket = ++ticket_;
    current_ = ticket;
    auto feedback = std::make_shared<RunFeedback>();
    feedback_ = feedback;
    QPointer<BackgroundJob> self(this);
    feedback->setProgressCallback([self, ticket](double percent) {
        if (self)
            QMetaObject::invokeMethod(
                self.data(), [self, ticket, percent] {
                    if (self) self->emitProgress(ticket, percent);
                },
                Qt::QueuedConnection);
    });
    QFuture<Delivery> future = QtConcurrent::run(
        [work = std::move(work), done = std::move(done), failed, feedback, self, ticket]() mutable -> Delivery {
            JobContext context(self, ticket, feedback);
            try {
                auto result = std::make_shared<Result>(work(context));
                return [done = std::move(done), result]() mutable { done(std::move(*result)); };
            } catch (const Canceled&) {
                return {};
            } catch (const std::exception& e) {
                if (!failed) return {};
                const QString message = QString::fromStdString(e.what());
                return [failed, message] { failed(message); };
            }
        });
    watch(ticket, std::move(future), feedback);
    emit started(ticket);
    return ticket;
}

}  // namespace spectramap::gui
