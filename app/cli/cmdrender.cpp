// spectramap-cli render --cube FILE --out RGB.png [--rgb-nm R,G,B | --rgb-bands R,G,B]
#include <cstdio>

#include "clicommand.h"
#include "cliparser.h"
#include "cube/cubereader.h"
#include "cube/falsergb.h"
#include "cube/rgbimagewriter.h"
#include "util/outputguard.h"

namespace spectramap::cli {

namespace {
bool parseTriple(const QString& text, std::array<double, 3>& out) {
    const QStringList parts = text.split(',');
    if (parts.size() != 3) return false;
    for (int i = 0; i < 3; ++i) {
        bool ok = false;
        out[i] = parts[i].trimmed().toDouble(&ok);
        if (!ok) return false;
    }
    return true;
}
}  // namespace

int runRender(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Render a cube as a false-RGB image (bands nearest 640/550/460 nm, 2-98 % stretch).");
    parser.addOption({"cube", "The cube to render.", "file"});
    parser.addOption({"out", "The image to write (.png, .jpg, .tif).", "file"});
    parser.addOption({"rgb-nm", "Wavelengths for red, green, blue in nm.", "r,g,b"});
    parser.addOption({"rgb-bands", "Band indices (0-based) for red, green, blue.", "r,g,b"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    if (!requireOption(parser, "cube", exitCode) || !requireOption(parser, "out", exitCode)) return exitCode;
    FalseRgbOptions options;
    if (parser.isSet("rgb-nm") && !parseTriple(parser.value("rgb-nm"), options.wavelengthsNm)) {
        printError("--rgb-nm wants three wavelengths such as 640,550,460");
        return kExitUsage;
    }
    if (parser.isSet("rgb-bands")) {
        std::array<double, 3> bands{};
        if (!parseTriple(parser.value("rgb-bands"), bands)) {
            printError("--rgb-bands wants three band indices such as 60,40,20");
            return kExitUsage;
        }
        options.bandIndices = std::array<int, 3>{int(bands[0]), int(bands[1]), int(bands[2])};
    }
    RunFiles files;
    files.addInput(pathOption(parser, "cube"), "--cube");
    files.addOutput(pathOption(parser, "out"), "--out", true);
    files.refuseOverlaps();
    const Cube cube = readCube(pathOption(parser, "cube"));
    const RgbImage image = renderFalseRgb(cube, options);
    writeRgbImage(image, pathOption(parser, "out"));
    std::printf("wrote %s (bands %d, %d, %d)\n", pathOption(parser, "out").c_str(), image.bands[0],
                image.bands[1], image.bands[2]);
    return kExitOk;
}

}  // namespace spectramap::cli
