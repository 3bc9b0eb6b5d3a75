#include "pipeline/frameprocessor.h"

#include <cmath>

#include "geo/framegeoreferencer.h"
#include "pipeline/framesegmentation.h"
#include "segment/areafilter.h"
#include "util/error.h"
#include "util/feedback.h"
#include "util/timing.h"

namespace spectramap {

namespace {

// Over a terrain a straight image edge is a curve on the ground: appendGroundRing densifies it (flat ground
// maps lines to lines: the vertices alone, exactly).
OGRPolygon groundPolygon(const GridPolygon& polygon, const FrameGeoreferencer& georef) {
    OGRPolygon out;
    std::vector<UtmPoint> points;
    std::vector<ImagePointPx> imageRing;
    for (const Ring& ring : polygon.rings) {
        if (ring.size() < 3) continue;
        points.clear();
        imageRing.clear();
        for (const GridPoint& p : ring) imageRing.push_back({double(p.x), double(p.y)});
        georef.appendGroundRing(points, imageRing);
        auto* r = new OGRLinearRing();
        r->setNumPoints(static_cast<int>(points.size()) + 1, FALSE);
        for (std::size_t i = 0; i <= points.size(); ++i) {
            const UtmPoint& g = points[i % points.size()];
            r->setPoint(static_cast<int>(i), g.eastingM, g.northingM);
        }
        out.addRingDirectly(r);
    }
    return out;
}

}  // namespace

std::vector<MapClass> mapClassesFor(const SpectralLibrary& library) {
    std::vector<MapClass> classes;
    for (const SpectralClass& c : library.classes())
        classes.push_back(
            {c.id, c.name, c.instanceLabel.empty() ? "things/" + c.name : c.instanceLabel, c.colour});
    return classes;
}

FrameProcessor::FrameProcessor(const SpectralLibrary& library, const PluginRegistry& registry,
                               const PipelineOptions& options,
                               std::optional<RadiometricCalibration> calibration,
                               std::shared_ptr<const Terrain> terrain)
    : library_(library),
      options_(options),
      classifier_(registry, options.classify),
      calibration_(std::move(calibration)),
      terrain_(std::move(terrain)) {
    if (calibration_) calibration_->validate();
}

FrameOutcome FrameProcessor::process(const Cube& cube, const FlightCamera& flightCamera, int frameId,
                                     std::int64_t timeUtcMs, const FramePose& pose,
                                     std::optional<double> integrationMs, SemanticMap& map, StageTimes& t,
                                     std::vector<std::uint16_t>* labelsOut, Feedback* feedback) const {
    FrameOutcome outcome;
    outcome.frameId = frameId;
    if (cube.width() != flightCamera.widthPx || cube.height() != flightCamera.heightPx)
        throw Error("the cube is " + std::to_string(cube.width()) + " x " + std::to_string(cube.height()) +
                    " px, the camera " + std::to_string(flightCamera.widthPx) + " x " +
                    std::to_string(flightCamera.heightPx));
    const CameraModel camera = CameraModel::fromFlight(flightCamera, pose.fovDeg);
    if (terrain_ && !std::isfinite(pose.altitudeM))
        throw Error("the frame has no altitudeM (above sea level), which the DEM needs");
    const FrameGeoreferencer georef(camera, CameraPose::fromFrame(pose), map.zone(),
                                    options_.headingReference, terrain_);
    outcome.heightAglM = georef.heightAglM();
    // The footprint first: one too large for the map is refused before the frame's work is done.
    MapFootprint footprint;
    footprint.frameId = frameId;
    footprint.timeUtcMs = timeUtcMs;
    footprint.gsdM = georef.gsdM();
    footprint.centre = georef.centre();
    footprint.outline = georef.groundOutline();
    const CheckedFootprint checked = SemanticMap::checkedFootprint(std::move(footprint));
    // The pixels' ground size follows the camera's height over the ground its axis meets: over a terrain
    // (the pose's heightAglM is not read), and on flat ground, where it is the pose's heightAglM.
    const FrameGeometry geometry{cube.width(), cube.height(), georef.axisHeightM(), camera.fovXDeg,
                                 camera.fovYDeg};
    if (options_.segment.minAreaM2 > 0) geometry.validate();

    // Before any work: a frame without the exposure its calibration needs is refused (throws).
    std::optional<BandAffine> calibration;
    if (calibration_) calibration = calibration_->affineFor(integrationMs, timeUtcMs);

    Stopwatch watch;
    ClassificationResult classes =
        classifier_.classify(cube, library_, feedback, calibration ? &*calibration : nullptr);
    t.classificationMs += watch.elapsedMs();
    // A cancel takes effect between stages (not only between frames: a full-size frame's stages take
    // hundreds of ms each); the frame is then left out whole and the map keeps the frames before it.
    std::vector<float> scores = std::move(classes.bestScore);
    const FrameSegmentation segmented =
        segmentFrame(std::move(classes.image()), geometry.pixelAreaM2(), options_.segment, feedback);
    const RegionMap& regions = segmented.regions;
    if (labelsOut) *labelsOut = regions.labels;
    t.contourMs += segmented.times.regionsMs;
    t.filterMs += segmented.times.filterMs;
    t.approximationMs += segmented.times.approximationMs;
    outcome.regions = regions.regionCount();

    watch.restart();
    const std::vector<double> meanScores = regionMeanScores(regions, scores);
    std::vector<FramePolygon> ground;
    for (const Region& r : segmented.polygons) {
        if (r.classId == 0) continue;  // unknown pixels make no feature
        FramePolygon fp;
        fp.classId = r.classId;
        fp.polygon = groundPolygon(r.polygon, georef);
        if (r.id >= 0 && r.id < regions.regionCount() && std::isfinite(meanScores[r.id]))
            fp.meanScore = meanScores[r.id];
        ground.push_back(std::move(fp));
    }
    t.georeferencingMs += watch.elapsedMs();
    outcome.polygons = static_cast<int>(ground.size());
    throwIfCanceled(feedback);  // the last point before the map changes

    watch.restart();
    outcome.stitch = map.addFrame(checked, ground, options_.segment.minAreaM2);
    t.stitchingMs += watch.elapsedMs();
    outcome.ok = true;
    return outcome;
}

}  // namespace spectramap
