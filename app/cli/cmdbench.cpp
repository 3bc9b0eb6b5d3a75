// spectramap-cli bench [--size WxHxB] [--classes 2,5] [--classifiers ID,... | --measures sam,...] [--threads
// N]
//                      [--repeat R] [--json]
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <random>
#include <thread>

#include "bench/segmentationbench.h"
#include "classifieroption.h"
#include "clicommand.h"
#include "cliparser.h"
#include "demo/demoflight.h"
#include "pipeline/framesegmentation.h"
#include "plugin/pluginregistry.h"
#include "segment/edgedetection.h"
#include "util/parallel.h"
#include "util/timing.h"

namespace spectramap::cli {

namespace {

struct BenchRow {
    std::string stage, measure, classifier;  // measure: the classifier's short name
    int classes = 0, width = 0, height = 0, bands = 0, threads = 0;
    TimingSummary timing;
};

// References the way a user makes them: one clicked pixel per class, here drawn at random (seeded).
std::vector<ClassReference> pickedReferences(const Cube& cube, int classes, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> px(0, cube.width() - 1), py(0, cube.height() - 1);
    std::vector<ClassReference> refs;
    while (static_cast<int>(refs.size()) < classes) {
        ClassReference ref;
        ref.classId = static_cast<int>(refs.size()) + 1;
        ref.name = "pick" + std::to_string(ref.classId);
        ref.spectrum = cube.spectrumAsDouble(px(rng), py(rng));
        bool nonZero = false;
        for (double v : ref.spectrum) nonZero |= v != 0;
        if (nonZero) refs.push_back(std::move(ref));
    }
    return refs;
}

// The per-frame stages after classification, on the classifier's own label image (the paper's Table I).
struct StageTimes {
    std::vector<double> edges, regions, filter, approximation, total;
};

void timePipelineStages(const ClassificationResult& result, const DemoFlightOptions& demo, double classifyMs,
                        StageTimes& times) {
    Stopwatch watch;
    std::vector<std::uint8_t> edges(result.labels.size());
    detectEdges(result.labels.data(), result.width, result.height, edges.data());
    const double edgesMs = watch.elapsedMs();
    const FrameGeometry frame =
        FrameGeometry::square(result.width, result.height, demo.heightAglM, demo.fovDeg);
    SegmentOptions segment;  // the pipeline's defaults: thickness approximation at 2 px
    segment.minAreaM2 = 0.05;
    const FrameSegmentation segmented = segmentFrame(result.image(), frame.pixelAreaM2(), segment);
    const double regionsMs = segmented.times.regionsMs;
    const double filterMs = segmented.times.filterMs;
    const double approximationMs = segmented.times.approximationMs;
    times.edges.push_back(edgesMs);
    times.regions.push_back(regionsMs);
    times.filter.push_back(filterMs);
    times.approximation.push_back(approximationMs);
    times.total.push_back(classifyMs + edgesMs + regionsMs + filterMs + approximationMs);
}

bool parseIntList(const QString& text, std::vector<int>& out) {
    out.clear();
    for (const QString& part : text.split(',', Qt::SkipEmptyParts)) {
        bool ok = false;
        const int v = part.trimmed().toInt(&ok);
        if (!ok || v <= 0) return false;
        out.push_back(v);
    }
    return !out.empty();
}

}  // namespace

int runBench(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Time the pipeline stages on a generated uint8 frame (in memory, like the camera's 8-bit data). "
        "Prints the "
        "median, min and max wall time over the repeats.");
    parser.addOption({"size", "Frame size WIDTHxHEIGHTxBANDS (default the camera's 1886x1886x164).", "WxHxB",
                      "1886x1886x164"});
    parser.addOption({"classes", "Comma-separated class counts (default 2,5).", "list", "2,5"});
    parser.addOption({"classifiers",
                      "Comma-separated classifier plugin ids (default the four built-in: classifiers.sam, "
                      "classifiers.sid, classifiers.scm, classifiers.euclidean).",
                      "list"});
    parser.addOption(
        {"measures", "Short for --classifiers: comma-separated short names (sam,sid,...).", "list"});
    parser.addOption({"threads", "Worker threads (default: one per core).", "n", "0"});
    parser.addOption({"repeat", "Timed repeats per case (default 5).", "r", "5"});
    parser.addOption({"json", "Print JSON rows instead of a table."});
    parser.addOption({"no-stages", "Time classification only, not the later stages."});
    parser.addOption({"segmentation",
                      "Also run the segmentation benchmark (region count, vertices, Hausdorff) on a "
                      "generated label image with a few thousand regions."});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;

    const QStringList sizeParts = parser.value("size").toLower().split('x');
    int width = 0, height = 0, bands = 0;
    if (sizeParts.size() == 3) {
        width = sizeParts[0].toInt();
        height = sizeParts[1].toInt();
        bands = sizeParts[2].toInt();
    }
    if (width <= 0 || height <= 0 || bands <= 0) {
        printError("--size wants WIDTHxHEIGHTxBANDS, such as 1886x1886x164");
        return kExitUsage;
    }
    std::vector<int> classCounts;
    if (!parseIntList(parser.value("classes"), classCounts)) {
        printError("--classes wants positive numbers such as 2,5,16");
        return kExitUsage;
    }
    if (parser.isSet("classifiers") && parser.isSet("measures")) {
        printError("give --classifiers or --measures, not both");
        return kExitUsage;
    }
    const PluginRegistry registry;
    const std::optional<std::vector<std::string>> classifierIds =
        parser.isSet("measures") ? readClassifierList(parser.value("measures"), registry, "--measures")
                                 : readClassifierList(parser.isSet("classifiers")
                                                          ? parser.value("classifiers")
                                                          : "classifiers.sam,classifiers.sid,classifiers.scm,"
                                                            "classifiers.euclidean",
                                                      registry, "--classifiers");
    if (!classifierIds) return kExitUsage;
    const int repeat = std::max(1, parser.value("repeat").toInt());
    const int threads = resolveThreadCount(parser.value("threads").toInt());
    const bool json = parser.isSet("json");
    const bool withStages = !parser.isSet("no-stages");

    DemoFlightOptions demo;
    demo.widthPx = width;
    demo.heightPx = height;
    demo.bands = bands;
    demo.frames = 1;
    if (!json) std::fprintf(stderr, "generating a %d x %d x %d uint8 frame...\n", width, height, bands);
    const Cube cube = renderDemoFrame(demo, 0);

    std::vector<BenchRow> rows;
    ClassifierSettings settings;
    settings.threads = threads;
    settings.threshold = 1e30;
    std::vector<std::string> implementations;  // per classifier, for the closing line
    for (const std::string& classifierId : *classifierIds) {
        const auto classifier = registry.createClassifier(classifierId);
        const std::string measure = PluginRegistry::shortName(classifierId);
        implementations.push_back(measure + (classifier->implementation().empty()
                                                 ? std::string()
                                                 : " " + classifier->implementation()));
        for (int classes : classCounts) {
            const auto refs = pickedReferences(cube, classes, 7u + classes);
            classifier->classify(cube, refs, settings);  // warm-up: page in, spin up threads
            std::vector<double> samples;
            StageTimes stages;
            for (int r = 0; r < repeat; ++r) {
                Stopwatch watch;
                const auto result = classifier->classify(cube, refs, settings);
                samples.push_back(watch.elapsedMs());
                if (withStages) timePipelineStages(result, demo, samples.back(), stages);
            }
            std::vector<std::pair<std::string, std::vector<double>>> stageSamples{
                {"classification", samples}};
            if (withStages) {
                stageSamples.push_back({"edge_detection", stages.edges});
                stageSamples.push_back({"contour_extraction", stages.regions});
                stageSamples.push_back({"size_filtering", stages.filter});
                stageSamples.push_back({"polygon_approximation", stages.approximation});
                stageSamples.push_back({"total", stages.total});
            }
            for (const auto& [stage, values] : stageSamples) {
                BenchRow row{stage,  measure, classifierId, classes,          width,
                             height, bands,   threads,      summarise(values)};
                rows.push_back(row);
                if (!json)
                    std::printf(
                        "%-22s %-10s %3d classes  %4dx%dx%d  %d threads  median %8.1f ms  (min %.1f, max "
                        "%.1f)\n",
                        row.stage.c_str(), row.measure.c_str(), classes, width, height, bands, threads,
                        row.timing.medianMs, row.timing.minMs, row.timing.maxMs);
            }
        }
    }
    if (parser.isSet("segmentation") && !json) {
        // Issue-4 figures: a label image with a few thousand regions, both approximation methods.
        SegmentationBenchOptions segmentation;
        segmentation.repetitions = repeat;
        std::printf("\nsegmentation of a generated %dx%d label image:\n%s", segmentation.frame.width,
                    segmentation.frame.height,
                    formatSegmentationBench(runSegmentationBench(segmentation)).c_str());
    }
    if (json) {
        QJsonArray array;
        for (const BenchRow& row : rows) {
            QJsonObject o;
            o["stage"] = QString::fromStdString(row.stage);
            o["measure"] = QString::fromStdString(row.measure);
            o["classifier"] = QString::fromStdString(row.classifier);
            o["classes"] = row.classes;
            o["width"] = row.width;
            o["height"] = row.height;
            o["bands"] = row.bands;
            o["threads"] = row.threads;
            o["median_ms"] = row.timing.medianMs;
            o["min_ms"] = row.timing.minMs;
            o["max_ms"] = row.timing.maxMs;
            array.append(o);
        }
        std::printf("%s", QJsonDocument(array).toJson(QJsonDocument::Indented).constData());
    } else {
        // The code path each classifier ran ("sam avx512"), as its plugin reports it.
        std::string kernels;
        for (const std::string& text : implementations) kernels += (kernels.empty() ? "" : ", ") + text;
        std::printf("kernel: %s; %u cores\n", kernels.c_str(), std::thread::hardware_concurrency());
    }
    return kExitOk;
}

}  // namespace spectramap::cli
