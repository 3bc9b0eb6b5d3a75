// spectramap-cli process --flight FLIGHT --library LIB.json --classifier ID|--measure M [--threshold T]
//                        [--min-area-m2 A]
//                        [--approx thickness|dp|none --tolerance-px T] [--heading-north true|grid]
//                        --out MAP.gpkg [--shapefile DIR] [--geojson FILE] [--kml FILE]
//                        [--mosaic CLASSES.tif [--mosaic-cell-m C]] [--ontology MAP.ttl] [--keep-going]
//                        [--threads N] [--publish STORE [--flight-id ID]] [--dem DEM.tif]
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "clicommand.h"
#include "cliparser.h"
#include "export/mapexport.h"
#include "export/ontologyexport.h"
#include "pipeline/flightprocessor.h"
#include "pipelineoptions.h"
#include "plugin/pluginregistry.h"
#include "runfiles.h"
#include "spectral/import/libraryimport.h"
#include "stagetable.h"
#include "store/storeconnection.h"
#include "storepublish.h"
#include "util/atomicfile.h"
#include "util/error.h"
#include "util/timing.h"

namespace spectramap::cli {

int runProcess(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Run the whole pipeline over a flight (classify, regions, area filter, approximation, "
        "georeferencing, "
        "stitching) and write the semantic map.");
    parser.addOption({"flight", "The flight folder or its flight file.", "path"});
    parser.addOption({"library", "Spectral library (default: the flight's library).", "file"});
    parser.addOption({"dem",
                      "Terrain (DEM/DSM, any GDAL raster in any CRS) to georeference on (default: the "
                      "flight's dem; without one, flat ground heightAglM below each frame).",
                      "file"});
    addPipelineOptions(parser);
    parser.addOption({"out", "The GeoPackage to write (layers features and footprints).", "file"});
    parser.addOption({"shapefile", "Also write features.shp and footprints.shp into this folder.", "dir"});
    parser.addOption({"geojson", "Also write the features as GeoJSON (RFC 7946, WGS 84).", "file"});
    parser.addOption({"kml", "Also write KML.", "file"});
    parser.addOption({"mosaic", "Also write the class mosaic GeoTIFF.", "file"});
    parser.addOption({"ontology", "Also write the map as RDF Turtle (GeoSPARQL geometries).", "file"});
    parser.addOption({"mosaic-cell-m", "Mosaic cell size in metres (default: the finest frame GSD).", "m"});
    parser.addOption({"keep-going", "Skip bad frames, write what could be made, then exit 1."});
    addSourceOption(parser);  // for a flight whose frames are in a camera session (sources.cuvis)
    parser.addOption({"publish",
                      "After writing the map, publish it into this team map store (a .gpkg path or PG:...).",
                      "store"});
    parser.addOption({"flight-id", "The flight's id in the store (default: the flight's name).", "id"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    for (const char* name : {"flight", "out"})
        if (!requireOption(parser, name, exitCode)) return exitCode;

    PipelineOptions options;
    if (!readPipelineOptions(parser, options)) return kExitUsage;
    options.keepGoing = parser.isSet("keep-going");
    if (!parseSourceOptions(parser, options.sessionSourceOptions)) return kExitUsage;
    double mosaicCellM = 0;
    if (parser.isSet("mosaic-cell-m") &&
        (!parseNumberOption(parser, "mosaic-cell-m", mosaicCellM) || !(mosaicCellM > 0))) {
        printError("--mosaic-cell-m wants a positive number");
        return kExitUsage;
    }

    const PluginRegistry registry;
    if (!readPipelineClassifier(parser, registry, options)) return kExitUsage;
    const ThresholdInfo& thresholdInfo = registry.classifierThreshold(options.classify.classifierId);

    Flight flight = loadFlight(pathOption(parser, "flight"));
    // --dem names a file as the user typed it: against the working folder, not the flight's.
    if (parser.isSet("dem")) flight.dem = std::filesystem::absolute(pathOption(parser, "dem"));
    // Checked before the work: a bad id found after an hour's processing loses nothing but is a waste.
    const std::string flightId =
        parser.isSet("flight-id") ? parser.value("flight-id").toStdString() : flight.name;
    std::unique_ptr<MapStore> store;
    if (parser.isSet("publish")) {
        checkFlightId(flightId);
        store = openStoreForPublish(parser.value("publish").toStdString());
    }
    std::filesystem::path libraryPath = pathOption(parser, "library");
    if (libraryPath.empty()) {
        if (flight.library.empty()) {
            printError("the flight names no library: give --library");
            return kExitUsage;
        }
        libraryPath = flight.resolve(flight.library);
    }
    // Refused before any work: an output that is one of the run's inputs would destroy it.
    RunFiles files;
    addFlightInputs(files, flight);
    files.addInput(libraryPath, "--library");
    files.addOutput(pathOption(parser, "out"), "--out");
    if (parser.isSet("shapefile")) files.addShapefileOutput(pathOption(parser, "shapefile"), "--shapefile");
    for (const char* option : {"geojson", "kml", "ontology"})
        if (parser.isSet(option)) files.addOutput(pathOption(parser, option), std::string("--") + option);
    if (parser.isSet("mosaic")) files.addOutput(pathOption(parser, "mosaic"), "--mosaic", true);
    files.refuseOverlaps();
    const SpectralLibrary library = importLibrary(libraryPath);

    if (!flight.dem.empty())
        std::printf(
            "ground: DEM %s; heights above ground from altitudeM minus the terrain (the frames' "
            "heightAglM not used)\n",
            flight.resolve(flight.dem).c_str());
    const bool terminal = isatty(fileno(stderr));
    RunFeedback feedback;
    feedback.setFrameStartedCallback([terminal](const FrameStartedEvent& e) {
        const int index = static_cast<int>(e.index);
        const int total = e.total.value_or(index + 1);
        if (terminal) {
            constexpr int kBar = 30;
            const int filled = kBar * index / std::max(total, 1);
            std::fprintf(stderr, "\r[%.*s%*s] %d/%d frame %d ", filled, "##############################",
                         kBar - filled, "", index + 1, total, e.frameId);
        } else {
            std::fprintf(stderr, "frame %d/%d (id %d)\n", index + 1, total, e.frameId);
        }
        std::fflush(stderr);
    });
    ProcessResult result = processFlight(flight, library, registry, options, &feedback);
    if (terminal) std::fprintf(stderr, "\n");
    for (const FrameOutcome& f : result.frames)
        if (!f.ok) std::fprintf(stderr, "error: %s (skipped)\n", f.error.c_str());

    Stopwatch exportWatch;
    const SemanticMap& map = result.map;
    StagedOutputs outputs;  // all or nothing: an export that fails leaves every old output as it was
    writeMapGeoPackage(map, pathOption(parser, "out"));
    if (parser.isSet("shapefile")) writeMapShapefile(map, pathOption(parser, "shapefile"));
    if (parser.isSet("geojson")) writeMapGeoJson(map, pathOption(parser, "geojson"));
    if (parser.isSet("kml")) writeMapKml(map, pathOption(parser, "kml"));
    if (parser.isSet("ontology")) writeMapTurtle(map, pathOption(parser, "ontology"));
    if (parser.isSet("mosaic")) {
        if (mosaicCellM <= 0) {
            mosaicCellM = 1e9;
            for (const MapFootprint& fp : map.footprints()) mosaicCellM = std::min(mosaicCellM, fp.gsdM);
        }
        if (!map.footprints().empty()) writeClassMosaic(map, pathOption(parser, "mosaic"), mosaicCellM);
    }
    outputs.commit();
    const double exportMs = exportWatch.elapsedMs();

    const int ok = static_cast<int>(result.frames.size()) - result.failedFrames();
    std::printf("%d of %zu frames, %s threshold %g %s, map CRS EPSG:%d\n", ok, result.frames.size(),
                PluginRegistry::shortName(options.classify.classifierId).c_str(), result.thresholdUsed,
                thresholdInfo.unit.c_str(), map.zone().epsg());
    std::printf("cube values: %s\n", describeRadiometry(result.radiometry).c_str());
    std::printf("%zu features:\n", map.features().size());
    for (const auto& [classId, areaM2] : map.classAreasM2()) {
        const MapClass* c = map.findClass(classId);
        std::printf("  %-24s %10.1f m^2\n", c ? c->name.c_str() : "?", areaM2);
    }
    if (!flight.dem.empty()) {
        // The DEM's heights next to the flight's: metres apart everywhere hint at another vertical datum.
        double demLo = 1e300, demHi = -1e300, flightLo = 1e300, flightHi = -1e300;
        for (const FrameOutcome& f : result.frames) {
            const FlightFrame* frame = f.ok ? flight.findFrame(f.frameId) : nullptr;
            if (!frame) continue;
            demLo = std::min(demLo, f.heightAglM), demHi = std::max(demHi, f.heightAglM);
            flightLo = std::min(flightLo, frame->pose.heightAglM);
            flightHi = std::max(flightHi, frame->pose.heightAglM);
        }
        if (demLo <= demHi)
            std::printf(
                "heights above ground from the DEM: %.1f..%.1f m (the flight's heightAglM: %.1f..%.1f m)\n",
                demLo, demHi, flightLo, flightHi);
    }
    const int frames = static_cast<int>(result.frames.size());
    printStageTable(result.times, frames, frames);
    std::printf("%-22s %12.1f\n", "export", exportMs);
    std::printf("wrote %s\n", pathOption(parser, "out").c_str());
    if (parser.isSet("publish")) {
        FlightRecord record = recordForMap(map, flightId, flight.name);
        record.libraryName = library.name.empty() ? libraryPath.filename().string() : library.name;
        record.librarySha256 = sha256OfFile(libraryPath);
        record.classifier = options.classify.classifierId;
        record.threshold = result.thresholdUsed;
        publishAndReport(*store, record, map);
    }
    return result.failedFrames() > 0 ? kExitFailure : kExitOk;
}

}  // namespace spectramap::cli
