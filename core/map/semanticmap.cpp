#include "map/semanticmap.h"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <numeric>

#include "map/gridoverlay.h"
#include "util/error.h"

namespace spectramap {

namespace {

OGRPolygon polygonOf(const std::vector<UtmPoint>& points) {
    OGRPolygon polygon;
    auto* ring = new OGRLinearRing();
    for (const UtmPoint& p : points) ring->addPoint(p.eastingM, p.northingM);
    if (!points.empty()) ring->addPoint(points.front().eastingM, points.front().northingM);
    polygon.addRingDirectly(ring);
    return polygon;
}

void addParts(const OGRGeometry* g, double minAreaM2, OGRMultiPolygon& out) {
    if (!g || g->IsEmpty()) return;
    switch (wkbFlatten(g->getGeometryType())) {
        case wkbPolygon: {
            const auto* polygon = g->toPolygon();
            const OGRLinearRing* exterior = polygon->getExteriorRing();
            if (!exterior || std::abs(exterior->get_Area()) < minAreaM2) return;
            auto* kept = new OGRPolygon();
            kept->addRing(const_cast<OGRLinearRing*>(exterior));
            for (int i = 0; i < polygon->getNumInteriorRings(); ++i) {
                const OGRLinearRing* hole = polygon->getInteriorRing(i);
                if (std::abs(hole->get_Area()) >= minAreaM2) kept->addRing(const_cast<OGRLinearRing*>(hole));
            }
            out.addGeometryDirectly(kept);
            return;
        }
        case wkbMultiPolygon:
        case wkbGeometryCollection: {
            const auto* collection = g->toGeometryCollection();
            for (int i = 0; i < collection->getNumGeometries(); ++i)
                addParts(collection->getGeometryRef(i), minAreaM2, out);
            return;
        }
        default:
            return;  // points and lines: the zero-area leftovers of touching shapes
    }
}

// The polygons of a polygon or multipolygon, one by one (GEOS unions a flat collection).
void addPolygons(const OGRGeometry& g, OGRGeometryCollection& out) {
    if (wkbFlatten(g.getGeometryType()) == wkbMultiPolygon) {
        for (const OGRPolygon* p : *g.toMultiPolygon()) out.addGeometry(p);
    } else {
        out.addGeometry(&g);
    }
}

bool envelopesIntersect(const OGREnvelope& a, const OGREnvelope& b) {
    return a.MinX <= b.MaxX && b.MinX <= a.MaxX && a.MinY <= b.MaxY && b.MinY <= a.MaxY;
}

OGREnvelope envelopeOf(const OGRGeometry& g) {
    OGREnvelope e;
    g.getEnvelope(&e);
    return e;
}

// An envelope grown by marginM on every side: what may lie within that distance of it.
OGREnvelope grown(OGREnvelope e, double marginM) {
    e.MinX -= marginM, e.MinY -= marginM, e.MaxX += marginM, e.MaxY += marginM;
    return e;
}

// Union-find over part indices.
int findRoot(std::vector<int>& parent, int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

}  // namespace

OGRPolygon MapFootprint::polygon() const {
    return polygonOf(outline);
}

OGRMultiPolygon polygonParts(const OGRGeometry* geometry, double minAreaM2) {
    OGRMultiPolygon out;
    addParts(geometry, minAreaM2, out);
    return out;
}

std::vector<UtmPoint> clipConvex(const std::vector<UtmPoint>& polygon, double a, double b, double c) {
    std::vector<UtmPoint> out;
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i) {
        const UtmPoint& p = polygon[i];
        const UtmPoint& q = polygon[(i + 1) % n];
        const double dp = a * p.eastingM + b * p.northingM - c, dq = a * q.eastingM + b * q.northingM - c;
        if (dp <= 0) out.push_back(p);
        if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) {
            const double t = dp / (dp - dq);
            out.push_back(
                {p.eastingM + t * (q.eastingM - p.eastingM), p.northingM + t * (q.northingM - p.northingM)});
        }
    }
    return out;
}

bool isConvex(const std::vector<UtmPoint>& ring) {
    const std::size_t n = ring.size();
    bool left = false, right = false;
    for (std::size_t i = 0; i < n; ++i) {
        const UtmPoint &p = ring[i], &q = ring[(i + 1) % n], &r = ring[(i + 2) % n];
        const double turn = (q.eastingM - p.eastingM) * (r.northingM - q.northingM) -
                            (q.northingM - p.northingM) * (r.eastingM - q.eastingM);
        left = left || turn > 0;
        right = right || turn < 0;
    }
    return !(left && right);
}

OGRMultiPolygon clipToHalfPlane(const std::vector<UtmPoint>& ring, double a, double b, double c,
                                const GridOverlay& grid) {
    OGRMultiPolygon out;
    if (ring.size() < 3) return out;
    if (isConvex(ring)) {
        const std::vector<UtmPoint> kept = clipConvex(ring, a, b, c);
        if (kept.size() < 3) return out;
        const OGRPolygon polygon = polygonOf(kept);
        out.addGeometry(&polygon);
        return out;
    }
    // Sutherland-Hodgman would join a non-convex ring's pieces along the line by zero-width bridges: the
    // half-plane is cut from the ring's envelope (convex, so by hand) and intersected with the ring.
    const OGRPolygon whole = polygonOf(ring);
    const OGREnvelope e = envelopeOf(whole);
    const double marginM = 1.0;
    const std::vector<UtmPoint> box{{e.MinX - marginM, e.MaxY + marginM},
                                    {e.MaxX + marginM, e.MaxY + marginM},
                                    {e.MaxX + marginM, e.MinY - marginM},
                                    {e.MinX - marginM, e.MinY - marginM}};
    const std::vector<UtmPoint> half = clipConvex(box, a, b, c);
    if (half.size() < 3) return out;
    return grid.intersection(whole, polygonOf(half));
}

SemanticMap::SemanticMap(UtmZone zone, std::vector<MapClass> classes, double indexCellM)
    : zone_(zone), classes_(std::move(classes)), indexCellM_(indexCellM) {
    if (!(indexCellM_ > 0)) throw Error("semantic map: the index cell size must be positive");
}

const MapClass* SemanticMap::findClass(int classId) const {
    for (const MapClass& c : classes_)
        if (c.classId == classId) return &c;
    return nullptr;
}

MapClass SemanticMap::classFor(int classId) const {
    if (const MapClass* c = findClass(classId)) {
        MapClass out = *c;
        if (out.instanceLabel.empty()) out.instanceLabel = "things/" + out.name;
        return out;
    }
    const std::string name = "class " + std::to_string(classId);
    return {classId, name, "things/" + name, Rgb8{128, 128, 128}};
}

std::map<int, double> SemanticMap::classAreasM2() const {
    std::map<int, double> areas;
    for (const auto& [id, f] : features_) areas[f.classId] += f.areaM2;
    return areas;
}

void SemanticMap::checkFootprint(const MapFootprint& footprint) {
    const std::string frame = "frame " + std::to_string(footprint.frameId);
    if (footprint.outline.size() < 3) throw Error("semantic map: " + frame + " has no footprint");
    for (const UtmPoint& p : footprint.outline)
        if (!std::isfinite(p.eastingM) || !std::isfinite(p.northingM))
            throw Error(frame + ": its ground footprint is not finite (check heightAglM and fovDeg)");
    const OGRPolygon polygon = footprint.polygon();
    const OGREnvelope e = envelopeOf(polygon);
    const double acrossM = std::max(e.MaxX - e.MinX, e.MaxY - e.MinY);
    if (acrossM > kMaxFootprintM) {
        char text[160];
        std::snprintf(text, sizeof text,
                      ": its ground footprint is %.3g km across, more than the %.0f km a frame may cover "
                      "(check heightAglM and fovDeg)",
                      acrossM / 1000, kMaxFootprintM / 1000);
        throw Error(frame + text);
    }
    // A convex ring cannot cross itself; over a terrain a ridge hiding part of the border from the camera
    // could fold the ground path.
    if (!isConvex(footprint.outline) && !polygon.IsValid())
        throw Error(frame +
                    ": its ground footprint crosses itself (terrain hiding part of the frame's border)");
}

std::optional<std::vector<SemanticMap::CellKey>> SemanticMap::cellsOf(const OGREnvelope& e) const {
    if (!std::isfinite(e.MinX) || !std::isfinite(e.MaxX) || !std::isfinite(e.MinY) || !std::isfinite(e.MaxY))
        return std::nullopt;
    // Counted in doubles first: an envelope far larger than the cell would overflow the integer keys.
    const double x0 = std::floor(e.MinX / indexCellM_), x1 = std::floor(e.MaxX / indexCellM_);
    const double y0 = std::floor(e.MinY / indexCellM_), y1 = std::floor(e.MaxY / indexCellM_);
    if ((x1 - x0 + 1) * (y1 - y0 + 1) > static_cast<double>(kMaxCellsPerEnvelope)) return std::nullopt;
    std::vector<CellKey> cells;
    for (auto y = static_cast<std::int64_t>(y0); y <= static_cast<std::int64_t>(y1); ++y)
        for (auto x = static_cast<std::int64_t>(x0); x <= static_cast<std::int64_t>(x1); ++x)
            cells.push_back((y << 32) ^ (x & 0xffffffff));
    return cells;
}

void SemanticMap::indexFootprint(int index) {
    const auto cells = cellsOf(envelopeOf(footprints_[index].polygon()));
    if (!cells) {
        wideFootprints_.push_back(index);
        return;
    }
    for (CellKey c : *cells) footprintIndex_[c].push_back(index);
}

void SemanticMap::fitIndexTo(const OGREnvelope& e) {
    const double acrossM = std::max(e.MaxX - e.MinX, e.MaxY - e.MinY);
    if (!(acrossM > kFootprintCellsAcross * indexCellM_)) return;
    while (acrossM > kFootprintCellsAcross * indexCellM_) indexCellM_ *= 2;
    footprintIndex_.clear();
    wideFootprints_.clear();
    featureIndex_.clear();
    featureCells_.clear();
    wideFeatures_.clear();
    for (int i = 0; i < static_cast<int>(footprints_.size()); ++i) indexFootprint(i);
    for (const auto& [id, f] : features_) indexFeature(f);
}

SemanticMap SemanticMap::restore(UtmZone zone, std::vector<MapClass> classes,
                                 std::vector<MapFootprint> footprints, std::vector<MapFeature> features,
                                 double indexCellM) {
    SemanticMap map(zone, std::move(classes), indexCellM);
    std::set<int> frameIds;
    for (MapFootprint& fp : footprints) {
        if (!frameIds.insert(fp.frameId).second)
            throw Error("semantic map: frame " + std::to_string(fp.frameId) + " is stored twice");
        checkFootprint(fp);
        map.fitIndexTo(envelopeOf(fp.polygon()));
        map.footprints_.push_back(std::move(fp));
        map.indexFootprint(static_cast<int>(map.footprints_.size()) - 1);
    }
    for (MapFeature& f : features) {
        if (map.features_.count(f.id))
            throw Error("semantic map: feature " + std::to_string(f.id) + " is stored twice");
        map.nextId_ = std::max(map.nextId_, f.id + 1);
        const int id = f.id;
        map.features_.emplace(id, std::move(f));
        map.indexFeature(map.features_.at(id));
    }
    return map;
}

void SemanticMap::indexFeature(const MapFeature& feature) {
    auto cells = cellsOf(envelopeOf(feature.geometry));
    if (!cells) {
        wideFeatures_.insert(feature.id);
        return;
    }
    for (CellKey c : *cells) featureIndex_[c].insert(feature.id);
    featureCells_[feature.id] = std::move(*cells);
}

void SemanticMap::unindexFeature(const MapFeature& feature) {
    wideFeatures_.erase(feature.id);
    auto it = featureCells_.find(feature.id);
    if (it == featureCells_.end()) return;
    for (CellKey c : it->second) {
        auto cell = featureIndex_.find(c);
        if (cell == featureIndex_.end()) continue;
        cell->second.erase(feature.id);
        if (cell->second.empty()) featureIndex_.erase(cell);
    }
    featureCells_.erase(it);
}

std::set<int> SemanticMap::featuresNear(const OGREnvelope& envelope) const {
    std::set<int> ids = wideFeatures_;
    const auto cells = cellsOf(envelope);
    if (!cells) {  // a query wider than the index: every feature is a candidate
        for (const auto& [id, f] : features_) ids.insert(id);
        return ids;
    }
    for (CellKey c : *cells) {
        auto it = featureIndex_.find(c);
        if (it != featureIndex_.end()) ids.insert(it->second.begin(), it->second.end());
    }
    return ids;
}

std::vector<int> SemanticMap::footprintsNear(const OGREnvelope& envelope) const {
    std::set<int> indices(wideFootprints_.begin(), wideFootprints_.end());
    const auto cells = cellsOf(envelope);
    if (!cells) {
        std::vector<int> all(footprints_.size());
        std::iota(all.begin(), all.end(), 0);
        return all;
    }
    for (CellKey c : *cells) {
        auto it = footprintIndex_.find(c);
        if (it != footprintIndex_.end()) indices.insert(it->second.begin(), it->second.end());
    }
    return {indices.begin(), indices.end()};
}

CheckedFootprint SemanticMap::checkedFootprint(MapFootprint footprint) {
    checkFootprint(footprint);
    return CheckedFootprint(std::move(footprint));
}

AddFrameStats SemanticMap::addFrame(const CheckedFootprint& checked,
                                    const std::vector<FramePolygon>& polygons, double minAreaM2) {
    const MapFootprint& footprint = checked.footprint();
    for (const MapFootprint& f : footprints_)
        if (f.frameId == footprint.frameId)
            throw Error("semantic map: frame " + std::to_string(footprint.frameId) + " was already added");
    AddFrameStats stats;
    const GridOverlay grid(kGridM);
    const OGRPolygon footprintPolygon = footprint.polygon();
    const OGREnvelope footprintEnvelope = envelopeOf(footprintPolygon);
    fitIndexTo(footprintEnvelope);
    const double sliverWidthM = footprint.gsdM > 0 ? kSliverWidthPx * footprint.gsdM : 0.0;

    // 1. The new frame's cell: its footprint minus what earlier frames see from nearer.
    OGRMultiPolygon cellParts = grid.snap(footprintPolygon);
    const UtmPoint& cn = footprint.centre;
    for (int j : footprintsNear(footprintEnvelope)) {
        const MapFootprint& other = footprints_[j];
        const UtmPoint& cj = other.centre;
        // Nearer to cj than to cn: (p - m) . (cj - cn) > 0, i.e. -(cj - cn) . p <= -(cj - cn) . m.
        const double dx = cj.eastingM - cn.eastingM, dy = cj.northingM - cn.northingM;
        const double mx = 0.5 * (cj.eastingM + cn.eastingM), my = 0.5 * (cj.northingM + cn.northingM);
        // (Frames with one centre: 0 <= 0, the whole footprint.)
        const OGRMultiPolygon nearer = clipToHalfPlane(other.outline, -dx, -dy, -(dx * mx + dy * my), grid);
        if (nearer.IsEmpty()) continue;
        // One piece (always, for a convex outline) is handed over as the polygon it is.
        const OGRGeometry& lost = nearer.getNumGeometries() == 1 ? *nearer.getGeometryRef(0)
                                                                 : static_cast<const OGRGeometry&>(nearer);
        if (cellParts.IsEmpty() || !lost.Intersects(&cellParts)) continue;
        ++stats.neighbourFrames;
        cellParts = grid.difference(cellParts, lost);
    }
    const int footprintIndex = static_cast<int>(footprints_.size());
    footprints_.push_back(footprint);
    indexFootprint(footprintIndex);
    if (cellParts.IsEmpty()) return stats;  // seen better by earlier frames everywhere
    const OGREnvelope cellEnvelope = envelopeOf(cellParts);

    // 2. Existing features give up the cell; what clipping leaves too thin or too small of them is set
    // aside (step 4 gives it to a neighbour).
    std::vector<Sliver> slivers;
    const std::set<int> near = featuresNear(cellEnvelope);
    stats.featuresExamined = static_cast<int>(near.size());
    for (int id : near) {
        MapFeature& f = features_.at(id);
        if (!envelopesIntersect(envelopeOf(f.geometry), cellEnvelope) || !f.geometry.Intersects(&cellParts))
            continue;
        OGRMultiPolygon parts = grid.difference(f.geometry, cellParts);
        if (std::abs(parts.get_Area() - f.areaM2) < 1e-6) continue;  // touched along the edge only
        ++stats.featuresClipped;
        unindexFeature(f);
        OGRMultiPolygon kept;
        for (int i = 0; i < parts.getNumGeometries(); ++i) {
            const OGRPolygon* part = parts.getGeometryRef(i);
            if (isSliver(*part, sliverWidthM, minAreaM2))
                slivers.push_back({*part, f.classId});
            else
                kept.addGeometry(part);
        }
        if (kept.IsEmpty()) {
            features_.erase(id);
            continue;
        }
        f.geometry = std::move(kept);
        f.areaM2 = f.geometry.get_Area();
        indexFeature(f);
    }

    // 3. The new polygons, clipped to the cell, grouped by class; thin parts, and small ones the clip made,
    // are set aside too.
    std::map<int, std::vector<Piece>> pieces;
    for (const FramePolygon& fp : polygons) {
        const OGREnvelope polygonEnvelope = envelopeOf(fp.polygon);
        if (!envelopesIntersect(polygonEnvelope, cellEnvelope)) continue;
        OGRMultiPolygon parts = grid.intersection(fp.polygon, cellParts);
        // The frame's area filter saw the whole polygon; a part the clip cut off is the map's to judge.
        const double polygonAreaM2 = fp.polygon.get_Area();
        const bool clipped = std::abs(parts.get_Area() - polygonAreaM2) > 1e-4 * polygonAreaM2;
        for (int i = 0; i < parts.getNumGeometries(); ++i) {
            const OGRPolygon* part = parts.getGeometryRef(i);
            if (isSliver(*part, sliverWidthM, clipped ? minAreaM2 : 0.0))
                slivers.push_back({*part, fp.classId});
            else
                pieces[fp.classId].push_back({*part, fp.meanScore});
        }
    }

    // 4. Each sliver joins the neighbour (new piece or feature) it shares the longest boundary with, so a
    // cut never leaves a strip along a seam; one with no neighbour (unknown ground around it) is dropped.
    std::vector<std::pair<int, OGRPolygon>> absorbed;
    for (const Sliver& s : slivers) {
        const int classId = neighbourClass(grid, s, pieces);
        if (classId < 0) {
            ++stats.sliversDropped;
            continue;
        }
        ++stats.sliversAbsorbed;
        absorbed.emplace_back(classId, s.polygon);
    }
    for (auto& [classId, polygon] : absorbed)
        pieces[classId].push_back({std::move(polygon), std::numeric_limits<double>::quiet_NaN()});

    // 5. Per class: union with the touching same-class features, split into connected groups.
    for (auto& [classId, classPieces] : pieces)
        mergeClass(grid, footprint.frameId, classId, classPieces, stats);
    return stats;
}

bool SemanticMap::isSliver(const OGRPolygon& part, double widthM, double minAreaM2) {
    const double areaM2 = part.get_Area();
    if (areaM2 < minAreaM2) return true;
    double perimeterM = 0;
    for (const OGRLinearRing* ring : part) perimeterM += ring->get_Length();
    // 2 A / P: the width of a long strip (a little under it), half the side of a square.
    return perimeterM > 0 && 2 * areaM2 / perimeterM < widthM;
}

int SemanticMap::neighbourClass(const GridOverlay& grid, const Sliver& sliver,
                                const std::map<int, std::vector<Piece>>& pieces) const {
    const OGREnvelope reach = grown(envelopeOf(sliver.polygon), grid.gridM());
    double bestM = 0, bestSameM = 0;
    int best = -1;
    auto consider = [&](int classId, const OGRGeometry& g) {
        if (!envelopesIntersect(envelopeOf(g), reach)) return;
        const double sharedM = grid.sharedBoundaryM(sliver.polygon, g);
        if (sharedM > bestM) bestM = sharedM, best = classId;
        if (classId == sliver.classId) bestSameM = std::max(bestSameM, sharedM);
    };
    for (const auto& [classId, classPieces] : pieces)
        for (const Piece& p : classPieces) consider(classId, p.polygon);
    for (int id : featuresNear(reach)) consider(features_.at(id).classId, features_.at(id).geometry);
    if (bestM < grid.gridM()) return -1;  // meets its neighbours at points only
    // The two long sides of a strip are about equally long: keep its class when it may.
    return bestSameM >= 0.9 * bestM ? sliver.classId : best;
}

void SemanticMap::mergeClass(const GridOverlay& grid, int frameId, int classId,
                             std::vector<Piece>& classPieces, AddFrameStats& stats) {
    std::vector<const OGRGeometry*> shapes;  // pieces, then the same-class features near them
    std::vector<double> scores, areas;
    std::vector<int> owner;  // feature id for features, -1 for pieces
    for (const Piece& p : classPieces) {
        shapes.push_back(&p.polygon);
        scores.push_back(p.score);
        areas.push_back(p.polygon.get_Area());
        owner.push_back(-1);
    }
    OGREnvelope piecesEnvelope;
    for (const Piece& p : classPieces) piecesEnvelope.Merge(envelopeOf(p.polygon));
    const double reachM = grid.gridM();
    piecesEnvelope = grown(piecesEnvelope, reachM);
    for (int id : featuresNear(piecesEnvelope)) {
        const MapFeature& f = features_.at(id);
        if (f.classId != classId) continue;
        shapes.push_back(&f.geometry);
        scores.push_back(f.meanScore);
        areas.push_back(f.areaM2);
        owner.push_back(id);
    }
    // Connected groups by touch or overlap (within a grid step: separate overlays round cuts apart).
    const int n = static_cast<int>(shapes.size());
    std::vector<int> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<OGREnvelope> envelopes(n);
    for (int i = 0; i < n; ++i) envelopes[i] = grown(envelopeOf(*shapes[i]), reachM);
    const GridShapes geos(grid, shapes);
    for (int i = 0; i < n; ++i)
        for (int k = i + 1; k < n; ++k)
            // k's index serves every earlier shape: features come after the pieces, and are the large ones.
            if (findRoot(parent, i) != findRoot(parent, k) &&
                envelopesIntersect(envelopes[i], envelopes[k]) && geos.near(k, i))
                parent[findRoot(parent, i)] = findRoot(parent, k);
    std::map<int, std::vector<int>> groups;
    for (int i = 0; i < n; ++i) groups[findRoot(parent, i)].push_back(i);

    const MapClass cls = classFor(classId);
    for (const auto& [root, members] : groups) {
        if (owner[members.front()] >= 0) continue;  // features only: no new piece reached them
        MapFeature merged;
        OGRGeometryCollection all;
        double scoreSum = 0, scoreArea = 0;
        int keepId = -1;
        for (int i : members) {
            addPolygons(*shapes[i], all);
            if (std::isfinite(scores[i])) scoreSum += scores[i] * areas[i], scoreArea += areas[i];
            if (owner[i] >= 0) {
                const MapFeature& f = features_.at(owner[i]);
                merged.frameIds.insert(f.frameIds.begin(), f.frameIds.end());
                keepId = keepId < 0 ? owner[i] : std::min(keepId, owner[i]);
            }
        }
        // On the grid, and closing what lies between members that their overlays rounded apart: edges that
        // two members share dissolve, and a seam leaves no crack or thin hole.
        merged.geometry = grid.unionClosingGaps(all, kSeamGapGridSteps * grid.gridM());
        // Absorbed features leave the map before the group comes back as one.
        for (int i : members)
            if (owner[i] >= 0) {
                unindexFeature(features_.at(owner[i]));
                features_.erase(owner[i]);
                ++stats.featuresMerged;
            }
        merged.id = keepId >= 0 ? keepId : nextId_++;
        merged.classId = classId;
        merged.className = cls.name;
        merged.instanceLabel = cls.instanceLabel;
        merged.colour = cls.colour;
        merged.areaM2 = merged.geometry.get_Area();
        merged.frameIds.insert(frameId);
        if (scoreArea > 0) merged.meanScore = scoreSum / scoreArea;
        if (merged.geometry.IsEmpty()) continue;
        indexFeature(merged);
        features_.emplace(merged.id, std::move(merged));
    }
}

}  // namespace spectramap
