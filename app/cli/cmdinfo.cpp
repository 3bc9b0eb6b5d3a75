// spectramap-cli info FILE [--json]
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cstdio>

#include "clicommand.h"
#include "cliparser.h"
#include "cube/cubereader.h"
#include "spectral/bandmask.h"

namespace spectramap::cli {

namespace {

// "band 129 (1357.1 nm)": 1-based, as ENVI and GDAL number bands.
std::string bandLabel(const CubeMetadata& meta, int band) {
    std::string label = "band " + std::to_string(band + 1);
    if (static_cast<int>(meta.wavelengthsNm.size()) > band) {
        char nm[32];
        std::snprintf(nm, sizeof nm, " (%.1f nm)", meta.wavelengthsNm[band]);
        label += nm;
    }
    return label;
}

QJsonObject infoToJson(const CubeInfo& info, const BandMask& mask) {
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
    QJsonArray leftOut;
    for (int b = 0; b < mask.bands(); ++b) {
        if (mask.kept(b)) continue;
        QJsonObject band;
        band["band"] = b + 1;
        if (static_cast<int>(meta.wavelengthsNm.size()) > b) band["wavelength_nm"] = meta.wavelengthsNm[b];
        band["reason"] = bandUseName(mask.use(b));
        leftOut.append(band);
    }
    json["bands_left_out"] = leftOut;
    json["bands_kept"] = mask.keptCount();
    return json;
}

void printText(const CubeInfo& info, const BandMask& mask) {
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
    if (mask.allKept()) return;
    std::printf("Bands left out: %d of %d (the classifiers compare over the other %d)\n",
                mask.bands() - mask.keptCount(), mask.bands(), mask.keptCount());
    for (int b = 0; b < mask.bands(); ++b)
        if (!mask.kept(b)) std::printf("  %-24s %s\n", bandLabel(meta, b).c_str(), bandUseName(mask.use(b)));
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
    const std::filesystem::path path = pathArgument(parser.positionalArguments().front());
    const CubeInfo info = readCubeInfo(path, options);
    // The bands without data show only in the samples: the whole cube is read for the mask.
    const BandMask mask = bandMaskFor(readCube(path, options));
    if (parser.isSet("json"))
        std::printf("%s", QJsonDocument(infoToJson(info, mask)).toJson(QJsonDocument::Indented).constData());
    else
        printText(info, mask);
    return kExitOk;
}

}  // namespace spectramap::cli
