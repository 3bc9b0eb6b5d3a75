#include "pipeline/framesegmentation.h"

#include <cmath>
#include <limits>

#include "segment/majorityfilter.h"
#include "util/error.h"
#include "util/feedback.h"
#include "util/timing.h"

namespace spectramap {

FrameSegmentation segmentFrame(LabelImage labels, double pixelAreaM2, const SegmentOptions& options,
                               const Feedback* feedback) {
    if (!(options.minAreaM2 >= 0) || !std::isfinite(options.minAreaM2))
        throw Error("the minimum area must be a finite number of square metres, at least 0");
    double minAreaPx = 0;
    if (options.minAreaM2 > 0) {
        if (!(pixelAreaM2 > 0) || !std::isfinite(pixelAreaM2))
            throw Error("the area filter needs the ground area of a pixel");
        minAreaPx = minAreaInPixels(pixelAreaM2, options.minAreaM2);
    }
    FrameSegmentation out;
    if (options.majorityPx > 1) {
        Stopwatch watch;
        labels = majorityFilter(labels, options.majorityPx);
        out.times.majorityMs = watch.elapsedMs();
        throwIfCanceled(feedback);
    }
    FilteredRegionMap filtered = extractFilteredRegions(std::move(labels), minAreaPx);
    out.regions = std::move(filtered.map);
    out.filter = filtered.filter;
    out.times.regionsMs = filtered.extractMs;
    out.times.filterMs = filtered.filterMs;
    throwIfCanceled(feedback);

    if (options.approximation) {
        Stopwatch watch;
        ApproximationOptions approximation;
        approximation.method = *options.approximation;
        approximation.tolerancePx = options.tolerancePx;
        approximation.validateWithGeos = options.validateWithGeos;
        out.polygons = approximateRegions(out.regions, approximation, &out.approximation);
        out.times.approximationMs = watch.elapsedMs();
    } else {
        out.polygons = out.regions.toRegions();
    }
    throwIfCanceled(feedback);
    return out;
}

std::vector<double> regionMeanScores(const RegionMap& regions, const std::vector<float>& scores) {
    if (scores.size() != regions.pixelCount())
        throw Error("regionMeanScores: " + std::to_string(scores.size()) + " scores for " +
                    std::to_string(regions.pixelCount()) + " pixels");
    std::vector<double> sum(regions.regionCount(), 0.0);
    std::vector<std::int64_t> count(regions.regionCount(), 0);
    // Over the runs rather than a region-id image: no frame-sized array, one region look-up per run.
    for (int y = 0; y < regions.height; ++y) {
        const float* row = scores.data() + regions.index(0, y);
        for (std::int32_t r = regions.rowStart[y]; r < regions.rowStart[y + 1]; ++r) {
            const PixelRun& run = regions.runs[r];
            double s = 0;
            std::int64_t n = 0;
            for (std::int32_t x = run.x0; x < run.x1; ++x)
                if (std::isfinite(row[x])) s += row[x], ++n;
            sum[run.region] += s;
            count[run.region] += n;
        }
    }
    std::vector<double> mean(sum.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < sum.size(); ++i)
        if (count[i] > 0) mean[i] = sum[i] / static_cast<double>(count[i]);
    return mean;
}

}  // namespace spectramap
