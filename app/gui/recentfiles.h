#pragma once
// File > Recent Files: the files opened last (newest first, at most 8), kept in the settings, one menu entry
// each that asks to open its file again.
#include <QObject>
#include <QString>
#include <QStringList>

class QMenu;

namespace spectramap::gui {

class RecentFiles : public QObject {
    Q_OBJECT
  public:
    explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);

    QStringList files() const;
    void add(const QString& path);  // as an absolute path, at the top

  signals:
    void openRequested(const QString& path);

  private:
    void rebuildMenu();

    QMenu* menu_;
};

}  // namespace spectramap::gui
