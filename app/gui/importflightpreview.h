#pragma once
// Import Flight's preview: the core import (pipeline/sessionimport.h, what `spectramap-cli flight import`
// runs) and what the map canvas draws of it before any processing: the log's track as a line and each kept
// frame's footprint, on the terrain when a DEM is given, in the UTM zone processing will use (the first
// frame's).
#include <filesystem>
#include <string>
#include <vector>

#include "mapscene.h"
#include "source/flightimport.h"
#include "source/sourcerequest.h"

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::gui {

struct ImportFlightRequest {
    std::filesystem::path frames;  // a folder of cubes and telemetry.csv, or a camera session file (.cu3s)
    SourceOptions sessionOptions;  // a session's plugin settings (Cuvis: settings-dir)
    std::filesystem::path logPath;
    FlightImportOptions options;  // options.flightFile: where the flight will be written
};

struct ImportFlightPreview {
    ImportFlightRequest request;
    FlightImport import;
    MapScene scene;                     // the track and the kept frames' footprints
    std::vector<std::string> notDrawn;  // "frame 3: ..." for footprints that could not be drawn
};

// The track and the footprints of the import's flight. A frame whose footprint cannot be drawn (a ray off
// the DEM) is named in notDrawn, not an error: processing would say the same of it.
MapScene importScene(const FlightImport& import, std::vector<std::string>* notDrawn = nullptr);

// Runs the import (a session through the registry's session plugin) and builds its scene. Throws Error naming
// the file (importFramesFlight's errors).
ImportFlightPreview previewFlightImport(const PluginRegistry& registry, const ImportFlightRequest& request);

// Writes the flight (atomically) to path: the previewed one when it was imported for that path, else the
// same import again for it (the flight's cube and DEM paths are relative to its folder).
void saveImportedFlight(const PluginRegistry& registry, const ImportFlightPreview& preview,
                        const std::filesystem::path& path);

}  // namespace spectramap::gui
