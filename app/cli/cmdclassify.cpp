// spectramap-cli classify --cube FILE --library LIB.json [--classifier ID | --measure NAME] [--threshold T]
//                         [--class-threshold NAME=T ...] --out LABELS.tif [--scores SCORES.tif] [--threads N]
#include <cmath>
#include <cstdio>
#include <map>

#include "classifieroption.h"
#include "classify/libraryreferences.h"
#include "clicommand.h"
#include "cliparser.h"
#include "cube/cubereader.h"
#include "cube/cubewriter.h"
#include "cube/labelraster.h"
#include "plugin/pluginregistry.h"
#include "runfiles.h"
#include "spectral/import/libraryimport.h"
#include "util/atomicfile.h"
#include "util/error.h"
#include "util/timing.h"

namespace spectramap::cli {

namespace {

LabelRaster labelRasterFor(const ClassificationResult& result, const SpectralLibrary& library,
                           const Cube& cube) {
    LabelRaster raster(result.image());
    raster.geo = cube.metadata().geo;
    raster.categories.push_back({0, "unknown", Rgb8{0, 0, 0}});
    for (const SpectralClass& cls : library.classes())
        raster.categories.push_back({cls.id, cls.name, cls.colour});
    return raster;
}

// Band 1: the best score; then one band per class, in class-id order.
Cube scoreCube(const ClassificationResult& result, const SpectralLibrary& library, const Cube& cube,
               const std::string& unit) {
    const std::size_t pixels = result.labels.size();
    const int planes = 1 + static_cast<int>(result.classIds.size());
    Cube scores(result.height, result.width, planes, SampleType::Float32, false);
    float* out = scores.samples<float>();
    for (std::size_t i = 0; i < pixels; ++i) {
        out[i * planes] = result.bestScore[i];
        for (std::size_t k = 0; k < result.classIds.size(); ++k)
            out[i * planes + 1 + k] = result.classScores[k * pixels + i];
    }
    scores.metadata().bandNames.push_back("best score (" + unit + ")");
    for (int id : result.classIds)
        scores.metadata().bandNames.push_back(library.findById(id)->name + " (" + unit + ")");
    scores.metadata().geo = cube.metadata().geo;
    scores.metadata().description = "Spectramap similarity scores, " + unit + ", smaller is more similar";
    return scores;
}

}  // namespace

int runClassify(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Classify every pixel by spectral similarity to the library's classes. A pixel takes the most "
        "similar class "
        "unless its score exceeds the threshold; then it stays unknown (label 0).");
    parser.addOption({"cube", "The cube to classify.", "file"});
    parser.addOption({"library", "The spectral library (JSON, or any format library import reads).", "file"});
    addClassifierOptions(parser);
    parser.addOption({"threshold",
                      "Largest accepted score, in the classifier plugin's threshold unit (SAM/SCM radians, "
                      "or e.g. 14deg; SID nats; Euclidean data units). Default: the plugin's default.",
                      "t"});
    parser.addOption({"class-threshold", "Per-class threshold NAME=T (repeatable).", "name=t"});
    parser.addOption(
        {"out", "Label raster to write (.tif GeoTIFF, else ENVI), with class names and colours.", "file"});
    parser.addOption(
        {"scores", "Also write the score cube (band 1 best score, then one band per class).", "file"});
    parser.addOption({"threads", "Worker threads (default: one per core).", "n", "0"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    for (const char* required : {"cube", "library", "out"})
        if (!requireOption(parser, required, exitCode)) return exitCode;

    const PluginRegistry registry;
    const std::optional<std::string> classifierId = readClassifierOption(parser, registry);
    if (!classifierId) return kExitUsage;
    const std::string& pluginId = *classifierId;
    const auto classifier = registry.createClassifier(pluginId);
    const ThresholdInfo& thresholdInfo = registry.classifierThreshold(pluginId);

    BandSelection bandSelection;
    if (!readBandSelectionOptions(parser, bandSelection)) return kExitUsage;
    ClassifierSettings settings;
    settings.threads = parser.value("threads").toInt();
    settings.keepClassScores = parser.isSet("scores");
    settings.threshold = thresholdInfo.defaultValue;
    if (parser.isSet("threshold") &&
        !readThresholdOption(parser, "threshold", thresholdInfo, settings.threshold))
        return kExitUsage;

    RunFiles files;
    files.addInput(pathOption(parser, "cube"), "--cube");
    files.addInput(pathOption(parser, "library"), "--library");
    files.addOutput(pathOption(parser, "out"), "--out", true);
    if (parser.isSet("scores")) files.addOutput(pathOption(parser, "scores"), "--scores", true);
    files.refuseOverlaps();

    Stopwatch total;
    const Cube fullCube = readCube(pathOption(parser, "cube"));
    // The classifier compares over the kept bands only, the references resampled onto them.
    const BandMask mask = bandMaskFor(fullCube, bandSelection);
    noteBandsLeftOut(mask);
    Cube keptStorage;
    const Cube& cube = cubeOfKeptBands(fullCube, mask, keptStorage, settings.threads);
    const SpectralLibrary library = importLibrary(pathOption(parser, "library"));
    if (library.classes().empty())
        throwFileError(pathOption(parser, "library"), "the library has no classes to classify with");
    ReferenceReport report;
    std::vector<ClassReference> references;
    try {
        references = referencesForCube(library, cube, &report);
    } catch (const Error& e) {
        throwFileError(pathOption(parser, "library"), e.what());  // which library does not fit
    }
    for (const QString& entry : parser.values("class-threshold")) {
        const int eq = entry.lastIndexOf('=');
        double value = 0;
        if (eq <= 0 || !parseThreshold(entry.mid(eq + 1), thresholdInfo.unit, value)) {
            printError("--class-threshold wants NAME=T, not \"" + entry.toStdString() + "\"");
            return kExitUsage;
        }
        const std::string name = entry.left(eq).toStdString();
        auto it =
            std::find_if(references.begin(), references.end(), [&](const auto& r) { return r.name == name; });
        if (it == references.end())
            throw Error("--class-threshold: the library has no class \"" + name + "\"");
        it->threshold = value;
    }
    for (const auto& warning : report.warnings) std::fprintf(stderr, "note: %s\n", warning.c_str());

    Stopwatch classifyWatch;
    const ClassificationResult result = classifier->classify(cube, references, settings);
    const double classifyMs = classifyWatch.elapsedMs();
    StagedOutputs outputs;
    writeLabelRaster(labelRasterFor(result, library, cube), pathOption(parser, "out"));
    if (parser.isSet("scores"))
        writeCube(scoreCube(result, library, cube, thresholdInfo.unit), pathOption(parser, "scores"));
    outputs.commit();

    std::map<int, std::size_t> counts;
    for (auto label : result.labels) ++counts[label];
    const double pixels = static_cast<double>(result.labels.size());
    std::printf("%s, threshold %g %s: %d x %d px classified in %.1f ms (%.1f ms with I/O)\n",
                PluginRegistry::shortName(pluginId).c_str(), settings.threshold, thresholdInfo.unit.c_str(),
                result.width, result.height, classifyMs, total.elapsedMs());
    std::printf("  %-28s %10zu px  %5.1f %%\n", "unknown", counts[0], 100.0 * counts[0] / pixels);
    for (const SpectralClass& cls : library.classes())
        std::printf("  %-28s %10zu px  %5.1f %%\n", cls.name.c_str(), counts[cls.id],
                    100.0 * counts[cls.id] / pixels);
    return kExitOk;
}

}  // namespace spectramap::cli
