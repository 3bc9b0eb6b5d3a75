#include "pipeline/flightprocessor.h"

#include <cmath>

#include "classify/libraryreferences.h"
#include "cube/cubereader.h"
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

int ProcessResult::failedFrames() const {
    int n = 0;
    for (const FrameOutcome& f : frames) n += f.ok ? 0 : 1;
    return n;
}

std::vector<MapClass> mapClassesFor(const SpectralLibrary& library) {
    std::vector<MapClass> classes;
    for (const SpectralClass& c : library.classes())
        classes.push_back(
            {c.id, c.name, c.instanceLabel.empty() ? "things/" + c.name : c.instanceLabel, c.colour});
    return classes;
}

ProcessResult processFlight(const Flight& flight, const SpectralLibrary& library,
                            const PluginRegistry& registry, const ProcessOptions& options,
                            const ProcessProgress& progress, const FrameDone& frameDone) {
    if (flight.frames.empty()) throw Error("the flight has no frames");
    Stopwatch total;
    const FramePose& first = flight.frames.front().pose;
    // The first frame's zone for the whole flight, so a flight across a zone edge stays in one CRS.
    ProcessResult result{
        SemanticMap(UtmZone::forPoint(first.latitudeDeg, first.longitudeDeg), mapClassesFor(library)),
        {},
        {},
        0,
        false};
    const std::string pluginId = PluginRegistry::classifierIdFor(options.measure);
    const auto classifier = registry.createClassifier(pluginId);
    ClassifierSettings settings;
    settings.threads = options.threads;
    settings.threshold = options.threshold.value_or(registry.classifierThreshold(pluginId).defaultValue);
    result.thresholdUsed = settings.threshold;
    StageTimes& t = result.times;

    const int count = static_cast<int>(flight.frames.size());
    for (int index = 0; index < count; ++index) {
        const FlightFrame& frame = flight.frames[index];
        if (options.feedback && options.feedback->isCanceled()) {
            result.canceled = true;
            break;
        }
        if (progress) progress(index, count, frame);
        FrameOutcome outcome;
        outcome.frameId = frame.id;
        try {
            Stopwatch watch;
            const Cube cube = readCube(flight.cubePath(frame));
            t.readMs += watch.elapsedMs();
            if (cube.width() != flight.camera.widthPx || cube.height() != flight.camera.heightPx)
                throw Error("the cube is " + std::to_string(cube.width()) + " x " +
                            std::to_string(cube.height()) + " px, the camera " +
                            std::to_string(flight.camera.widthPx) + " x " +
                            std::to_string(flight.camera.heightPx));
            const CameraModel camera = CameraModel::fromFlight(flight.camera, frame.pose.fovDeg);
            const FrameGeoreferencer georef(camera, CameraPose::fromFrame(frame.pose), result.map.zone(),
                                            options.headingReference);

            watch.restart();
            std::vector<ClassReference> references = referencesForCube(library, cube);
            for (ClassReference& ref : references) {
                const auto own = options.classThresholds.find(ref.classId);
                if (own != options.classThresholds.end()) ref.threshold = own->second;
            }
            const ClassificationResult classes =
                classifier->classify(cube, references, settings, options.feedback);
            t.classificationMs += watch.elapsedMs();

            watch.restart();
            RegionMap regions = extractRegions(classes.labels.data(), classes.width, classes.height);
            t.contourMs += watch.elapsedMs();
            if (options.minAreaM2 > 0) {
                watch.restart();
                const FrameGeometry geometry{cube.width(), cube.height(), frame.pose.heightAglM,
                                             camera.fovXDeg, camera.fovYDeg};
                filterSmallRegions(regions, geometry, options.minAreaM2);
                t.filterMs += watch.elapsedMs();
            }
            watch.restart();
            std::vector<Region> polygons;
            if (options.approximation) {
                ApproximationOptions approx;
                approx.method = *options.approximation;
                approx.tolerancePx = options.tolerancePx;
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
            MapFootprint footprint;
            footprint.frameId = frame.id;
            footprint.timeUtcMs = frame.timeUtcMs;
            footprint.gsdM = georef.gsdM();
            footprint.centre = georef.centre();
            for (const UtmPoint& p : georef.footprint()) footprint.corners.push_back(p);
            t.georeferencingMs += watch.elapsedMs();
            outcome.polygons = static_cast<int>(ground.size());

            watch.restart();
            outcome.stitch = result.map.addFrame(footprint, ground);
            t.stitchingMs += watch.elapsedMs();
            outcome.ok = true;
        } catch (const Canceled&) {
            result.canceled = true;
            break;
        } catch (const std::exception& e) {
            const std::string message = "frame " + std::to_string(frame.id) + " (" +
                                        flight.cubePath(frame).string() + "): " + e.what();
            if (!options.keepGoing) throw Error(message);
            outcome.error = message;
        }
        result.frames.push_back(outcome);
        if (frameDone) frameDone(outcome, result.map);
    }
    t.totalMs = total.elapsedMs();
    return result;
}

}  // namespace spectramap
