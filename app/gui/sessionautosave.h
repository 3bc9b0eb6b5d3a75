#pragma once
// Work is never lost: the workstation's session (what is open, the library as edited, the classification
// settings and the processed map) is written to an autosave folder of its own process every few seconds
// when something changed, and after every processing run. A clean exit removes it; a folder left by a
// process that is no longer running is a crashed session, offered for recovery at the next start.
//
// Layout: <root>/<pid>/session.json, library.json, map.gpkg (each written to a temporary name, then renamed).
#include <QDateTime>
#include <QJsonObject>
#include <QObject>
#include <QString>

#include <functional>
#include <memory>
#include <optional>

#include "spectral/spectrallibrary.h"

class QTimer;

namespace spectramap {
class SemanticMap;
}

namespace spectramap::gui {

struct SessionSnapshot {
    QJsonObject session;  // paths and settings (MainWindow's own keys)
    SpectralLibrary library;
    std::shared_ptr<const SemanticMap> map;  // nullptr: none
};

struct RecoverableSession {
    QString folder;
    QDateTime savedUtc;
    QJsonObject session;
    QString libraryFile;  // empty when none was saved
    QString mapFile;      // empty when none was saved
};

class SessionAutosave : public QObject {
    Q_OBJECT
  public:
    // root: where the per-process folders live; `snapshot` is asked for the state at each save.
    SessionAutosave(const QString& root, std::function<SessionSnapshot()> snapshot,
                    QObject* parent = nullptr);
    ~SessionAutosave() override;

    // SPECTRAMAP_AUTOSAVE_DIR, else <app data>/autosave.
    static QString defaultRoot();
    // SPECTRAMAP_AUTOSAVE_INTERVAL_MS, else 30 s.
    static int defaultIntervalMs();

    QString folder() const { return folder_; }
    // Something changed: saved at the next tick. mapChanged: the map must be written again too.
    void markDirty(bool mapChanged = false);
    // Saves now; false (with the reason in lastError) when a write failed. The previous files stay then.
    bool saveNow();
    QString lastError() const { return lastError_; }

    // The newest session left by a process that is not running any more (never this process's own).
    static std::optional<RecoverableSession> findRecoverable(const QString& root);
    // Removes a recovered or declined session's folder.
    static void discard(const RecoverableSession& session);
    // The clean end: this process's folder goes.
    void removeOwnFolder();

  private:
    QString folder_;
    std::function<SessionSnapshot()> snapshot_;
    QTimer* timer_ = nullptr;
    bool dirty_ = false;
    bool mapDirty_ = false;
    QString lastError_;
};

}  // namespace spectramap::gui
