#include "importflightpreview.h"

#include <memory>

#include "geo/framegeoreferencer.h"
#include "pipeline/flightprocessor.h"
#include "pipeline/sessionimport.h"
#include "util/error.h"

namespace spectramap::gui {

namespace fs = std::filesystem;

MapScene importScene(const FlightImport& import, std::vector<std::string>* notDrawn) {
    MapScene scene;
    const Flight& flight = import.flight;
    if (flight.frames.empty()) return scene;
    // The zone and terrain processing takes.
    scene.zone = processingZone(flight);
    const std::shared_ptr<const Terrain> terrain = processingTerrain(flight, scene.zone);
    for (const LogPositionSample& p : import.trackPositions) {
        const UtmPoint point = scene.zone.forward(p.latitudeDeg, p.longitudeDeg);
        scene.track << QPointF(point.eastingM, point.northingM);
    }
    scene.bounds = scene.track.boundingRect();
    for (const FlightFrame& frame : flight.frames) {
        try {
            const FrameGeoreferencer georef(CameraModel::fromFlight(flight.camera, frame.pose.fovDeg),
                                            CameraPose::fromFrame(frame.pose), scene.zone,
                                            HeadingReference::TrueNorth, terrain);
            MapSceneFootprint footprint;
            footprint.frameId = frame.id;
            for (const UtmPoint& p : georef.groundOutline())
                footprint.polygon << QPointF(p.eastingM, p.northingM);
            scene.bounds = scene.bounds.united(footprint.polygon.boundingRect());
            scene.footprints.push_back(std::move(footprint));
        } catch (const Error& e) {
            if (notDrawn) notDrawn->push_back("frame " + std::to_string(frame.id) + ": " + e.what());
        }
    }
    return scene;
}

ImportFlightPreview previewFlightImport(const PluginRegistry& registry, const ImportFlightRequest& request) {
    ImportFlightPreview preview;
    preview.request = request;
    preview.import = importFramesFlight(registry, request.frames, request.sessionOptions, request.logPath,
                                        request.options);
    preview.scene = importScene(preview.import, &preview.notDrawn);
    return preview;
}

void saveImportedFlight(const PluginRegistry& registry, const ImportFlightPreview& preview,
                        const fs::path& path) {
    std::error_code ec;
    const fs::path previewedFor = preview.request.options.flightFile;
    if (!previewedFor.empty() && fs::absolute(previewedFor, ec) == fs::absolute(path, ec)) {
        saveFlight(preview.import.flight, path);
        return;
    }
    FlightImportOptions options = preview.request.options;
    options.flightFile = path;
    const ImportFlightRequest& request = preview.request;
    saveFlight(
        importFramesFlight(registry, request.frames, request.sessionOptions, request.logPath, options).flight,
        path);
}

}  // namespace spectramap::gui
