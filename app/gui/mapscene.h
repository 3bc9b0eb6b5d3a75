#pragma once
// What the map canvas draws: a snapshot of the semantic map as Qt paths in map coordinates (UTM metres,
// y = northing), made on the processing thread so the GUI thread never touches OGR geometries.
#include <QColor>
#include <QMetaType>
#include <QPainterPath>
#include <QPolygonF>
#include <QRectF>
#include <QString>

#include <vector>

#include "geo/utmzone.h"

class OGRMultiPolygon;

namespace spectramap {
class SemanticMap;
}

namespace spectramap::gui {

struct MapSceneFeature {
    int id = 0;
    int classId = 0;
    QString className;
    QString instanceLabel;
    QColor colour;
    double areaM2 = 0;
    QString frameIds;                        // "0, 1, 4"
    double meanScore = 0;                    // NaN when unknown
    QPainterPath path;                       // odd-even fill: holes cut out
    Qt::BrushStyle fill = Qt::SolidPattern;  // hatched: a change between flights (the team map)
};

struct MapSceneFootprint {
    int frameId = 0;
    QPolygonF polygon;
};

struct MapSceneClass {
    int classId = 0;
    QString name;
    QColor colour;
    double areaM2 = 0;
    Qt::BrushStyle fill = Qt::SolidPattern;  // as its features are drawn
};

struct MapScene {
    UtmZone zone;
    std::vector<MapSceneFeature> features;
    std::vector<MapSceneFootprint> footprints;
    std::vector<MapSceneClass> classes;  // classes with area in the map, in class id order
    QPolygonF track;                     // a flight log's track (Import Flight's preview), else empty
    QRectF bounds;                       // of footprints, features and the track

    bool empty() const { return footprints.empty() && features.empty() && track.isEmpty(); }
    // The topmost feature containing the point (map coordinates), or nullptr.
    const MapSceneFeature* featureAt(const QPointF& mapPoint) const;
    const MapSceneFeature* feature(int id) const;

    static MapScene fromMap(const SemanticMap& map);
};

// A multipolygon as a path (odd-even fill: holes cut out).
QPainterPath pathOf(const OGRMultiPolygon& geometry);

}  // namespace spectramap::gui

Q_DECLARE_METATYPE(spectramap::gui::MapScene)
