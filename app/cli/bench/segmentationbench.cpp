#include "bench/segmentationbench.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "cube/labelmat.h"
#include "segment/approximationchoice.h"
#include "segment/edgedetection.h"
#include "segment/regionextraction.h"

namespace spectramap {

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

template <class F>
double timeMs(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

SegmentationBenchResult runSegmentationBench(const SegmentationBenchOptions& options) {
    SegmentationBenchResult result;
    const cv::Mat labels = generateSyntheticLabels(options.frame);
    const LabelImage image = labelImageFromMat(labels);
    result.width = image.width;
    result.height = image.height;
    const FrameGeometry frame =
        FrameGeometry::square(image.width, image.height, options.heightAglM, options.fovDeg);
    result.pixelAreaM2 = frame.pixelAreaM2();
    const int reps = std::max(1, options.repetitions);

    std::vector<double> edges, regions, filter;
    RegionMap filtered;
    for (int r = 0; r < reps; ++r) {
        cv::Mat e;
        edges.push_back(timeMs([&] { e = detectEdges(labels); }));
        // The pipeline's way: the raster sieve, then tracing what remains.
        FilteredRegionMap out = extractFilteredRegions(image, minAreaInPixels(frame, options.minAreaM2));
        regions.push_back(out.extractMs);
        filter.push_back(out.filterMs);
        result.regionsBefore = out.filter.regionsBefore;
        result.regionsAfter = out.map.regionCount();
        if (r == 0) filtered = std::move(out.map);
    }
    result.edgesMs = median(edges);
    result.regionsMs = median(regions);
    result.filterMs = median(filter);

    const std::vector<Region> exact = filtered.toRegions();
    std::size_t example = 0;
    for (std::size_t i = 0; i < exact.size(); ++i)
        if (std::llabs(static_cast<long long>(exact[i].polygon.vertexCount()) - 500) <
            std::llabs(static_cast<long long>(exact[example].polygon.vertexCount()) - 500))
            example = i;
    for (ApproximationMethod method : {ApproximationMethod::Thickness, ApproximationMethod::DouglasPeucker})
        for (double tolerance : options.tolerancesPx) {
            BenchApproximation b;
            b.method = method;
            b.tolerancePx = tolerance;
            ApproximationOptions approx;
            approx.method = method;
            approx.tolerancePx = tolerance;
            std::vector<double> times;
            std::vector<Region> polygons;
            ApproximatedBoundaries details;
            for (int r = 0; r < reps; ++r)
                times.push_back(timeMs([&] { polygons = approximateRegions(filtered, approx, &details); }));
            b.timeMs = median(times);
            b.iterations = details.iterations;
            b.arcsRefined = details.arcsRefined;
            const ApproximationReport report = compareApproximation(exact, polygons, options.withHausdorff);
            b.verticesBefore = report.verticesBefore;
            b.verticesAfter = report.verticesAfter;
            b.areaChangePx = report.areaChangePx;
            b.maxHausdorffPx = report.maxHausdorffPx;
            b.meanHausdorffPx = report.meanHausdorffPx;
            if (!exact.empty()) {
                b.exampleVerticesBefore = report.polygons[example].verticesBefore;
                b.exampleVerticesAfter = report.polygons[example].verticesAfter;
                b.exampleHausdorffPx = report.polygons[example].hausdorffPx;
            }
            result.approximations.push_back(b);
        }
    return result;
}

std::string formatSegmentationBench(const SegmentationBenchResult& r) {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "Frame %d x %d, %d regions, %d after the area filter (pixel %.3g m^2)\n",
                  r.width, r.height, r.regionsBefore, r.regionsAfter, r.pixelAreaM2);
    out += line;
    std::snprintf(line, sizeof line, "Edges %.2f ms, contours + regions %.2f ms, area filter %.2f ms\n",
                  r.edgesMs, r.regionsMs, r.filterMs);
    out += line;
    out +=
        "method     tol px   time ms  rounds refined   vertices before -> after   area change px  "
        "Hausdorff max/mean px  example (~500 vertices)\n";
    for (const auto& a : r.approximations) {
        std::snprintf(
            line, sizeof line,
            "%-10s %6.2f %9.2f  %6d %7d  %9zu -> %-9zu %16.1f  %10.2f / %-8.3f  %zu -> %zu (%.2f px)\n",
            approximationChoiceName(a.method).c_str(), a.tolerancePx, a.timeMs,
            a.iterations, a.arcsRefined, a.verticesBefore, a.verticesAfter, a.areaChangePx, a.maxHausdorffPx,
            a.meanHausdorffPx, a.exampleVerticesBefore, a.exampleVerticesAfter, a.exampleHausdorffPx);
        out += line;
    }
    return out;
}

}  // namespace spectramap
