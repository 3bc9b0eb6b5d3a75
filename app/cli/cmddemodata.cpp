// spectramap-cli demo-data --out DIR [--frames N] [--size WxH] [--bands B] [--seed S]
#include <QElapsedTimer>

#include <cstdio>

#include "clicommand.h"
#include "cliparser.h"
#include "demo/demoflight.h"

namespace spectramap::cli {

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
    return kExitOk;
}

}  // namespace spectramap::cli
