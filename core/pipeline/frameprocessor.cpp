#include "pipeline/frameprocessor.h"

#include <cmath>

#include "classify/libraryreferences.h"
#include "plugin/pluginregistry.h"
#include "segment/areafilter.h"
#include "segment/regionextraction.h"
#include "util/error.h"
#include "util/feedback.h"
#include "util/timing.h"

namespace spectramap {

namespace {

OGRPolygon groundPolygon(const GridPolygon& polygon, const FrameGeoreferencer& georef) {
    OGRPolygon out;
    for (const Ring& ring : polygon.rings) {
        if (ring.size() < 3) continue;
        auto* r = new OGRLinearRing();
        r->setNumPoints(static_cast<int>(ring.size()) + 1, FALSE);
        for (std::size_t i = 0; i <= ring.size(); ++i) {
            const GridPoint& p = ring[i % ring.size()];
            const UtmPoint g = georef.toMap(p.x, p.y);
            r->setPoint(static_cast<int>(i), g.eastingM, g.northingM);
        }
        out.addRingDirectly(r);
    }
    return out;
}

}  // namespace

FrameProcessor::FrameProcessor(const SpectralLibrary& library, const PluginRegistry& registry,
                               const ProcessOptions& options)
    : library_(library), options_(options) {
    const std::string& pluginId = options.classifierId;
    classifier_ = registry.createClassifier(pluginId);
    settings_.threads = options.threads;
    settings_.threshold = options.threshold.value_or(registry.classifierThreshold(pluginId).defaultValue);
}

FrameProcessor::~FrameProcessor() = default;

FrameOutcome FrameProcessor::process(const Cube& cube, const FlightCamera& flightCamera, int frameId,
                                     std::int64_t timeUtcMs, const FramePose& pose, SemanticMap& map,
                                     StageTimes& t, std::vector<std::uint16_t>* labelsOut) const {
    FrameOutcome outcome;
    outcome.frameId = frameId;
    if (cube.width() != flightCamera.widthPx || cube.height() != flightCamera.heightPx)
        throw Error("the cube is " + std::to_string(cube.width()) + " x " + std::to_string(cube.height()) +
                    " px, the camera " + std::to_string(flightCamera.widthPx) + " x " +
                    std::to_string(flightCamera.heightPx));
    Stopwatch watch;
    const CameraModel camera = CameraModel::fromFlight(flightCamera, pose.fovDeg);
    const FrameGeoreferencer georef(camera, CameraPose::fromFrame(pose), map.zone(),
                                    options_.headingReference);
    // The footprint first: one too large for the map is refused before the frame's work is done.
    MapFootprint footprint;
    footprint.frameId = frameId;
    footprint.timeUtcMs = timeUtcMs;
    footprint.gsdM = georef.gsdM();
    footprint.centre = georef.centre();
    for (const UtmPoint& p : georef.footprint()) footprint.corners.push_back(p);
    SemanticMap::checkFootprint(footprint);

    watch.restart();
    std::vector<ClassReference> references = referencesForCube(library_, cube);
    applyClassThresholds(references, options_.classThresholds);
    const ClassificationResult classes =
        classifier_->classify(cube, references, settings_, options_.feedback);
    t.classificationMs += watch.elapsedMs();
    // A cancel takes effect between stages (not only between frames: a full-size frame's stages take
    // hundreds of ms each); the frame is then left out whole and the map keeps the frames before it.
    throwIfCanceled(options_.feedback);

    double minAreaPx = 0;
    if (options_.minAreaM2 > 0)
        minAreaPx = minAreaInPixels(
            FrameGeometry{cube.width(), cube.height(), pose.heightAglM, camera.fovXDeg, camera.fovYDeg},
            options_.minAreaM2);
    FilteredRegionMap filtered = extractFilteredRegions(classes.image(), minAreaPx);
    RegionMap& regions = filtered.map;
    if (labelsOut) *labelsOut = regions.labels;
    t.contourMs += filtered.extractMs;
    t.filterMs += filtered.filterMs;
    throwIfCanceled(options_.feedback);
    watch.restart();
    std::vector<Region> polygons;
    if (options_.approximation) {
        ApproximationOptions approx;
        approx.method = *options_.approximation;
        approx.tolerancePx = options_.tolerancePx;
        polygons = approximateRegions(regions, approx);
    } else {
        polygons = regions.toRegions();
    }
    t.approximationMs += watch.elapsedMs();
    outcome.regions = regions.regionCount();

    watch.restart();
    // Mean best score per region, over its (filtered) pixels.
    const cv::Mat ids = regions.regionIdImage();
    std::vector<double> scoreSum(regions.regionCount(), 0.0);
    std::vector<std::int64_t> scoreCount(regions.regionCount(), 0);
    for (int y = 0; y < classes.height; ++y) {
        const std::int32_t* row = ids.ptr<std::int32_t>(y);
        for (int x = 0; x < classes.width; ++x) {
            const float s = classes.bestScore[static_cast<std::size_t>(y) * classes.width + x];
            if (row[x] >= 0 && std::isfinite(s)) scoreSum[row[x]] += s, ++scoreCount[row[x]];
        }
    }
    std::vector<FramePolygon> ground;
    for (const Region& r : polygons) {
        if (r.classId == 0) continue;  // unknown pixels make no feature
        FramePolygon fp;
        fp.classId = r.classId;
        fp.polygon = groundPolygon(r.polygon, georef);
        if (r.id >= 0 && r.id < regions.regionCount() && scoreCount[r.id] > 0)
            fp.meanScore = scoreSum[r.id] / scoreCount[r.id];
        ground.push_back(std::move(fp));
    }
    t.georeferencingMs += watch.elapsedMs();
    outcome.polygons = static_cast<int>(ground.size());
    throwIfCanceled(options_.feedback);  // the last point before the map changes

    watch.restart();
    outcome.stitch = map.addFrame(footprint, ground, options_.minAreaM2);
    t.stitchingMs += watch.elapsedMs();
    outcome.ok = true;
    return outcome;
}

}  // namespace spectramap
