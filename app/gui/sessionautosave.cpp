#include "sessionautosave.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QStandardPaths>
#include <QTimer>

#include <cerrno>
#include <csignal>

#include "export/mapexport.h"
#include "map/semanticmap.h"
#include "spectral/libraryjson.h"
#include "util/atomicfile.h"

namespace spectramap::gui {

namespace {
constexpr int kDefaultIntervalMs = 30000;
const char* kSessionFile = "session.json";
const char* kLibraryFile = "library.json";
const char* kMapFile = "map.gpkg";

bool processIsRunning(qint64 pid) {
    if (pid <= 0) return false;
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}
}  // namespace

SessionAutosave::SessionAutosave(const QString& root, std::function<SessionSnapshot()> snapshot,
                                 QObject* parent)
    : QObject(parent),
      folder_(QDir(root).filePath(QString::number(QCoreApplication::applicationPid()))),
      snapshot_(std::move(snapshot)) {
    timer_ = new QTimer(this);
    timer_->setInterval(defaultIntervalMs());
    connect(timer_, &QTimer::timeout, this, [this] {
        if (dirty_) saveNow();
    });
    timer_->start();
}

SessionAutosave::~SessionAutosave() = default;

QString SessionAutosave::defaultRoot() {
    const QByteArray env = qgetenv("SPECTRAMAP_AUTOSAVE_DIR");
    if (!env.isEmpty()) return QString::fromLocal8Bit(env);
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation)).filePath("autosave");
}

int SessionAutosave::defaultIntervalMs() {
    bool ok = false;
    const int ms = qEnvironmentVariableIntValue("SPECTRAMAP_AUTOSAVE_INTERVAL_MS", &ok);
    return ok && ms > 0 ? ms : kDefaultIntervalMs;
}

void SessionAutosave::markDirty(bool mapChanged) {
    dirty_ = true;
    mapDirty_ = mapDirty_ || mapChanged;
}

bool SessionAutosave::saveNow() {
    const SessionSnapshot snapshot = snapshot_();
    try {
        if (!QDir().mkpath(folder_))
            throw std::runtime_error("cannot create the autosave folder " + folder_.toStdString());
        const QDir dir(folder_);
        saveLibraryJson(snapshot.library, dir.filePath(kLibraryFile).toStdString());
        QJsonObject session = snapshot.session;
        if (snapshot.map && mapDirty_)
            writeMapGeoPackage(*snapshot.map, dir.filePath(kMapFile).toStdString());
        if (!snapshot.map) QFile::remove(dir.filePath(kMapFile));
        session["saved_utc"] = QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs);
        session["pid"] = QCoreApplication::applicationPid();
        session["has_map"] = snapshot.map != nullptr;
        const QByteArray json = QJsonDocument(session).toJson();
        // Last, so it never points at files not yet written.
        writeFileAtomically(dir.filePath(kSessionFile).toStdString(),
                            std::string_view(json.constData(), static_cast<std::size_t>(json.size())));
    } catch (const std::exception& e) {
        lastError_ = QString::fromStdString(e.what());
        return false;
    }
    dirty_ = false;
    mapDirty_ = false;
    return true;
}

std::optional<RecoverableSession> SessionAutosave::findRecoverable(const QString& root) {
    std::optional<RecoverableSession> newest;
    const QDir dir(root);
    for (const QString& name : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        bool ok = false;
        const qint64 pid = name.toLongLong(&ok);
        if (!ok || pid == QCoreApplication::applicationPid() || processIsRunning(pid)) continue;
        const QDir folder(dir.filePath(name));
        QFile file(folder.filePath(kSessionFile));
        if (!file.open(QIODevice::ReadOnly)) continue;
        const QJsonDocument doc = QJsonDocument::fromJson(file.readAll());
        if (!doc.isObject()) continue;  // a torn write cannot happen (QSaveFile), but a foreign file can
        RecoverableSession session;
        session.folder = folder.absolutePath();
        session.session = doc.object();
        session.savedUtc =
            QDateTime::fromString(session.session.value("saved_utc").toString(), Qt::ISODateWithMs);
        if (QFile::exists(folder.filePath(kLibraryFile))) session.libraryFile = folder.filePath(kLibraryFile);
        if (session.session.value("has_map").toBool() && QFile::exists(folder.filePath(kMapFile)))
            session.mapFile = folder.filePath(kMapFile);
        if (!newest || session.savedUtc > newest->savedUtc) newest = session;
    }
    return newest;
}

void SessionAutosave::discard(const RecoverableSession& session) {
    QDir(session.folder).removeRecursively();
}

void SessionAutosave::removeOwnFolder() {
    timer_->stop();
    QDir(folder_).removeRecursively();
}

}  // namespace spectramap::gui
