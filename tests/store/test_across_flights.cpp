// The latest and changes rules on squares whose areas are known exactly.
#include <gtest/gtest.h>

#include "store/acrossflights.h"

namespace spectramap {
namespace {

OGRMultiPolygon box(double x0, double y0, double x1, double y1) {
    OGRLinearRing ring;
    ring.addPoint(x0, y0);
    ring.addPoint(x1, y0);
    ring.addPoint(x1, y1);
    ring.addPoint(x0, y1);
    ring.closeRings();
    OGRPolygon polygon;
    polygon.addRing(&ring);
    OGRMultiPolygon out;
    out.addGeometry(&polygon);
    return out;
}

// A flight over [x0, x0+10] x [0, 10]: class `left` on its west half, `right` on its east half.
FlightGeometry flight(const std::string& id, std::int64_t endMs, double x0, const std::string& left,
                      const std::string& right) {
    FlightGeometry f;
    f.flightId = id;
    f.endUtcMs = endMs;
    f.coverage = box(x0, 0, x0 + 10, 10);
    f.features.push_back({1, left, "#000000", box(x0, 0, x0 + 5, 10)});
    f.features.push_back({2, right, "#ffffff", box(x0 + 5, 0, x0 + 10, 10)});
    return f;
}

std::map<std::string, double> areasOf(const std::vector<LatestPart>& parts, const std::string& flightId) {
    std::map<std::string, double> out;
    for (const LatestPart& p : parts)
        if (p.flightId == flightId) out[p.part.className] += p.areaM2;
    return out;
}

TEST(AcrossFlights, TheNewestFlightOwnsTheOverlap) {
    // Old over x 0..10, new over x 4..14: the new one owns 4..14, the old keeps 0..4 (all grass).
    const std::vector<FlightGeometry> flights{flight("new", 2000, 4, "soil", "crop"),
                                              flight("old", 1000, 0, "grass", "water")};
    const std::vector<LatestPart> parts = latestParts(flights);
    const auto old = areasOf(parts, "old");
    ASSERT_EQ(old.size(), 1u);
    EXPECT_NEAR(old.at("grass"), 40.0, 1e-9);
    const auto fresh = areasOf(parts, "new");
    EXPECT_NEAR(fresh.at("soil"), 50.0, 1e-9);
    EXPECT_NEAR(fresh.at("crop"), 50.0, 1e-9);
    // The order of the input does not matter, the end times do.
    const std::vector<FlightGeometry> swapped{flights[1], flights[0]};
    EXPECT_NEAR(areasOf(latestParts(swapped), "old").at("grass"), 40.0, 1e-9);
}

TEST(AcrossFlights, ChangesAreTheClassTransitionsOnTheOverlap) {
    const FlightGeometry older = flight("mon", 1000, 0, "grass", "water");
    const FlightGeometry newer = flight("wed", 2000, 4, "soil", "crop");
    // Overlap x 4..10: old grass 4..5 and water 5..10; new soil 4..9 and crop 9..10.
    std::map<std::pair<std::string, std::string>, double> areas;
    for (const ClassChange& c : classChanges(older, newer)) {
        EXPECT_EQ(c.fromFlight, "mon");
        EXPECT_EQ(c.toFlight, "wed");
        areas[{c.fromClass, c.toClass}] += c.areaM2;
    }
    EXPECT_EQ(areas.size(), 3u);
    EXPECT_NEAR((areas[{"grass", "soil"}]), 10.0, 1e-9);
    EXPECT_NEAR((areas[{"water", "soil"}]), 40.0, 1e-9);
    EXPECT_NEAR((areas[{"water", "crop"}]), 10.0, 1e-9);
    // The same ground twice is no change; flights apart share nothing.
    EXPECT_TRUE(classChanges(older, flight("again", 3000, 0, "grass", "water")).empty());
    EXPECT_TRUE(classChanges(older, flight("far", 3000, 50, "soil", "crop")).empty());
    EXPECT_EQ(consecutiveChanges({newer, older}).size(), 3u);
}

}  // namespace
}  // namespace spectramap
