#include "clicommand.h"

namespace spectramap::cli {

const std::vector<CliCommand>& commands() {
    static const std::vector<CliCommand> table{
        {"info", "Describe a cube: dimensions, bands, sample type, interleave, wavelength range", runInfo},
        {"demo-data", "Write the synthetic demo flight (cubes, telemetry, truth raster, library)",
         runDemoData},
        {"render", "Write the false-RGB image of a cube as PNG", runRender},
        {"classify", "Classify a cube by spectral similarity to a library (label raster, scores)",
         runClassify},
        {"library", "Build and convert spectral libraries: pick, from-labels, import, export, list",
         runLibrary},
        {"bench", "Time the pipeline stages on a generated frame (median of repeats)", runBench},
        {"plugins", "List the plugins found (loaded, rejected, failed) with their threshold metadata",
         runPlugins},
        {"vectorize",
         "Turn a label image into class polygons (GeoPackage): area filter, polygon approximation",
         runVectorize},
        {"calibrate", "Raw counts to reflectance: dark, white reference, panels (empirical line) into the flight",
         runCalibrate},
        {"process", "Whole pipeline over a flight into one georeferenced, stitched map", runProcess},
        {"publish", "Publish a flight's map into a team map store (GeoPackage or PostGIS), replacing it",
         runPublish},
        {"flights", "List a team map store's flights with areas per class; remove one; class changes",
         runFlights},
        {"evaluate-map", "Compare a map with a truth raster: IoU, areas, edge error", runEvaluateMap},
        {"evaluate", "Accuracy against a truth raster: confusion matrix, OA, kappa, PA/UA, F1, IoU",
         runEvaluate},
        {"sources", "List the camera-source plugins (replay, Cuvis) and what each can open", runSources},
        {"live", "Real-time mapping: map frames from a camera source as they arrive (bounded, drop-oldest)",
         runLive},
        {"log", "Describe a drone flight log (PX4 ULog, ArduPilot DataFlash, CSV flight record)", runLog},
    };
    return table;
}

}  // namespace spectramap::cli
