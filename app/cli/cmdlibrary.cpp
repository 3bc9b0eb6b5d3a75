// spectramap-cli library <action>: build and convert spectral libraries.
//   library pick --cube FILE --pixel X,Y --name NAME [--label PATH] [--colour #RRGGBB] --library LIB.json
//   library from-labels --cube FILE --labels GT --out LIB.json
//   library import FILE... --out LIB.json [--label PATH]
//   library export --library LIB.json --out LIB.sli [--cube FILE]
//   library list LIB
#include <cstdio>
#include <filesystem>

#include "clicommand.h"
#include "cliparser.h"
#include "cube/cubereader.h"
#include "cube/labelraster.h"
#include "spectral/export/envispeclibwriter.h"
#include "spectral/import/libraryimport.h"
#include "spectral/labelmeans.h"
#include "spectral/libraryjson.h"
#include "spectral/cubespectrum.h"
#include "spectral/pixelpick.h"
#include "util/error.h"
#include "util/outputguard.h"

namespace spectramap::cli {

namespace {

int pick(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Add a class from one pixel of a cube (the paper's workflow); creates the "
        "library if it does not exist, adds a spectrum if the class does.");
    parser.addOption({"cube", "The cube to pick from.", "file"});
    parser.addOption({"pixel", "Pixel column,row (0-based, from the top left).", "x,y"});
    parser.addOption({"name", "Class name.", "name"});
    parser.addOption({"label", "instanceLabel path, such as landscape/water/pond.", "path"});
    parser.addOption({"colour", "Class colour #RRGGBB (default: a palette colour).", "hex"});
    parser.addOption({"library", "Library JSON to update or create.", "file"});
    parser.addOption({"window", "Average the odd N x N pixels around the pixel (default 1: the pixel itself); "
                                "on calibrated frames 3 keeps the weak bands' noise out of the class.",
                      "n", "1"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    for (const char* required : {"cube", "pixel", "name", "library"})
        if (!requireOption(parser, required, exitCode)) return exitCode;
    const QStringList xy = parser.value("pixel").split(',');
    bool okX = false, okY = false;
    const int x = xy.size() == 2 ? xy[0].trimmed().toInt(&okX) : 0;
    const int y = xy.size() == 2 ? xy[1].trimmed().toInt(&okY) : 0;
    if (!okX || !okY) {
        printError("--pixel wants X,Y such as 120,45");
        return kExitUsage;
    }
    std::optional<Rgb8> colour;
    if (parser.isSet("colour") && !(colour = rgbFromHex(parser.value("colour").toStdString()))) {
        printError("--colour wants #RRGGBB");
        return kExitUsage;
    }
    const std::string cubePath = pathOption(parser, "cube");
    // The library is updated in place (that is what pick does); it must not be the cube.
    RunFiles files;
    files.addInput(cubePath, "--cube");
    bool windowOk = false;
    const int windowPx = parser.value("window").toInt(&windowOk);
    if (!windowOk || windowPx < 1 || windowPx % 2 == 0) {
        printError("--window wants an odd number of pixels (1, 3, 5, ...)");
        return kExitUsage;
    }
    files.addOutput(pathOption(parser, "library"), "--library");
    files.refuseOverlaps();
    const Cube cube = readCube(cubePath);
    if (x < 0 || y < 0 || x >= cube.width() || y >= cube.height())
        throw Error("pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                    std::to_string(cube.width()) + " x " + std::to_string(cube.height()) + " cube " +
                    cubePath);
    const std::filesystem::path libraryPath = pathOption(parser, "library");
    SpectralLibrary library;
    if (std::filesystem::exists(libraryPath)) library = loadLibraryJson(libraryPath);
    const PixelPick pick = pickSpectrum(cube, x, y, windowPx);
    ReferenceSpectrum spectrum = spectrumOfKeptBands(cube, pick.mask, pick.values);
    spectrum.provenance.kind = Provenance::Kind::PickedPixel;
    spectrum.provenance.file = cubePath;
    spectrum.provenance.x = x;
    spectrum.provenance.y = y;
    const std::string name = parser.value("name").toStdString();
    const bool existed = library.findByName(name) != nullptr;
    SpectralClass& cls = library.addSpectrum(name, std::move(spectrum), parser.value("label").toStdString());
    if (colour) cls.colour = *colour;
    if (parser.isSet("label")) cls.instanceLabel = parser.value("label").toStdString();
    saveLibraryJson(library, libraryPath);
    std::printf("%s class \"%s\" (id %d, %s) from pixel %d,%d of %s: %s now has %zu classes\n",
                existed ? "added a spectrum to" : "created", cls.name.c_str(), cls.id,
                toHex(cls.colour).c_str(), x, y, cubePath.c_str(), libraryPath.string().c_str(),
                library.size());
    return kExitOk;
}

int fromLabels(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription("Class-mean references from a labelled raster (label 0 is skipped).");
    parser.addOption({"cube", "The cube.", "file"});
    parser.addOption(
        {"labels", "Label raster of the same size (GeoTIFF, ENVI classification, ...).", "file"});
    parser.addOption({"out", "Library JSON to write.", "file"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    for (const char* required : {"cube", "labels", "out"})
        if (!requireOption(parser, required, exitCode)) return exitCode;
    const std::string cubePath = pathOption(parser, "cube");
    RunFiles files;
    files.addInput(cubePath, "--cube");
    files.addInput(pathOption(parser, "labels"), "--labels");
    files.addOutput(pathOption(parser, "out"), "--out");
    files.refuseOverlaps();
    const Cube cube = readCube(cubePath);
    const LabelRaster labels = readLabelRaster(pathOption(parser, "labels"));
    const SpectralLibrary library = libraryFromLabels(cube, labels, cubePath);
    saveLibraryJson(library, pathOption(parser, "out"));
    std::printf("wrote %s: %zu classes\n", pathOption(parser, "out").c_str(), library.size());
    for (const SpectralClass& cls : library.classes())
        std::printf("  %3d %-30s %d pixels\n", cls.id, cls.name.c_str(),
                    cls.spectra.front().provenance.pixelCount);
    return kExitOk;
}

int importFiles(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Import spectra (ENVI .sli, USGS splib07, ECOSTRESS, CSV, library JSON) into "
        "one library; each record becomes a class.");
    parser.addPositionalArgument("files", "Files to import.");
    parser.addOption({"out", "Library JSON to write.", "file"});
    parser.addOption({"label", "instanceLabel for the imported classes.", "path"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    if (!requireOption(parser, "out", exitCode)) return exitCode;
    if (parser.positionalArguments().isEmpty()) {
        printError("library import needs at least one file");
        return kExitUsage;
    }
    RunFiles files;
    for (const QString& file : parser.positionalArguments())
        files.addInput(pathArgument(file), "an imported file");
    files.addOutput(pathOption(parser, "out"), "--out");
    files.refuseOverlaps();
    SpectralLibrary merged;
    for (const QString& file : parser.positionalArguments()) {
        ImportOptions options;
        options.instanceLabel = parser.value("label").toStdString();
        const SpectralLibrary imported = importLibrary(pathArgument(file), options);
        mergeClasses(merged, imported);
    }
    saveLibraryJson(merged, pathOption(parser, "out"));
    std::printf("wrote %s: %zu classes\n", pathOption(parser, "out").c_str(), merged.size());
    return kExitOk;
}

int exportLibrary(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Write a library as an ENVI spectral library (.sli + .hdr). With --cube, the "
        "spectra are resampled to the cube's bands first.");
    parser.addOption({"library", "The library.", "file"});
    parser.addOption({"out", "The .sli file to write.", "file"});
    parser.addOption({"cube", "Resample to this cube's bands.", "file"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    for (const char* required : {"library", "out"})
        if (!requireOption(parser, required, exitCode)) return exitCode;
    RunFiles files;
    files.addInput(pathOption(parser, "library"), "--library");
    if (parser.isSet("cube")) files.addInput(pathOption(parser, "cube"), "--cube");
    files.addOutput(pathOption(parser, "out"), "--out", true);  // the .sli and its .hdr
    files.refuseOverlaps();
    const SpectralLibrary library = importLibrary(pathOption(parser, "library"));
    EnviLibraryExportOptions options;
    if (parser.isSet("cube")) {
        const CubeInfo info = readCubeInfo(pathOption(parser, "cube"));
        options.wavelengthsNm = info.metadata.wavelengthsNm;
        options.fwhmNm = info.metadata.fwhmNm;
    }
    writeEnviSpectralLibrary(library, pathOption(parser, "out"), options);
    std::printf("wrote %s: %zu classes\n", pathOption(parser, "out").c_str(), library.size());
    return kExitOk;
}

int list(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription("List a library's classes.");
    parser.addPositionalArgument("library", "Any library file library import reads.");
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    if (parser.positionalArguments().size() != 1) {
        printError("library list takes one file");
        return kExitUsage;
    }
    const SpectralLibrary library = importLibrary(pathArgument(parser.positionalArguments().front()));
    for (const SpectralClass& cls : library.classes()) {
        const auto& s = cls.spectra.empty() ? ReferenceSpectrum{} : cls.spectra.front();
        std::printf("%4d  %-32s %s  %-36s %zu spectra, %zu values%s\n", cls.id, cls.name.c_str(),
                    toHex(cls.colour).c_str(), cls.instanceLabel.c_str(), cls.spectra.size(), s.values.size(),
                    s.wavelengthsNm.empty()
                        ? ""
                        : (", " + std::to_string(static_cast<int>(s.wavelengthsNm.front())) + "-" +
                           std::to_string(static_cast<int>(s.wavelengthsNm.back())) + " nm")
                              .c_str());
    }
    return kExitOk;
}

}  // namespace

int runLibrary(const QStringList& arguments) {
    const std::vector<std::pair<QString, int (*)(const QStringList&)>> actions{{"pick", pick},
                                                                               {"from-labels", fromLabels},
                                                                               {"import", importFiles},
                                                                               {"export", exportLibrary},
                                                                               {"list", list}};
    const QString action = arguments.size() > 1 ? arguments[1] : QString();
    for (const auto& [name, run] : actions) {
        if (action != name) continue;
        QStringList rest = arguments;
        rest.removeAt(1);
        rest[0] += " " + name;
        return run(rest);
    }
    printError(
        "library wants an action: pick, from-labels, import, export or list (try library <action> --help)");
    return kExitUsage;
}

}  // namespace spectramap::cli
