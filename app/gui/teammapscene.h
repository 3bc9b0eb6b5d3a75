#pragma once
// The team map as the workstation draws it: a store's contents (core/store, read once on a worker thread)
// turned into Qt paths per flight, the latest layer and the changes layer; compose() picks what the canvas
// shows, so toggling a flight or a layer redraws without reading the store again.
#include <QString>

#include <set>
#include <utility>
#include <vector>

#include "mapscene.h"

namespace spectramap {
struct StoreContents;
}

namespace spectramap::gui {

struct TeamMapFlight {
    QString flightId;
    QString name;
    qint64 startUtcMs = 0, endUtcMs = 0;
    int frameCount = 0;
    int featureCount = 0;
    QString classifier;
    std::vector<std::pair<QString, double>> classAreasM2;  // by class name
    std::vector<MapSceneFeature> features;
    std::vector<MapSceneFootprint> footprints;
};

struct TeamMapChange {
    QString fromFlight, toFlight, fromClass, toClass;
    double areaM2 = 0;
};

struct TeamMapData {
    QString store;  // its display name (password hidden)
    UtmZone zone;
    std::vector<TeamMapFlight> flights;  // oldest first
    std::vector<MapSceneFeature> latest;
    std::vector<MapSceneFeature> changes;   // hatched, in the newer class's colour
    std::vector<TeamMapChange> changeRows;  // one per entry of changes
    QRectF bounds;                          // of every flight: the view stays put while toggling

    static TeamMapData fromContents(const StoreContents& contents, const QString& storeDisplayName);
};

// What the canvas shows of a team map.
struct TeamMapSelection {
    std::set<QString> flights;  // shown flights' ids
    bool footprints = true;
    bool latest = false;
    bool changes = false;
};

// The shown flights' features (oldest under newest), then latest, then changes on top; the legend sums
// what is drawn by class (a change as "from → to").
MapScene compose(const TeamMapData& data, const TeamMapSelection& selection);

// "grass → soil" (a change's class transition, as the legend and tooltip name it).
QString changeText(const QString& fromClass, const QString& toClass);

}  // namespace spectramap::gui
