// spectramap-cli live --source replay|cuvis (--flight REC | --session FILE [--simulate] | --camera ...)
//                     [--source-option KEY=VALUE ...] [--session-option KEY=VALUE ...] [--dem FILE]
//                     [--rate HZ | --fast] [--loop] [--max-frames N]
//                     [--queue N] [--pose ...] [--fov-deg D] [--depth 8|16] --library LIB.json
//                     [--classifier ID | --measure M] [--threshold T] [--min-area-m2 A]
//                     [--approx ...] [--tolerance-px T] [--heading-north true|grid] [--threads N]
//                     --out MAP.gpkg [--json]
// Real-time mapping: every frame is mapped as it arrives; frames the pipeline cannot keep up with are
// dropped oldest first and counted. Ctrl-C, kill (SIGTERM), a hang-up and a closed terminal or pipe stop the
// run and still write the complete map.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <csignal>
#include <cstdio>

#include "clicommand.h"
#include "cliparser.h"
#include "export/mapexport.h"
#include "pipeline/liverunner.h"
#include "pipeline/liveterrain.h"
#include "pipeline/pluginsessionframes.h"
#include "pipelineoptions.h"
#include "plugin/pluginregistry.h"
#include "runfiles.h"
#include "source/flightframecube.h"
#include "source/recording.h"
#include "spectral/import/libraryimport.h"
#include "stagetable.h"
#include "util/atomicfile.h"
#include "util/stagingregistry.h"

namespace spectramap::cli {

namespace {

std::atomic<LiveRunner*> activeRunner{nullptr};

extern "C" void stopOnSignal(int) {
    // Only an atomic flag is set here, which is async-signal-safe.
    if (LiveRunner* runner = activeRunner.load()) runner->stop();
}

// While alive, every signal that would end the run (Ctrl-C, kill, hang-up, a write to a closed terminal or
// pipe) stops it instead, so the map of every processed frame is still written; a second one during the
// write does not lose it either. Signals ignored from the start (nohup) stay ignored.
class StopOnRunEndingSignals {
  public:
    StopOnRunEndingSignals() {
        for (std::size_t i = 0; i < std::size(kRunEndingSignals); ++i) {
            struct sigaction action {};
            action.sa_handler = stopOnSignal;
            sigemptyset(&action.sa_mask);
            sigaction(kRunEndingSignals[i], nullptr, &previous_[i]);
            if (previous_[i].sa_handler != SIG_IGN) sigaction(kRunEndingSignals[i], &action, nullptr);
        }
    }
    ~StopOnRunEndingSignals() {
        activeRunner.store(nullptr);
        for (std::size_t i = 0; i < std::size(kRunEndingSignals); ++i)
            sigaction(kRunEndingSignals[i], &previous_[i], nullptr);
    }
    StopOnRunEndingSignals(const StopOnRunEndingSignals&) = delete;
    StopOnRunEndingSignals& operator=(const StopOnRunEndingSignals&) = delete;

  private:
    struct sigaction previous_[std::size(kRunEndingSignals)]{};
};

bool parsePose(const QString& text, FramePose& pose) {
    const QStringList parts = text.split(',');
    if (parts.size() != 4) return false;
    double values[4];
    for (int i = 0; i < 4; ++i) {
        bool ok = false;
        values[i] = parts[i].trimmed().toDouble(&ok);
        if (!ok) return false;
    }
    pose.latitudeDeg = values[0];
    pose.longitudeDeg = values[1];
    pose.heightAglM = values[2];
    pose.headingDeg = values[3];
    pose.altitudeM = values[2];
    return true;
}

QJsonObject statsJson(const LiveStats& s) {
    QJsonObject json;
    json["received"] = static_cast<qint64>(s.received);
    json["processed"] = static_cast<qint64>(s.processed);
    json["dropped"] = static_cast<qint64>(s.dropped);
    json["failed"] = static_cast<qint64>(s.failed);
    json["lost_at_source"] = static_cast<qint64>(s.lostAtSource);
    json["latency_ms_median"] = s.latencyMsMedian;
    json["latency_ms_p95"] = s.latencyMsP95;
    json["rate_hz"] = s.rateHz;
    json["elapsed_ms"] = s.elapsedMs;
    return json;
}

}  // namespace

int runLive(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Map frames as they arrive from a camera source (a replayed recording, a Cuvis session or camera): "
        "classify, vectorize, georeference and stitch each into the growing map. A bounded queue sits "
        "between the source and the pipeline; when processing falls behind, the oldest waiting frames are "
        "dropped and counted. Ctrl-C stops and writes the map of every processed frame.");
    parser.addOption(
        {"source", "Source plugin: replay, cuvis or a full id (sources.replay).", "name", "replay"});
    parser.addOption(
        {"flight", "Recording to replay: a flight, a folder of cubes with telemetry.csv, a cube.", "path"});
    parser.addOption(
        {"session", "A Cuvis session file (.cu3s) to read, or to simulate a camera from.", "file"});
    parser.addOption({"simulate", "With --session: run the SDK's camera simulation fed from the session."});
    parser.addOption(
        {"camera",
         "A live camera (Cuvis: --source-option settings-dir=DIR --source-option factory-dir=DIR)."});
    addSourceOption(parser);
    parser.addOption({"session-option",
                      "A setting of the camera plugin that reads a replayed flight's session frames (frames "
                      "that are measurements of a Cuvis .cu3s), KEY=VALUE (repeatable; Cuvis: settings-dir).",
                      "key=value"});
    parser.addOption({"dem",
                      "The terrain (DEM/DSM, any GDAL raster in any CRS): frames are georeferenced on it and "
                      "their height above ground is their altitude minus the terrain. Default: a replayed "
                      "flight's own \"dem\"; without either, flat ground.",
                      "file"});
    parser.addOption({"depth", "Sample depth for 12-bit camera data: 8 or 16.", "bits", "8"});
    parser.addOption({"rate", "Replay at this rate instead of the recorded times.", "hz"});
    parser.addOption({"fast", "Replay as fast as possible."});
    parser.addOption(
        {"loop", "Start the replay again after its last frame (stop with --max-frames or Ctrl-C)."});
    parser.addOption({"max-frames", "Stop after receiving this many frames.", "n", "0"});
    parser.addOption({"queue", "Frames that may wait between source and pipeline.", "n", "2"});
    parser.addOption({"pose", "Pose of a single cube: LAT,LON,HEIGHT_AGL_M,HEADING_DEG.", "pose"});
    parser.addOption({"fov-deg", "Field of view where the recording has none (degrees).", "deg"});
    parser.addOption({"library", "Spectral library (default: the replayed flight's library).", "file"});
    addPipelineOptions(parser);
    parser.addOption({"out", "The GeoPackage to write when the run ends.", "file"});
    parser.addOption({"json", "Print the run report as JSON."});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    if (!requireOption(parser, "out", exitCode)) return exitCode;

    // What to open.
    SourceRequest request;
    const int targets =
        int(parser.isSet("flight")) + int(parser.isSet("session")) + int(parser.isSet("camera"));
    if (targets != 1) {
        printError("give exactly one of --flight, --session or --camera");
        return kExitUsage;
    }
    if (parser.isSet("camera")) {
        request.target = SourceRequest::Target::Camera;
    } else {
        request.path =
            pathArgument(parser.isSet("flight") ? parser.value("flight") : parser.value("session"));
        request.target = parser.isSet("simulate") ? SourceRequest::Target::SimulatedCamera
                                                  : SourceRequest::Target::Recording;
    }
    if (parser.isSet("rate") && parser.isSet("fast")) {
        printError("--rate and --fast exclude each other");
        return kExitUsage;
    }
    if (parser.isSet("rate")) {
        if (!parseNumberOption(parser, "rate", request.rateHz) || !(request.rateHz > 0)) {
            printError("--rate wants a positive number of Hz");
            return kExitUsage;
        }
        request.timing = ReplayTiming::FixedRate;
    } else if (parser.isSet("fast")) {
        request.timing = ReplayTiming::AsFastAsPossible;
    }
    request.loop = parser.isSet("loop");
    if (parser.isSet("pose")) {
        FramePose pose;
        if (!parsePose(parser.value("pose"), pose)) {
            printError("--pose wants LAT,LON,HEIGHT_AGL_M,HEADING_DEG (four numbers)");
            return kExitUsage;
        }
        request.pose = pose;
    }
    if (parser.isSet("fov-deg")) {
        double fov = 0;
        if (!parseNumberOption(parser, "fov-deg", fov) || !(fov > 0 && fov < 180)) {
            printError("--fov-deg wants a number between 0 and 180");
            return kExitUsage;
        }
        request.fovDeg = fov;
    }
    const QString depth = parser.value("depth");
    if (depth != "8" && depth != "16") {
        printError("--depth is 8 or 16");
        return kExitUsage;
    }
    request.depth = depth == "16" ? CubeDepth::Bits16 : CubeDepth::Bits8;
    if (!parseSourceOptions(parser, request.options)) return kExitUsage;
    SourceOptions sessionOptions;
    if (!parseSourceOptions(parser, sessionOptions, "session-option")) return kExitUsage;

    // How to process.
    LiveOptions options;
    PipelineOptions& pipeline = options.pipeline;
    if (!readPipelineOptions(parser, pipeline)) return kExitUsage;
    bool ok = false;
    options.maxFrames = parser.value("max-frames").toLongLong(&ok);
    if (!ok || options.maxFrames < 0) {
        printError("--max-frames wants a whole number >= 0");
        return kExitUsage;
    }
    const int queue = parser.value("queue").toInt(&ok);
    if (!ok || queue < 1) {
        printError("--queue wants a whole number >= 1");
        return kExitUsage;
    }
    options.queueCapacity = static_cast<std::size_t>(queue);

    const PluginRegistry registry;
    if (!readPipelineClassifier(parser, registry, pipeline)) return kExitUsage;

    QString sourceId = parser.value("source");
    if (!sourceId.contains('.')) sourceId = "sources." + sourceId;
    // A replayed recording, read here too for what it names (library, DEM) and where it starts (the map's
    // zone when there is a terrain).
    const std::optional<Flight> recording = replayedRecording(sourceId.toStdString(), request);
    const bool flightFile = recording && detectRecording(request.path) == RecordingKind::FlightFile;
    std::filesystem::path libraryPath = pathOption(parser, "library");
    if (libraryPath.empty()) {
        // A replayed flight may name its library; nothing else does.
        if (flightFile && !recording->library.empty()) libraryPath = recording->resolve(recording->library);
        if (libraryPath.empty()) {
            printError("give --library (only a replayed flight file can name its own)");
            return kExitUsage;
        }
    }
    const std::filesystem::path demPath =
        liveDemPath(pathOption(parser, "dem"), recording ? &*recording : nullptr);
    setLiveTerrain(options, demPath, recording ? &*recording : nullptr);
    if (recording && hasSessionFrames(*recording))
        request.sessionFrames = std::make_shared<PluginSessionFrames>(registry, sessionOptions);
    else if (!sessionOptions.empty()) {
        printError("--session-option is for a replayed flight whose frames are in a camera session");
        return kExitUsage;
    }

    RunFiles files;
    if (!request.path.empty()) addRecordingInputs(files, request.path);
    files.addInput(libraryPath, "--library");
    if (!demPath.empty()) files.addInput(demPath, "--dem");
    // The source's file settings (Cuvis: the dark and white references) are inputs too: never an output.
    if (registry.isLoaded(sourceId.toStdString()))
        for (const SourceOptionInfo& declared : registry.loadedRecord(sourceId.toStdString()).sourceOptions) {
            const auto given = request.options.find(declared.key);
            if (isFileSystemOption(declared) && given != request.options.end())
                files.addInput(given->second, "--source-option " + declared.key);
        }
    files.addOutput(pathOption(parser, "out"), "--out");
    files.refuseOverlaps();
    const SpectralLibrary library = importLibrary(libraryPath);
    std::unique_ptr<FrameSource> source = registry.openSource(sourceId.toStdString(), request);

    const bool json = parser.isSet("json");
    RunFeedback feedback;
    feedback.setFrameDoneCallback([json](const FrameDoneEvent& e) {
        if (json) return;
        if (e.outcome.ok)
            std::fprintf(stderr, "frame %d: %d polygons, %.0f ms, %zu waiting, %lld dropped\n",
                         e.outcome.frameId, e.outcome.polygons, e.latencyMs, e.queued,
                         static_cast<long long>(e.stats.dropped));
        else
            std::fprintf(stderr, "error: %s (skipped)\n", e.outcome.error.c_str());
    });
    LiveRunner runner(*source, library, registry, options, &feedback);
    activeRunner.store(&runner);
    const StopOnRunEndingSignals stopOnSignals;  // until the map is written and the report printed
    LiveResult result = runner.run();

    if (json)  // the text report named them as they happened
        for (const std::string& error : result.errors) std::fprintf(stderr, "error: %s\n", error.c_str());
    if (!result.map) {
        printError("no frame was processed (" + std::to_string(result.stats.received) +
                   " received): there is no map to write");
        return kExitFailure;
    }
    const std::string out = pathOption(parser, "out");
    StagedOutputs outputs;
    writeMapGeoPackage(*result.map, out);
    outputs.commit();

    const LiveStats& s = result.stats;
    if (json) {
        QJsonObject report = statsJson(s);
        QJsonArray errors;  // each failed frame by id, file and reason, for a program reading the report
        for (const std::string& error : result.errors) errors.append(QString::fromStdString(error));
        report["errors"] = errors;
        report["source"] = QString::fromStdString(result.sourceDescription);
        report["features"] = static_cast<qint64>(result.map->features().size());
        report["threshold"] = result.thresholdUsed;
        report["cube_values"] = QString::fromStdString(describeRadiometry(result.radiometry));
        report["dem"] = options.terrain ? QJsonValue(QString::fromStdString(demPath.string())) : QJsonValue();
        report["queue_capacity"] = static_cast<qint64>(options.queueCapacity);
        report["out"] = QString::fromStdString(out);
        report["stage_ms_mean"] =
            stageMeansJson(result.times, static_cast<int>(s.received), static_cast<int>(s.processed));
        std::printf("%s", QJsonDocument(report).toJson(QJsonDocument::Indented).constData());
    } else {
        std::printf("%s\n", result.sourceDescription.c_str());
        std::printf("cube values: %s\n", describeRadiometry(result.radiometry).c_str());
        std::printf("terrain: %s\n", options.terrain ? options.terrain->description().c_str()
                                                     : "flat ground at each frame's height above ground");
        std::printf("received %lld, processed %lld, dropped %lld, failed %lld, lost at source %lld\n",
                    static_cast<long long>(s.received), static_cast<long long>(s.processed),
                    static_cast<long long>(s.dropped), static_cast<long long>(s.failed),
                    static_cast<long long>(s.lostAtSource));
        std::printf("latency median %.1f ms, p95 %.1f ms; sustained %.2f Hz over %.1f s\n", s.latencyMsMedian,
                    s.latencyMsP95, s.rateHz, s.elapsedMs / 1000.0);
        std::printf("%zu features, map CRS EPSG:%d\n", result.map->features().size(),
                    result.map->zone().epsg());
        printStageTable(result.times, static_cast<int>(s.received), static_cast<int>(s.processed));
        std::printf("wrote %s\n", out.c_str());
    }
    return s.failed > 0 ? kExitFailure : kExitOk;
}

}  // namespace spectramap::cli
