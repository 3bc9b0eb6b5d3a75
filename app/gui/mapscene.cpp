#include "mapscene.h"

#include <cmath>

#include "labeloverlay.h"
#include "map/semanticmap.h"

namespace spectramap::gui {

namespace {

void addRing(QPainterPath& path, const OGRLinearRing* ring) {
    if (!ring || ring->getNumPoints() < 3) return;
    QPolygonF polygon;
    polygon.reserve(ring->getNumPoints());
    for (int i = 0; i < ring->getNumPoints(); ++i) polygon << QPointF(ring->getX(i), ring->getY(i));
    path.addPolygon(polygon);
    path.closeSubpath();
}

}  // namespace

QPainterPath pathOf(const OGRMultiPolygon& geometry) {
    QPainterPath path;
    path.setFillRule(Qt::OddEvenFill);
    for (int p = 0; p < geometry.getNumGeometries(); ++p) {
        const OGRPolygon* polygon = geometry.getGeometryRef(p);
        addRing(path, polygon->getExteriorRing());
        for (int h = 0; h < polygon->getNumInteriorRings(); ++h) addRing(path, polygon->getInteriorRing(h));
    }
    return path;
}

MapScene MapScene::fromMap(const SemanticMap& map) {
    MapScene scene;
    scene.zone = map.zone();
    for (const MapFootprint& fp : map.footprints()) {
        MapSceneFootprint out;
        out.frameId = fp.frameId;
        for (const UtmPoint& p : fp.outline) out.polygon << QPointF(p.eastingM, p.northingM);
        scene.bounds = scene.bounds.united(out.polygon.boundingRect());
        scene.footprints.push_back(std::move(out));
    }
    for (const auto& [id, feature] : map.features()) {
        MapSceneFeature out;
        out.id = id;
        out.classId = feature.classId;
        out.className = QString::fromStdString(feature.className);
        out.instanceLabel = QString::fromStdString(feature.instanceLabel);
        out.colour = toQColor(feature.colour);
        out.areaM2 = feature.areaM2;
        QStringList frames;
        for (int f : feature.frameIds) frames << QString::number(f);
        out.frameIds = frames.join(", ");
        out.meanScore = feature.meanScore;
        out.path = pathOf(feature.geometry);
        scene.bounds = scene.bounds.united(out.path.boundingRect());
        scene.features.push_back(std::move(out));
    }
    const std::map<int, double> areas = map.classAreasM2();
    for (const MapClass& cls : map.classes()) {
        const auto it = areas.find(cls.classId);
        if (it == areas.end() || !(it->second > 0)) continue;
        scene.classes.push_back(
            {cls.classId, QString::fromStdString(cls.name), toQColor(cls.colour), it->second});
    }
    return scene;
}

const MapSceneFeature* MapScene::featureAt(const QPointF& mapPoint) const {
    for (auto it = features.rbegin(); it != features.rend(); ++it)
        if (it->path.contains(mapPoint)) return &*it;
    return nullptr;
}

const MapSceneFeature* MapScene::feature(int id) const {
    for (const MapSceneFeature& f : features)
        if (f.id == id) return &f;
    return nullptr;
}

}  // namespace spectramap::gui
