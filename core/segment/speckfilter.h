#pragma once
// The cheap half of the area filter, on the raster before any boundary is traced. Noisy classifier output
// has tens of thousands of specks; most lie inside one large region. A region smaller than the minimum,
// away from the frame edge, whose only 4-neighbour is one region at least the minimum with no other small
// neighbour, is relabelled to that region's class: exactly what filterSmallRegions does with it (its only
// neighbour takes it; that neighbour is never absorbed, and no other decision depends on its area), so the
// result is identical while tracing and graph work shrink to the regions that need a decision.
#include <cstdint>

namespace spectramap {

struct SpeckFilterResult {
    int regions = 0;         // 4-connected regions before
    int specksAbsorbed = 0;  // regions relabelled
    std::int64_t pixelsRelabelled = 0;
};

// labels: row-major, width * height, edited in place.
SpeckFilterResult absorbEnclosedSpecks(std::uint16_t* labels, int width, int height, double minAreaPx);

}  // namespace spectramap
