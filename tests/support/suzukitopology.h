#pragma once
// Suzuki-Abe border following (OpenCV findContours, the paper's contour step) applied to every region's own
// mask: its outer border and hole borders, and the instance hierarchy (which region's hole holds it).
//
// The real-time path gets the same structure from the shared boundary graph (boundarygraph.h), which also
// gives the exact, shared polygon geometry; this is the paper's route kept as an independent reference (tests
// compare the two on random images) and for tools that want OpenCV's contours. It costs one findContours per
// region on its bounding box, so it is far slower on frames with large regions. Test support: not in the
// product.
#include <opencv2/core.hpp>

#include <vector>

#include "segment/regionextraction.h"

namespace spectramap {

struct SuzukiRegionTopology {
    int holes = 0;    // hole borders of the region (4-connected background components it encloses)
    int parent = -1;  // the region whose hole holds it (smallest enclosing hole), -1 if none
    std::vector<cv::Point> outerBorder;  // the outer border's pixel centres (frame coordinates)
};

std::vector<SuzukiRegionTopology> suzukiRegionTopology(const RegionMap& map);

}  // namespace spectramap
