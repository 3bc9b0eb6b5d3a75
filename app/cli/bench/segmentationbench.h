#pragma once
// The issue-4 benchmark behind `spectramap-cli bench --segmentation` (in the program, not in core: nothing
// else needs it): a generated frame through edges, regions, the area filter and both approximations at
// several tolerances, with timings (median of repetitions) and the approximation report (vertices, area
// change, Hausdorff distance).
#include <string>
#include <vector>

#include "bench/syntheticlabels.h"
#include "segment/areafilter.h"
#include "segment/boundaryapproximation.h"
#include "segment/polygonstats.h"

namespace spectramap {

struct SegmentationBenchOptions {
    SyntheticLabelOptions frame;
    double heightAglM = 30.0;
    double fovDeg = 30.0;
    double minAreaM2 = 0.01;  // with the defaults (7.3e-5 m^2 per pixel) about 138 pixels
    std::vector<double> tolerancesPx{0.5, 1.0, 2.0, 3.0, 5.0};
    int repetitions = 5;
    bool withHausdorff = true;
};

struct BenchApproximation {
    ApproximationMethod method = ApproximationMethod::Thickness;
    double tolerancePx = 0.0;
    double timeMs = 0.0;  // approximateBoundaries plus polygon assembly
    int iterations = 0;
    int arcsRefined = 0;
    std::size_t verticesBefore = 0, verticesAfter = 0;
    double areaChangePx = 0.0;
    double maxHausdorffPx = 0.0, meanHausdorffPx = 0.0;
    // The polygon whose exact outline has the vertex count nearest 500 (the paper's example).
    std::size_t exampleVerticesBefore = 0, exampleVerticesAfter = 0;
    double exampleHausdorffPx = 0.0;
};

struct SegmentationBenchResult {
    int width = 0, height = 0;
    int regionsBefore = 0, regionsAfter = 0;
    double pixelAreaM2 = 0.0;
    double edgesMs = 0.0, regionsMs = 0.0, filterMs = 0.0;
    std::vector<BenchApproximation> approximations;
};

SegmentationBenchResult runSegmentationBench(const SegmentationBenchOptions& options = {});
// Plain-text table of a result.
std::string formatSegmentationBench(const SegmentationBenchResult& result);

}  // namespace spectramap
