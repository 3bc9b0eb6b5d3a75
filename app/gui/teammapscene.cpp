#include "teammapscene.h"

#include <QCoreApplication>

#include <algorithm>
#include <map>

#include "labeloverlay.h"
#include "store/storecontents.h"
#include "util/colour.h"

namespace spectramap::gui {

namespace {

QColor colourOf(const std::string& hex) {
    const std::optional<Rgb8> rgb = rgbFromHex(hex);
    return rgb ? toQColor(*rgb) : QColor(128, 128, 128);
}

MapSceneFeature sceneFeature(int classId, const std::string& className, const std::string& colour,
                             double areaM2, const OGRMultiPolygon& geometry) {
    MapSceneFeature out;
    out.classId = classId;
    out.className = QString::fromStdString(className);
    out.colour = colourOf(colour);
    out.areaM2 = areaM2;
    out.meanScore = std::numeric_limits<double>::quiet_NaN();
    out.path = pathOf(geometry);
    return out;
}

QPolygonF outlineOf(const OGRMultiPolygon& geometry) {
    QPolygonF polygon;
    if (geometry.getNumGeometries() == 0) return polygon;
    const OGRLinearRing* ring = geometry.getGeometryRef(0)->getExteriorRing();
    for (int i = 0; ring && i < ring->getNumPoints(); ++i) polygon << QPointF(ring->getX(i), ring->getY(i));
    return polygon;
}

}  // namespace

QString changeText(const QString& fromClass, const QString& toClass) {
    return QCoreApplication::translate("spectramap::gui::TeamMapPanel", "%1 → %2").arg(fromClass, toClass);
}

TeamMapData TeamMapData::fromContents(const StoreContents& contents, const QString& storeDisplayName) {
    TeamMapData data;
    data.store = storeDisplayName;
    if (const auto zone = UtmZone::fromEpsg(contents.epsg)) data.zone = *zone;
    std::map<std::string, std::size_t> index;
    for (const FlightSummary& s : contents.flights) {
        TeamMapFlight f;
        f.flightId = QString::fromStdString(s.record.flightId);
        f.name = QString::fromStdString(s.record.name);
        f.startUtcMs = s.record.startUtcMs;
        f.endUtcMs = s.record.endUtcMs;
        f.frameCount = s.record.frameCount;
        f.featureCount = s.featureCount;
        f.classifier = QString::fromStdString(s.record.classifier);
        for (const auto& area : s.classAreasM2)
            f.classAreasM2.emplace_back(QString::fromStdString(area.first), area.second);
        index[s.record.flightId] = data.flights.size();
        data.flights.push_back(std::move(f));
    }
    std::map<std::pair<std::string, std::string>, std::string> colourOf;  // (flight, class) -> colour
    for (const StoredFeature& sf : contents.features) {
        colourOf.emplace(std::make_pair(sf.flightId, sf.className), sf.colour);
        const auto it = index.find(sf.flightId);
        if (it == index.end()) continue;
        MapSceneFeature f = sceneFeature(sf.classId, sf.className, sf.colour, sf.areaM2, sf.geometry);
        f.instanceLabel = QString::fromStdString(sf.flightId);
        data.bounds = data.bounds.united(f.path.boundingRect());
        data.flights[it->second].features.push_back(std::move(f));
    }
    for (const StoredFootprint& sf : contents.footprints) {
        const auto it = index.find(sf.flightId);
        if (it == index.end()) continue;
        MapSceneFootprint fp{sf.frameId, outlineOf(sf.geometry)};
        data.bounds = data.bounds.united(fp.polygon.boundingRect());
        data.flights[it->second].footprints.push_back(std::move(fp));
    }
    for (const LatestPart& p : contents.latest) {
        MapSceneFeature f =
            sceneFeature(p.part.classId, p.part.className, p.part.colour, p.areaM2, p.part.geometry);
        f.instanceLabel = QString::fromStdString(p.flightId);
        data.latest.push_back(std::move(f));
    }
    for (const ClassChange& c : contents.changes) {
        // The newer class's colour, hatched: where the ground now shows that class.
        const auto found = colourOf.find({c.toFlight, c.toClass});
        const std::string colour = found == colourOf.end() ? std::string() : found->second;
        MapSceneFeature f = sceneFeature(c.toClassId, c.toClass, colour, c.areaM2, c.geometry);
        const TeamMapChange row{QString::fromStdString(c.fromFlight), QString::fromStdString(c.toFlight),
                                QString::fromStdString(c.fromClass), QString::fromStdString(c.toClass),
                                c.areaM2};
        f.className = changeText(row.fromClass, row.toClass);
        f.instanceLabel = changeText(row.fromFlight, row.toFlight);
        f.fill = Qt::BDiagPattern;
        data.changes.push_back(std::move(f));
        data.changeRows.push_back(row);
    }
    return data;
}

MapScene compose(const TeamMapData& data, const TeamMapSelection& selection) {
    MapScene scene;
    scene.zone = data.zone;
    scene.bounds = data.bounds;
    const auto add = [&scene](const MapSceneFeature& f) {
        scene.features.push_back(f);
        scene.features.back().id = static_cast<int>(scene.features.size());
    };
    for (const TeamMapFlight& flight : data.flights) {
        if (!selection.flights.count(flight.flightId)) continue;
        if (selection.footprints)
            scene.footprints.insert(scene.footprints.end(), flight.footprints.begin(),
                                    flight.footprints.end());
        for (const MapSceneFeature& f : flight.features) add(f);
    }
    if (selection.latest)
        for (const MapSceneFeature& f : data.latest) add(f);
    if (selection.changes)
        for (const MapSceneFeature& f : data.changes) add(f);
    // The legend: what is drawn, by class (solid) and by transition (hatched), solid ones first.
    std::map<std::pair<bool, QString>, MapSceneClass> legend;
    for (const MapSceneFeature& f : scene.features) {
        MapSceneClass& c = legend[{f.fill != Qt::SolidPattern, f.className}];
        c.classId = f.classId;
        c.name = f.className;
        c.colour = f.colour;
        c.fill = f.fill;
        c.areaM2 += f.areaM2;
    }
    for (auto& entry : legend) scene.classes.push_back(entry.second);
    return scene;
}

}  // namespace spectramap::gui
