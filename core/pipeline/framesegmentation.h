#pragma once
// The pipeline's pixel-space stage, after classification and before the ground: the optional majority
// filter, the area filter in square metres, the class regions with their shared boundaries, and the polygon
// approximation. One function for every path that turns labels into polygons: the map stage (FrameProcessor),
// the workstation's shown frame, `vectorize` and `bench`.
#include <vector>

#include "cube/labelimage.h"
#include "pipeline/pipelineoptions.h"
#include "segment/areafilter.h"
#include "segment/boundaryapproximation.h"
#include "segment/regionextraction.h"

namespace spectramap {

class Feedback;

struct SegmentTimes {
    double majorityMs = 0;  // the majority filter, when it ran
    double regionsMs = 0;   // tracing the regions that remain after the area filter
    double filterMs = 0;    // the area filter
    double approximationMs = 0;
};

struct FrameSegmentation {
    RegionMap regions;        // after the area filter; its labels are the filtered labels
    AreaFilterResult filter;  // filter.regionsBefore counts the regions of the labels as they came
    // One per region: approximated when options.approximation names a method, else the exact pixel boundaries
    // (regions.toRegions() gives those in either case).
    std::vector<Region> polygons;
    ApproximatedBoundaries approximation;  // how the approximation went (empty without one)
    SegmentTimes times;
};

// pixelAreaM2: the ground area of one pixel, which the area filter needs (options.minAreaM2 > 0; throws
// Error when it is not positive then). Throws Canceled between steps when feedback is canceled.
FrameSegmentation segmentFrame(LabelImage labels, double pixelAreaM2, const SegmentOptions& options,
                               const Feedback* feedback = nullptr);

// The mean of the finite scores over each region's pixels (index: region id; NaN for a region without
// one). scores: row-major, one per pixel of the regions' image.
std::vector<double> regionMeanScores(const RegionMap& regions, const std::vector<float>& scores);

}  // namespace spectramap
