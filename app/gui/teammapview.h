#pragma once
// Map > Open Team Map and Map > Publish Flight: reading a map store (a .gpkg file or PG:...) and publishing
// the processed flight into one, both through core/store on BackgroundJobs. The store read goes to the Team
// Map panel, which draws it on its own canvas; a publish into the open store reads it again. Errors are
// reported with the store's password hidden (core/store redacts every message it throws).
#include <QObject>
#include <QString>

#include <memory>

#include "store/flightrecord.h"

namespace spectramap {
class SemanticMap;
}

namespace spectramap::gui {

class BackgroundJob;
class TeamMapPanel;

class TeamMapView : public QObject {
    Q_OBJECT
  public:
    TeamMapView(TeamMapPanel* panel, QObject* parent);

    // Reads the store in the background; its flights replace the panel's when it is read.
    void open(const QString& store);
    // Reads the open store again (nothing when none is open).
    void refresh();
    // The store string last opened (may hold a password: never shown; displayName() is).
    bool isOpen() const { return !store_.isEmpty(); }
    QString displayName() const;

    // Publishes the map as this flight (the record's other fields the caller's); libraryFile, when not
    // empty, is hashed into the record on the worker thread.
    void publish(const QString& store, FlightRecord record, std::shared_ptr<const SemanticMap> map,
                 const QString& libraryFile);

    BackgroundJob* readJob() const { return readJob_; }
    BackgroundJob* publishJob() const { return publishJob_; }
    // Runs the event loop until neither a read nor a publish runs; false after timeoutMs.
    bool waitForIdle(int timeoutMs);

  signals:
    void errorReported(const QString& title, const QString& message);
    void statusMessage(const QString& text);
    void opened(const QString& displayName, int flights);
    void published(const QString& message);

  private:
    TeamMapPanel* panel_;
    BackgroundJob* readJob_;
    BackgroundJob* publishJob_;
    QString store_;
};

// Whether two store strings name the same store (the same GeoPackage file, or the same PG: text).
bool sameStore(const QString& a, const QString& b);

}  // namespace spectramap::gui
