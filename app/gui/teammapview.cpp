#include "teammapview.h"

#include <QElapsedTimer>
#include <QFileInfo>

#include "backgroundjob.h"
#include "map/semanticmap.h"
#include "store/mapstore.h"
#include "store/storeconnection.h"
#include "teammappanel.h"
#include "teammapscene.h"

namespace spectramap::gui {

bool sameStore(const QString& a, const QString& b) {
    if (storeKindOf(a.toStdString()) == StoreKind::PostGis ||
        storeKindOf(b.toStdString()) == StoreKind::PostGis)
        return a.trimmed() == b.trimmed();
    return QFileInfo(a).absoluteFilePath() == QFileInfo(b).absoluteFilePath();
}

TeamMapView::TeamMapView(TeamMapPanel* panel, QObject* parent)
    : QObject(parent),
      panel_(panel),
      readJob_(new BackgroundJob(this)),
      publishJob_(new BackgroundJob(this)) {}

QString TeamMapView::displayName() const {
    return QString::fromStdString(redactPassword(store_.toStdString()));
}

void TeamMapView::open(const QString& store) {
    const std::string text = store.trimmed().toStdString();
    const QString shown = QString::fromStdString(redactPassword(text));
    emit statusMessage(tr("Reading the team map %1...").arg(shown));
    readJob_->start(
        [text](JobContext&) {
            const std::unique_ptr<MapStore> opened = MapStore::open(text);
            const StoreContents contents = opened->readContents();
            return TeamMapData::fromContents(contents, QString::fromStdString(opened->displayName()));
        },
        [this, store](TeamMapData data) {
            store_ = store.trimmed();
            const int flights = static_cast<int>(data.flights.size());
            const QString name = data.store;
            panel_->setData(std::move(data));
            emit statusMessage(tr("Team map %1: %n flight(s)", nullptr, flights).arg(name));
            emit opened(name, flights);
        },
        [this](const QString& message) { emit errorReported(tr("Cannot open the team map"), message); });
}

void TeamMapView::refresh() {
    if (isOpen()) open(store_);
}

void TeamMapView::publish(const QString& store, FlightRecord record, std::shared_ptr<const SemanticMap> map,
                          const QString& libraryFile) {
    const std::string text = store.trimmed().toStdString();
    const QString shown = QString::fromStdString(redactPassword(text));
    emit statusMessage(
        tr("Publishing flight %1 to %2...").arg(QString::fromStdString(record.flightId), shown));
    const std::string library = libraryFile.toStdString();
    publishJob_->start(
        [text, record, map, library](JobContext&) mutable {
            checkFlightId(record.flightId);
            if (!library.empty()) record.librarySha256 = sha256OfFile(library);
            const std::unique_ptr<MapStore> target = MapStore::open(text);
            target->checkCanPublish();
            target->publishFlight(record, *map);
            return tr("Published flight %1 (%n feature(s), %2 frames) to %3", nullptr,
                      static_cast<int>(map->features().size()))
                .arg(QString::fromStdString(record.flightId))
                .arg(map->footprints().size())
                .arg(QString::fromStdString(target->displayName()));
        },
        [this, store](const QString& message) {
            emit statusMessage(message);
            emit published(message);
            if (isOpen() && sameStore(store, store_)) refresh();  // the new flight on the team map
        },
        [this](const QString& message) { emit errorReported(tr("Cannot publish the flight"), message); });
}

bool TeamMapView::waitForIdle(int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    while (readJob_->isRunning() || publishJob_->isRunning()) {
        const int left = timeoutMs - static_cast<int>(clock.elapsed());
        if (left <= 0) return false;
        BackgroundJob* job = publishJob_->isRunning() ? publishJob_ : readJob_;
        if (!job->waitForIdle(left)) return false;
    }
    return true;
}

}  // namespace spectramap::gui
