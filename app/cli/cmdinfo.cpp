// spectramap-cli info FILE [--json]
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cstdio>

#include "clicommand.h"
#include "cliparser.h"
#include "cube/cubereader.h"

namespace spectramap::cli {

namespace {

QJsonObject infoToJson(const CubeInfo& info) {
    const CubeMetadata& meta = info.metadata;
    QJsonObject json;
    json["file"] = QString::fromStdString(meta.sourcePath);
    json["format"] = QString::fromStdString(meta.sourceFormat);
    json["width"] = info.width;
    json["height"] = info.height;
    json["bands"] = info.bands;
    json["sample_type"] = QString::fromStdString(std::string(sampleTypeName(info.sampleType)));
    if (!meta.sourceSampleType.empty())
        json["stored_sample_type"] = QString::fromStdString(meta.sourceSampleType);
    json["interleave"] = QString::fromStdString(meta.sourceInterleave);
    if (!meta.wavelengthsNm.empty()) {
        const auto [lo, hi] = std::minmax_element(meta.wavelengthsNm.begin(), meta.wavelengthsNm.end());
        json["wavelength_min_nm"] = *lo;
        json["wavelength_max_nm"] = *hi;
    }
    json["has_fwhm"] = !meta.fwhmNm.empty();
    if (meta.dataIgnoreValue) json["data_ignore_value"] = *meta.dataIgnoreValue;
    json["georeferenced"] = meta.geo.hasGeoTransform && !meta.geo.projectionWkt.empty();
    QJsonArray warnings;
    for (const auto& w : meta.warnings) warnings.append(QString::fromStdString(w));
    json["warnings"] = warnings;
    return json;
}

void printText(const CubeInfo& info) {
    const CubeMetadata& meta = info.metadata;
    std::printf("File:         %s\n", meta.sourcePath.c_str());
    std::printf("Format:       %s\n", meta.sourceFormat.c_str());
    std::printf("Size:         %d x %d pixels (width x height), %d bands\n", info.width, info.height,
                info.bands);
    std::printf("Sample type:  %s%s%s\n", std::string(sampleTypeName(info.sampleType)).c_str(),
                meta.sourceSampleType.empty() ? "" : ", stored as ", meta.sourceSampleType.c_str());
    std::printf("Interleave:   %s\n", meta.sourceInterleave.c_str());
    if (meta.wavelengthsNm.empty()) {
        std::printf("Wavelengths:  none\n");
    } else {
        const auto [lo, hi] = std::minmax_element(meta.wavelengthsNm.begin(), meta.wavelengthsNm.end());
        std::printf("Wavelengths:  %.2f - %.2f nm%s\n", *lo, *hi, meta.fwhmNm.empty() ? "" : " (with FWHM)");
    }
    if (meta.dataIgnoreValue) std::printf("Ignore value: %g\n", *meta.dataIgnoreValue);
    std::printf("Georeferenced: %s\n",
                meta.geo.hasGeoTransform && !meta.geo.projectionWkt.empty() ? "yes" : "no");
    for (const auto& w : meta.warnings) std::printf("Note:         %s\n", w.c_str());
}

}  // namespace

int runInfo(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Describe a hyperspectral cube (ENVI, GeoTIFF, any GDAL raster, MATLAB .mat).");
    parser.addPositionalArgument("file", "The cube file (an ENVI .hdr or data file, .tif, .mat, ...).");
    parser.addOption({"json", "Print JSON instead of text."});
    parser.addOption({"variable", "For .mat files: the variable to read.", "name"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    if (parser.positionalArguments().size() != 1) {
        printError("info takes exactly one file (try --help)");
        return kExitUsage;
    }
    CubeReadOptions options;
    options.matVariable = parser.value("variable").toStdString();
    const CubeInfo info = readCubeInfo(pathArgument(parser.positionalArguments().front()), options);
    if (parser.isSet("json"))
        std::printf("%s", QJsonDocument(infoToJson(info)).toJson(QJsonDocument::Indented).constData());
    else
        printText(info);
    return kExitOk;
}

}  // namespace spectramap::cli
