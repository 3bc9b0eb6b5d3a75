#include "recentfiles.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace spectramap::gui {

namespace {
constexpr int kMaxRecentFiles = 8;
const char* kRecentFilesKey = "recentFiles";
}  // namespace

RecentFiles::RecentFiles(QMenu* menu, QObject* parent) : QObject(parent), menu_(menu) {
    rebuildMenu();
}

QStringList RecentFiles::files() const {
    return QSettings().value(kRecentFilesKey).toStringList();
}

void RecentFiles::add(const QString& path) {
    QStringList recent = files();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > kMaxRecentFiles) recent.removeLast();
    QSettings().setValue(kRecentFilesKey, recent);
    rebuildMenu();
}

void RecentFiles::rebuildMenu() {
    menu_->clear();
    for (const QString& path : files())
        menu_->addAction(QFileInfo(path).fileName(), this, [this, path] { emit openRequested(path); })
            ->setToolTip(path);
    menu_->setEnabled(!menu_->isEmpty());
}

}  // namespace spectramap::gui
