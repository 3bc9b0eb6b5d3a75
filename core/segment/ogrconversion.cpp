#include "segment/ogrconversion.h"

#include <utility>

namespace spectramap {

namespace {

template <typename ToXY>
std::unique_ptr<OGRPolygon> convert(const GridPolygon& polygon, ToXY toXY) {
    auto out = std::make_unique<OGRPolygon>();
    for (const Ring& ring : polygon.rings) {
        auto* r = new OGRLinearRing();
        r->setNumPoints(static_cast<int>(ring.size()) + 1, FALSE);
        for (std::size_t i = 0; i <= ring.size() && !ring.empty(); ++i) {
            const GridPoint& p = ring[i % ring.size()];
            const auto [x, y] = toXY(p);
            r->setPoint(static_cast<int>(i), x, y);
        }
        out->addRingDirectly(r);
    }
    return out;
}

}  // namespace

std::unique_ptr<OGRPolygon> toOgrPolygon(const GridPolygon& polygon) {
    return convert(polygon, [](const GridPoint& p) { return std::pair<double, double>(p.x, p.y); });
}

std::unique_ptr<OGRPolygon> toOgrPolygon(const GridPolygon& polygon, const RasterGeoreference& georeference) {
    return convert(polygon, [&](const GridPoint& p) {
        return std::pair<double, double>(georeference.xOf(p.x, p.y), georeference.yOf(p.x, p.y));
    });
}

}  // namespace spectramap
