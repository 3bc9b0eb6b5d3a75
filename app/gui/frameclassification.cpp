#include "frameclassification.h"

#include "pipeline/frameclassifier.h"
#include "pipeline/framesegmentation.h"
#include "segment/edgedetection.h"
#include "spectral/cubespectrum.h"
#include "util/feedback.h"

namespace spectramap::gui {

namespace {
// The area filter, the regions and their polygons (exact, and approximated when asked).
void vectorizeOutcome(const ClassificationRequest& request, ClassificationOutcome& outcome,
                      Feedback* feedback) {
    ClassificationResult& r = outcome.result;
    SegmentOptions segment = request.segment;
    if (!request.geometry) segment.minAreaM2 = 0;  // no ground area known: no area filter
    const double pixelAreaM2 = request.geometry ? request.geometry->pixelAreaM2() : 0.0;
    FrameSegmentation segmented = segmentFrame(r.image(), pixelAreaM2, segment, feedback);
    const RegionMap& regions = segmented.regions;
    outcome.polygons.regions = regions.regionCount();
    outcome.polygons.regionsAbsorbed = segmented.filter.regionsAbsorbed;
    // The overlay shows the filtered labels, so raster and polygons agree.
    if (segmented.filter.regionsAbsorbed > 0) r.labels = regions.labels;
    for (const Region& region : regions.toRegions()) {
        outcome.polygons.verticesExact += region.polygon.vertexCount();
        outcome.exactPolygons.push_back(region.polygon);
    }
    if (segment.approximation)
        for (Region& region : segmented.polygons) {
            outcome.polygons.verticesApproximated += region.polygon.vertexCount();
            outcome.approximatedPolygons.push_back(std::move(region.polygon));
        }
}

}  // namespace

ClassificationOutcome classifyFrame(const PluginRegistry& registry, const ClassificationRequest& request,
                                    Feedback* feedback) {
    ClassificationOutcome outcome;
    outcome.calibration = request.calibration;
    outcome.cube = request.cube;
    try {
        if (!request.cube || request.cube->empty()) throw std::runtime_error("no cube");
        outcome.result = FrameClassifier(registry, request.classify)
                             .classify(*request.cube, request.library, feedback,
                                       request.calibration ? &*request.calibration : nullptr);
        if (request.vectorize) vectorizeOutcome(request, outcome, feedback);
        outcome.edges.resize(outcome.result.labels.size());
        detectEdges(outcome.result.labels.data(), outcome.result.width, outcome.result.height,
                    outcome.edges.data());
        const int width = outcome.result.width;
        for (int y = 0; y < outcome.result.height; ++y) {
            if (feedback && feedback->isCanceled()) throw Canceled{};
            for (int x = 0; x < width; ++x) {
                const int label = outcome.result.labels[static_cast<std::size_t>(y) * width + x];
                if (label == 0) continue;
                const std::vector<double> spectrum =
                    request.calibration ? request.calibration->applied(request.cube->spectrumAsDouble(x, y))
                                        : request.cube->spectrumAsDouble(x, y);
                std::vector<double>& sum = outcome.classMeans[label];
                if (sum.empty()) sum.assign(spectrum.size(), 0.0);
                for (std::size_t b = 0; b < spectrum.size(); ++b) sum[b] += spectrum[b];
                ++outcome.classPixelCounts[label];
            }
        }
        // A gap in the mean curves where the cube has no data (its no-data value is no reflectance).
        const BandMask dataBands = request.dataBands ? *request.dataBands : cubeDataBands(*request.cube);
        for (auto& [label, sum] : outcome.classMeans) {
            for (double& v : sum) v /= static_cast<double>(outcome.classPixelCounts[label]);
            sum = withLeftOutBandsAsNan(std::move(sum), dataBands);
        }
    } catch (const Canceled&) {
        outcome.error = "canceled";
    } catch (const std::exception& e) {
        outcome.error = e.what();
    }
    return outcome;
}

}  // namespace spectramap::gui
