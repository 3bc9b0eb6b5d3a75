#include "store/acrossflights.h"

#include <algorithm>
#include <map>
#include <memory>

#include "map/semanticmap.h"

namespace spectramap {

namespace {

// Newest first: the order the latest rule hands out ground in.
std::vector<const FlightGeometry*> newestFirst(const std::vector<FlightGeometry>& flights) {
    std::vector<const FlightGeometry*> order;
    for (const FlightGeometry& f : flights) order.push_back(&f);
    std::sort(order.begin(), order.end(), [](const FlightGeometry* a, const FlightGeometry* b) {
        return a->endUtcMs != b->endUtcMs ? a->endUtcMs > b->endUtcMs : a->flightId > b->flightId;
    });
    return order;
}

bool envelopesMeet(const OGRGeometry& a, const OGRGeometry& b) {
    OGREnvelope ea, eb;
    a.getEnvelope(&ea);
    b.getEnvelope(&eb);
    return ea.Intersects(eb);
}

OGRMultiPolygon intersection(const OGRGeometry& a, const OGRGeometry& b) {
    if (a.IsEmpty() || b.IsEmpty() || !envelopesMeet(a, b)) return {};
    std::unique_ptr<OGRGeometry> g(a.Intersection(&b));
    return polygonParts(g.get());
}

// Same-name polygons of a flight as one geometry each.
std::map<std::string, ClassPolygons> byClassName(const FlightGeometry& flight) {
    std::map<std::string, std::vector<const OGRGeometry*>> parts;
    std::map<std::string, ClassPolygons> out;
    for (const ClassPolygons& f : flight.features) {
        parts[f.className].push_back(&f.geometry);
        ClassPolygons& c = out[f.className];
        c.classId = f.classId;
        c.className = f.className;
        c.colour = f.colour;
    }
    for (auto& [name, list] : parts) out[name].geometry = unionOf(list);
    return out;
}

}  // namespace

OGRMultiPolygon unionOf(const std::vector<const OGRGeometry*>& geometries) {
    OGRMultiPolygon all;
    for (const OGRGeometry* g : geometries) {
        const OGRMultiPolygon parts = polygonParts(g);
        for (const OGRPolygon* p : parts) all.addGeometry(p);
    }
    if (all.IsEmpty()) return all;
    std::unique_ptr<OGRGeometry> u(all.UnionCascaded());
    return polygonParts(u.get());
}

std::vector<LatestPart> latestParts(const std::vector<FlightGeometry>& flights) {
    std::vector<LatestPart> out;
    OGRMultiPolygon claimed;  // coverage of the newer flights
    for (const FlightGeometry* flight : newestFirst(flights)) {
        OGRMultiPolygon visible = flight->coverage;
        if (!claimed.IsEmpty() && envelopesMeet(visible, claimed)) {
            std::unique_ptr<OGRGeometry> d(flight->coverage.Difference(&claimed));
            visible = polygonParts(d.get());
        }
        for (const ClassPolygons& f : flight->features) {
            ClassPolygons part = f;
            part.geometry = intersection(f.geometry, visible);
            if (part.geometry.IsEmpty()) continue;
            const double areaM2 = part.geometry.get_Area();
            out.push_back({flight->flightId, std::move(part), areaM2});
        }
        claimed = unionOf({&claimed, &flight->coverage});
    }
    return out;
}

std::vector<ClassChange> classChanges(const FlightGeometry& older, const FlightGeometry& newer) {
    std::vector<ClassChange> out;
    const OGRMultiPolygon overlap = intersection(older.coverage, newer.coverage);
    if (overlap.IsEmpty()) return out;
    const auto before = byClassName(older);
    const auto after = byClassName(newer);
    for (const auto& [fromName, from] : before) {
        const OGRMultiPolygon fromHere = intersection(from.geometry, overlap);
        if (fromHere.IsEmpty()) continue;
        for (const auto& [toName, to] : after) {
            if (toName == fromName) continue;
            OGRMultiPolygon g = intersection(fromHere, to.geometry);
            if (g.IsEmpty()) continue;
            const double areaM2 = g.get_Area();
            out.push_back({older.flightId, newer.flightId, fromName, toName, from.classId, to.classId,
                           std::move(g), areaM2});
        }
    }
    return out;
}

std::vector<ClassChange> consecutiveChanges(const std::vector<FlightGeometry>& flights) {
    std::vector<const FlightGeometry*> order = newestFirst(flights);
    std::reverse(order.begin(), order.end());
    std::vector<ClassChange> out;
    for (std::size_t i = 1; i < order.size(); ++i) {
        std::vector<ClassChange> pair = classChanges(*order[i - 1], *order[i]);
        std::move(pair.begin(), pair.end(), std::back_inserter(out));
    }
    return out;
}

}  // namespace spectramap
