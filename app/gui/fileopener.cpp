#include "fileopener.h"

#include <QFileInfo>
#include <QProgressDialog>
#include <QWidget>

namespace spectramap::gui {

FileOpener::FileOpener(QWidget* window, ErrorSink errors)
    : QObject(window),
      window_(window),
      errors_(std::move(errors)),
      sessionJob_(new BackgroundJob(this)),
      libraryJob_(new BackgroundJob(this)) {
    // A read owns what it uses: closing need not wait for a slow disk.
    sessionJob_->setDetachOnDestroy(true);
    libraryJob_->setDetachOnDestroy(true);
}

void FileOpener::cancel() {
    sessionJob_->drop();
    libraryJob_->drop();
}

void FileOpener::waitWithProgress(BackgroundJob* job, int ticket, const QString& path) {
    // Cancel drops the open: the file may still be read to its end on the worker thread, but nothing of
    // it is shown.
    QProgressDialog progress(tr("Opening %1...").arg(QFileInfo(path).fileName()), tr("Cancel"), 0, 0, window_);
    progress.setWindowTitle(tr("Open"));
    progress.setWindowModality(Qt::NonModal);
    progress.setMinimumDuration(400);
    progress.setAutoClose(false);
    progress.setAutoReset(false);
    connect(&progress, &QProgressDialog::canceled, job, [job, ticket] {
        if (job->isCurrent(ticket)) job->drop();
    });
    progress.setValue(0);
    job->waitFor(ticket);  // runs the event loop: the window stays responsive
}

}  // namespace spectramap::gui
