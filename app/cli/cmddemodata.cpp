// spectramap-cli demo-data --out DIR [--frames N] [--size WxH] [--bands B] [--seed S] [--texture] [--raw]
//                           [--write-reflectance] [--terrain]
#include <QElapsedTimer>

#include <algorithm>
#include <cstdio>
#include <string>

#include "clicommand.h"
#include "cliparser.h"
#include "demo/demoflight.h"

namespace spectramap::cli {

namespace {

// What a raw flight holds besides the frames: the light over it and the calibration inputs.
void printRawSummary(const DemoFlightResult& result) {
    double shortestMs = 1e300, longestMs = 0;
    std::string cloudy;
    for (const DemoFramePlan& f : result.frames) {
        shortestMs = std::min(shortestMs, f.integrationMs);
        longestMs = std::max(longestMs, f.integrationMs);
        if (f.cloudTransmittance < 1) cloudy += (cloudy.empty() ? "" : ", ") + std::to_string(f.id);
    }
    std::printf(
        "raw counts: integration %.1f-%.1f ms, cloud over frames %s; dark cube %s, panels %s; "
        "%zu samples saturated\n",
        shortestMs, longestMs, cloudy.empty() ? "none" : cloudy.c_str(),
        result.darkFile.filename().string().c_str(), result.panelsFile.filename().string().c_str(),
        result.saturatedSamples);
}

}  // namespace

int runDemoData(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Write the synthetic demo flight: ENVI frames of a nadir 164-band camera over a scene of crops, "
        "grass, soil, "
        "concrete, a pond, a wood pile and a tarp, a flight file with telemetry, the ground-truth class "
        "raster in "
        "map coordinates and a library of one picked pixel per material.");
    parser.addOption({"out", "Folder to write the flight into (created if needed).", "dir"});
    parser.addOption({"frames", "Number of frames (default 6: two lines of three).", "n", "6"});
    parser.addOption({"size", "Frame size in pixels (default 200x200; the camera's full frame is 1886x1886).",
                      "WxH", "200x200"});
    parser.addOption({"bands", "Number of bands over 350-1000 nm (default 164).", "b", "164"});
    parser.addOption({"seed", "Random seed; the same seed writes the same files.", "s", "1"});
    parser.addOption({"height-agl", "Flying height above ground in metres (default 40).", "m", "40"});
    parser.addOption({"fov-deg", "Camera field of view in degrees (default 35).", "deg", "35"});
    parser.addOption(
        {"texture",
         "Textured ground instead of the smooth demo fields: grass blades, leaf litter, gravel, crop "
         "rows and a folded tarp at the camera's centimetre scale (use the full --size "
         "1886x1886), the speckled classifier output real frames give."});
    parser.addOption(
        {"raw",
         "Raw camera counts instead: a cloud over the middle third of the flight, the auto exposure's "
         "integration times in the flight file, the sensor's response and dark signal, white and grey "
         "reference panels that every frame sees, the first frame's first (panels.json, "
         "grey_panel.csv), a lens-cap dark cube "
         "(dark.img) and a library of the materials' reflectance spectra. Calibrate it with "
         "`spectramap-cli calibrate`."});
    parser.addOption(
        {"terrain",
         "Fly over a hill (4 m) and a 3 m bank instead of flat ground, at a constant altitude, and write "
         "what "
         "a field team brings home: frames/telemetry.csv with only the camera's time (2.5 s behind GPS) "
         "and GPS, the drone's PX4 log (log.ulg) and the terrain (dem.tif). Import it with "
         "`spectramap-cli flight import --frames OUT/frames --log OUT/log.ulg --dem OUT/dem.tif`."});
    parser.addOption({"write-reflectance",
                      "Also write each frame's true reflectance as float32 ENVI cubes in reflectance/."});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    if (!requireOption(parser, "out", exitCode)) return exitCode;

    DemoFlightOptions options;
    bool ok = true, okAll = true;
    options.frames = parser.value("frames").toInt(&ok);
    okAll &= ok;
    options.bands = parser.value("bands").toInt(&ok);
    okAll &= ok;
    options.seed = parser.value("seed").toULongLong(&ok);
    okAll &= ok;
    options.heightAglM = parser.value("height-agl").toDouble(&ok);
    okAll &= ok;
    options.fovDeg = parser.value("fov-deg").toDouble(&ok);
    okAll &= ok;
    if (!okAll) {
        printError("--frames, --bands, --seed, --height-agl and --fov-deg take numbers");
        return kExitUsage;
    }
    options.textured = parser.isSet("texture");
    options.raw = parser.isSet("raw");
    options.writeReflectance = parser.isSet("write-reflectance");
    options.terrain = parser.isSet("terrain");
    if (!parseSize(parser.value("size"), options.widthPx, options.heightPx)) {
        printError("--size wants WIDTHxHEIGHT with positive numbers, such as 200x200");
        return kExitUsage;
    }
    try {
        validateDemoFlightOptions(options);
    } catch (const std::exception& e) {
        printError(e.what());
        return kExitUsage;
    }
    QElapsedTimer timer;
    timer.start();
    const DemoFlightResult result = generateDemoFlight(options, pathOption(parser, "out"));
    std::printf(
        "wrote %s: %zu frames of %d x %d px x %d bands, truth %s, library %s (%zu classes) in %.1f s\n",
        result.flightFile.string().c_str(), result.flight.frames.size(), options.widthPx, options.heightPx,
        options.bands, result.truthFile.filename().string().c_str(),
        result.libraryFile.filename().string().c_str(), result.library.size(), timer.elapsed() / 1000.0);
    if (options.raw) printRawSummary(result);
    if (options.terrain)
        std::printf("field record: camera record %s (camera clock %.3f s behind GPS), drone log %s, DEM %s\n",
                    result.cameraRecordFile.string().c_str(), options.cameraLagS,
                    result.logFile.string().c_str(), result.demFile.string().c_str());
    return kExitOk;
}

}  // namespace spectramap::cli
