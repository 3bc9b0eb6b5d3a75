#include "frameclassification.h"

#include "classify/libraryreferences.h"
#include "plugin/pluginregistry.h"
#include "segment/edgedetection.h"
#include "segment/regionextraction.h"
#include "util/feedback.h"

namespace spectramap::gui {

namespace {
// The area filter, the regions and their polygons (exact, and approximated when asked).
void vectorizeOutcome(const ClassificationRequest& request, ClassificationOutcome& outcome) {
    ClassificationResult& r = outcome.result;
    const bool filter = request.geometry && request.minAreaM2 > 0;
    FilteredRegionMap filtered = extractFilteredRegions(
        r.image(), filter ? minAreaInPixels(*request.geometry, request.minAreaM2) : 0.0);
    RegionMap& regions = filtered.map;
    outcome.polygons.regions = regions.regionCount();
    outcome.polygons.regionsAbsorbed = filtered.filter.regionsAbsorbed;
    // The overlay shows the filtered labels, so raster and polygons agree.
    if (filtered.filter.regionsAbsorbed > 0) r.labels = regions.labels;
    for (const Region& region : regions.toRegions()) {
        outcome.polygons.verticesExact += region.polygon.vertexCount();
        outcome.exactPolygons.push_back(region.polygon);
    }
    if (request.approximation) {
        ApproximationOptions options;
        options.method = *request.approximation;
        options.tolerancePx = request.tolerancePx;
        for (const Region& region : approximateRegions(regions, options)) {
            outcome.polygons.verticesApproximated += region.polygon.vertexCount();
            outcome.approximatedPolygons.push_back(region.polygon);
        }
    }
}

}  // namespace

ClassificationOutcome classifyFrame(const PluginRegistry& registry, const ClassificationRequest& request,
                                    Feedback* feedback) {
    ClassificationOutcome outcome;
    outcome.cube = request.cube;
    try {
        if (!request.cube || request.cube->empty()) throw std::runtime_error("no cube");
        if (request.library.empty()) throw std::runtime_error("the library has no classes");
        std::vector<ClassReference> references = referencesForCube(request.library, *request.cube);
        applyClassThresholds(references, request.classThresholds);
        ClassifierSettings settings;
        settings.threshold = request.threshold;
        outcome.result = registry.createClassifier(request.classifierId)
                             ->classify(*request.cube, references, settings, feedback);
        if (request.vectorize) vectorizeOutcome(request, outcome);
        outcome.edges.resize(outcome.result.labels.size());
        detectEdges(outcome.result.labels.data(), outcome.result.width, outcome.result.height,
                    outcome.edges.data());
        const int width = outcome.result.width;
        for (int y = 0; y < outcome.result.height; ++y) {
            if (feedback && feedback->isCanceled()) throw Canceled{};
            for (int x = 0; x < width; ++x) {
                const int label = outcome.result.labels[static_cast<std::size_t>(y) * width + x];
                if (label == 0) continue;
                const std::vector<double> spectrum = request.cube->spectrumAsDouble(x, y);
                std::vector<double>& sum = outcome.classMeans[label];
                if (sum.empty()) sum.assign(spectrum.size(), 0.0);
                for (std::size_t b = 0; b < spectrum.size(); ++b) sum[b] += spectrum[b];
                ++outcome.classPixelCounts[label];
            }
        }
        for (auto& [label, sum] : outcome.classMeans)
            for (double& v : sum) v /= static_cast<double>(outcome.classPixelCounts[label]);
    } catch (const Canceled&) {
        outcome.error = "canceled";
    } catch (const std::exception& e) {
        outcome.error = e.what();
    }
    return outcome;
}

}  // namespace spectramap::gui
