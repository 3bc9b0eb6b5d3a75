// spectramap-cli flight import --frames DIR|SESSION --log LOG [...] [--out flight.json]
#include <cmath>
#include <cstdio>

#include "clicommand.h"
#include "cliparser.h"
#include "pipeline/sessionimport.h"
#include "plugin/pluginregistry.h"
#include "util/error.h"

namespace spectramap::cli {

namespace {

// "YAW,PITCH,ROLL" in degrees.
bool parseBoresight(const QString& text, CameraMounting& mounting) {
    const QStringList parts = text.split(',');
    if (parts.size() != 3) return false;
    double values[3];
    for (int i = 0; i < 3; ++i) {
        bool ok = false;
        values[i] = parts[i].trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(values[i])) return false;
    }
    mounting.boresightYawDeg = values[0];
    mounting.boresightPitchDeg = values[1];
    mounting.boresightRollDeg = values[2];
    return true;
}

void printImport(const FlightImport& import, const std::filesystem::path& out) {
    std::printf("Log:          %s\n", import.logFormat.c_str());
    std::printf("Clock:        %s\n", describeTimeOffset(import.timeOffset).c_str());
    std::printf("Track:        %s\n", describeTrack(import).c_str());
    std::printf("Frames:       %s\n", describeFramePoses(import.poses).c_str());
    std::printf("Ground:       %s\n", import.flight.dem.empty()
                                          ? "flat at the take-off elevation (no --dem)"
                                          : ("the DEM " + import.flight.dem.string() +
                                             ": heights above ground from altitude minus the terrain")
                                                .c_str());
    for (const std::string& note : import.poses.notes) std::printf("Note:         %s\n", note.c_str());
    for (const std::string& warning : import.warnings) std::printf("Warning:      %s\n", warning.c_str());
    std::printf("Wrote %s\n", out.string().c_str());
}

int import(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Pose a folder of frames or a camera's session file from a drone's flight log: the folder's "
        "telemetry.csv, or the session's own record (Cuvis .cu3s, read through sources.cuvis), gives each "
        "frame's camera time (and the camera's GPS fixes, if any); the log (PX4 ULog, ArduPilot DataFlash, "
        "CSV "
        "flight "
        "record) gives position and attitude. Writes a flight file (schema version 2) over flat ground at "
        "the "
        "take-off elevation.");
    parser.addOption({"frames",
                      "Folder with the cubes and telemetry.csv (cube, time_utc[, latitude_deg, "
                      "longitude_deg, altitude_m, fov_deg, id]), or a Cuvis session file (.cu3s): the "
                      "flight's frames then name the session's measurements (no cube is extracted).",
                      "dir|session"});
    addSourceOption(parser);  // a session's plugin settings (Cuvis: settings-dir)
    parser.addOption({"log", "The drone's flight log.", "log"});
    parser.addOption({"log-columns",
                      "For a CSV log that is not a DJI flight record: which column holds what, as "
                      "time=...,lat=...,lon=...[,alt=...,yaw=...,height=...,gimbal_yaw=...,gimbal_pitch=...,"
                      "gimbal_roll=...].",
                      "mapping"});
    parser.addOption({"time-offset-s",
                      "The camera clock's offset to GPS time in seconds (camera + offset = GPS); default: "
                      "estimated from the camera's GPS fixes.",
                      "seconds"});
    parser.addOption(
        {"time-offset-search-s", "Offsets tried when estimating: +- this (default 30).", "seconds", "30"});
    parser.addOption({"max-gap-s", "A frame in a gap of the log longer than this is left out (default 1).",
                      "seconds", "1"});
    parser.addOption({"strict", "A frame the log does not cover is an error, not left out."});
    parser.addOption({"boresight",
                      "The camera's mounting angles relative to the drone or gimbal, in degrees "
                      "(default 0,0,0).",
                      "yaw,pitch,roll"});
    parser.addOption({"no-gimbal", "Ignore the log's gimbal angles (a camera fixed to the drone's frame)."});
    parser.addOption(
        {"camera-fov-deg", "Field of view across the image width, for rows without fov_deg.", "degrees"});
    parser.addOption(
        {"dem",
         "The terrain (DEM/DSM, any GDAL raster in any CRS): heights above ground from the log's "
         "altitude minus the terrain under the camera, and the flight georeferences on it "
         "(default: flat ground at the take-off elevation).",
         "file"});
    parser.addOption(
        {"out", "The flight file to write (default DIR/flight.json, or flight.json beside the session).",
         "file"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    if (!requireOption(parser, "frames", exitCode) || !requireOption(parser, "log", exitCode))
        return exitCode;
    if (!parser.positionalArguments().isEmpty()) {
        printError("flight import takes no positional arguments (try --help)");
        return kExitUsage;
    }
    if (parser.isSet("time-offset-s") && parser.isSet("time-offset-search-s")) {
        printError("give either --time-offset-s or --time-offset-search-s, not both");
        return kExitUsage;
    }
    FlightImportOptions options;
    if (parser.isSet("time-offset-s")) {
        double offsetS = 0;
        if (!parseNumberOption(parser, "time-offset-s", offsetS)) return kExitUsage;
        options.timeOffsetS = offsetS;
    }
    if (!parseNumberOption(parser, "time-offset-search-s", options.timeOffsetSearchS) ||
        !parseNumberOption(parser, "max-gap-s", options.maxGapS))
        return kExitUsage;
    if (!(options.timeOffsetSearchS > 0) || !(options.maxGapS > 0)) {
        printError("--time-offset-search-s and --max-gap-s must be > 0 seconds");
        return kExitUsage;
    }
    if (parser.isSet("camera-fov-deg")) {
        double fovDeg = 0;
        if (!parseNumberOption(parser, "camera-fov-deg", fovDeg)) return kExitUsage;
        if (!(fovDeg > 0 && fovDeg < 180)) {
            printError("--camera-fov-deg must be between 0 and 180 degrees (exclusive)");
            return kExitUsage;
        }
        options.fovDeg = fovDeg;
    }
    if (parser.isSet("boresight") && !parseBoresight(parser.value("boresight"), options.mounting)) {
        printError("--boresight wants three numbers in degrees: yaw,pitch,roll");
        return kExitUsage;
    }
    options.mounting.useGimbal = !parser.isSet("no-gimbal");
    options.strict = parser.isSet("strict");
    if (parser.isSet("log-columns")) {
        try {
            options.log.columns = parseLogColumns(parser.value("log-columns").toStdString());
        } catch (const Error& e) {
            printError(std::string("--log-columns: ") + e.what());
            return kExitUsage;
        }
    }
    SourceOptions sourceOptions;
    if (!parseSourceOptions(parser, sourceOptions)) return kExitUsage;
    const std::filesystem::path frames = pathOption(parser, "frames");
    const FramesInputKind kind = framesInputKind(frames);
    if (kind == FramesInputKind::NotFrames) {
        printError(frames.string() + ": " + notFramesProblem());
        return kExitUsage;
    }
    options.flightFile =
        parser.isSet("out") ? pathOption(parser, "out") : framesFolder(frames) / kFlightFileName;
    if (parser.isSet("dem")) options.demPath = pathOption(parser, "dem");
    // Only a session is read through a plugin: a folder's import loads none.
    const PluginRegistry registry = kind == FramesInputKind::Session
                                        ? PluginRegistry()
                                        : PluginRegistry(std::vector<std::filesystem::path>{});
    const FlightImport import =
        importFramesFlight(registry, frames, sourceOptions, pathOption(parser, "log"), options);
    saveFlight(import.flight, options.flightFile);
    printImport(import, options.flightFile);
    return kExitOk;
}

}  // namespace

int runFlight(const QStringList& arguments) {
    const QString action = arguments.size() > 1 ? arguments[1] : QString();
    if (action == "import") {
        QStringList rest = arguments;
        rest.removeAt(1);
        rest[0] += " import";
        return import(rest);
    }
    printError("flight wants an action: import (try flight import --help)");
    return kExitUsage;
}

}  // namespace spectramap::cli
