#pragma once
// Reads the user's files (flights, cubes, frames, libraries, a recovered session's files) off the GUI thread,
// never on it: a slow disk or a file that hangs never freezes the window. Each open runs on a BackgroundJob
// (one for the session's flight/cube/frame, one for libraries: a newer open of the same kind supersedes the
// older, whose result is dropped), with a progress dialog that can cancel it, and runs the event loop until
// the file is read and applied, so callers keep their "open, then use" order.
#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "backgroundjob.h"

class QWidget;

namespace spectramap::gui {

class FileOpener : public QObject {
    Q_OBJECT
  public:
    using Hook = std::function<void(const QString& path)>;
    using ErrorSink = std::function<void(const QString& title, const QString& message)>;
    FileOpener(QWidget* window, ErrorSink errors);

    BackgroundJob* sessionJob() const { return sessionJob_; }
    BackgroundJob* libraryJob() const { return libraryJob_; }
    // Runs on the worker thread before every file is read (tests make an open slow or block it).
    void setHook(Hook hook) { hook_ = std::move(hook); }
    bool isOpening() const { return sessionJob_->isRunning() || libraryJob_->isRunning(); }
    void cancel();  // drops the opens in progress

    // Reads `load(path)` on `job` and passes the value to `apply` on the GUI thread; false when the read
    // failed (reported under errorTitle), was canceled or superseded, or apply returned false.
    template <typename Value, typename Apply>
    bool open(BackgroundJob* job, const QString& path, const QString& errorTitle,
              std::function<Value(const std::string&)> load, Apply apply);

  private:
    // The progress dialog (after a moment) while the run goes; returns when it ended, was dropped or superseded.
    void waitWithProgress(BackgroundJob* job, int ticket, const QString& path);

    QWidget* window_;
    ErrorSink errors_;
    BackgroundJob* sessionJob_;
    BackgroundJob* libraryJob_;
    Hook hook_;
};

template <typename Value, typename Apply>
bool FileOpener::open(BackgroundJob* job, const QString& path, const QString& errorTitle,
                      std::function<Value(const std::string&)> load, Apply apply) {
    auto applied = std::make_shared<std::optional<bool>>();
    const int ticket = job->start(
        [load = std::move(load), hook = hook_, path](JobContext&) {
            if (hook) hook(path);
            return std::make_shared<Value>(load(path.toStdString()));
        },
        [applied, apply](std::shared_ptr<Value> value) { *applied = apply(std::move(*value)); },
        [errors = errors_, errorTitle, applied](const QString& message) {
            *applied = false;
            errors(errorTitle, message);
        });
    waitWithProgress(job, ticket, path);
    return applied->value_or(false);
}

}  // namespace spectramap::gui
