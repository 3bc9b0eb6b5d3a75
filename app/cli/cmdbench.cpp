// spectramap-cli bench [--size WxHxB] [--classes 2,5] [--classifiers ID,... | --measures sam,...] [--threads
// N]
//                      [--repeat R] [--json] [--roofline] [--calibrated [--calibration-pass]]
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <immintrin.h>

#include <cstdio>
#include <functional>
#include <random>
#include <thread>

#include "bench/calibratedbench.h"
#include "bench/segmentationbench.h"
#include "calibrate/radiometriccalibration.h"
#include "classifieroption.h"
#include "classify/libraryreferences.h"
#include "clicommand.h"
#include "cliparser.h"
#include "demo/demoflight.h"
#include "demo/texturedscene.h"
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
    std::vector<double> edges, majority, regions, filter, approximation, total;
};

struct FilteredFrame {
    LabelImage labels;  // after the area filter
    int regionsBefore = 0, regionsAfter = 0;
};

FilteredFrame timePipelineStages(const ClassificationResult& result, double pixelAreaM2, double minAreaM2,
                                 int majorityPx, double classifyMs, StageTimes& times) {
    Stopwatch watch;
    std::vector<std::uint8_t> edges(result.labels.size());
    detectEdges(result.labels.data(), result.width, result.height, edges.data());
    const double edgesMs = watch.elapsedMs();
    SegmentOptions segment;  // the pipeline's defaults: thickness approximation at 2 px
    segment.minAreaM2 = minAreaM2;
    segment.majorityPx = majorityPx;
    FrameSegmentation segmented = segmentFrame(result.image(), pixelAreaM2, segment);
    const double regionsMs = segmented.times.regionsMs;
    const double filterMs = segmented.times.filterMs;
    const double approximationMs = segmented.times.approximationMs;
    const double majorityMs = segmented.times.majorityMs;
    times.edges.push_back(edgesMs);
    times.majority.push_back(majorityMs);
    times.regions.push_back(regionsMs);
    times.filter.push_back(filterMs);
    times.approximation.push_back(approximationMs);
    times.total.push_back(classifyMs + edgesMs + majorityMs + regionsMs + filterMs + approximationMs);
    return {std::move(segmented.regions.image()), segmented.filter.regionsBefore,
            segmented.regions.regionCount()};
}

// Share of the truth's pixels that got their own label (unknown counts as wrong).
double overallAccuracy(const LabelImage& labels, const LabelImage& truth) {
    std::size_t right = 0;
    for (std::size_t i = 0; i < truth.labels.size(); ++i)
        right += labels.labels[i] == truth.labels[i] ? 1 : 0;
    return truth.labels.empty() ? 0.0 : static_cast<double>(right) / static_cast<double>(truth.labels.size());
}

// --roofline: what the classifier is measured against. The time to stream the frame once from memory (a sum
// of its bytes on `threads` threads, psadbw: far from compute-bound) and the peak multiply-add rates of the
// two inner loops the kernels use, register-only loops on `threads` threads: float FMA (8 lanes, AVX2) and
// int16 vpmaddwd + vpaddd (16 lanes, the uint8 kernel's).
struct Roofline {
    double streamMs = 0, streamGBps = 0;
    double fmaMacsPerS = 0, int16MacsPerS = 0;  // 0 where the CPU lacks AVX2
};

std::uint64_t sumBytes(const unsigned char* p, std::size_t n) {
    __m128i a = _mm_setzero_si128(), b = _mm_setzero_si128(), c = _mm_setzero_si128(),
            d = _mm_setzero_si128();
    const __m128i zero = _mm_setzero_si128();
    std::size_t i = 0;
    for (; i + 64 <= n; i += 64) {
        a = _mm_add_epi64(a, _mm_sad_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i)), zero));
        b = _mm_add_epi64(b,
                          _mm_sad_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i + 16)), zero));
        c = _mm_add_epi64(c,
                          _mm_sad_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i + 32)), zero));
        d = _mm_add_epi64(d,
                          _mm_sad_epu8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i + 48)), zero));
    }
    const __m128i all = _mm_add_epi64(_mm_add_epi64(a, b), _mm_add_epi64(c, d));
    std::uint64_t lanes[2];
    _mm_storeu_si128(reinterpret_cast<__m128i*>(lanes), all);
    std::uint64_t sum = lanes[0] + lanes[1];
    for (; i < n; ++i) sum += p[i];
    return sum;
}

constexpr int kPeakChains = 12;  // independent accumulators: enough to hide latency on two pipes

__attribute__((target("avx2,fma"))) float fmaPeakLoop(long iterations) {
    __m256 acc[kPeakChains];
    for (int r = 0; r < kPeakChains; ++r) acc[r] = _mm256_set1_ps(0.001f * r);
    const __m256 a = _mm256_set1_ps(0.999999f), b = _mm256_set1_ps(1e-7f);
    for (long it = 0; it < iterations; ++it)
        for (int r = 0; r < kPeakChains; ++r) acc[r] = _mm256_fmadd_ps(acc[r], a, b);
    float out = 0;
    for (int r = 0; r < kPeakChains; ++r) {
        float lanes[8];
        _mm256_storeu_ps(lanes, acc[r]);
        out += lanes[0];
    }
    return out;
}

__attribute__((target("avx2"))) float int16PeakLoop(long iterations) {
    // Unsigned lanes: the sums only keep the work alive, and wrapping is defined for them (UBSan).
    typedef unsigned UInt32x8 __attribute__((vector_size(32)));
    UInt32x8 acc[kPeakChains];
    for (int r = 0; r < kPeakChains; ++r) acc[r] = (UInt32x8)_mm256_set1_epi32(r);
    __m256i x = _mm256_set1_epi16(3);
    const __m256i w = _mm256_set1_epi16(-2);
    for (long it = 0; it < iterations; ++it)
        for (int r = 0; r < kPeakChains; ++r) {
            // Opaque to the compiler: the multiplies are neither hoisted nor shared between the chains.
            asm volatile("" : "+x"(x));
            acc[r] += (UInt32x8)_mm256_madd_epi16(x, w);
        }
    unsigned out = 0;
    for (int r = 0; r < kPeakChains; ++r) out += acc[r][0];
    return static_cast<float>(out);
}

// Wall time of body(worker) run on `threads` threads at once.
double timeOnThreads(int threads, const std::function<void(int)>& body) {
    Stopwatch watch;
    std::vector<std::thread> workers;
    for (int t = 1; t < threads; ++t) workers.emplace_back(body, t);
    body(0);
    for (std::thread& worker : workers) worker.join();
    return watch.elapsedMs();
}

Roofline measureRoofline(const Cube& cube, int threads, int repeat) {
    Roofline roof;
    const auto* bytes = reinterpret_cast<const unsigned char*>(cube.bytes());
    const std::size_t size = cube.pixelCount() * cube.bands() * bytesPerSample(cube.sampleType());
    std::vector<std::uint64_t> sums(threads);
    auto stream = [&](int t) {
        const std::size_t begin = size * t / threads, end = size * (t + 1) / threads;
        sums[t] = sumBytes(bytes + begin, end - begin);
    };
    timeOnThreads(threads, stream);  // warm-up
    std::vector<double> samples;
    for (int r = 0; r < std::max(repeat, 3); ++r) samples.push_back(timeOnThreads(threads, stream));
    roof.streamMs = summarise(samples).medianMs;
    roof.streamGBps = size / (roof.streamMs * 1e6);
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
        constexpr long kIterations = 20'000'000;
        std::vector<float> sink(threads);
        const double macs = static_cast<double>(kIterations) * kPeakChains * threads;
        const double fmaMs = timeOnThreads(threads, [&](int t) { sink[t] = fmaPeakLoop(kIterations); });
        const double int16Ms = timeOnThreads(threads, [&](int t) { sink[t] = int16PeakLoop(kIterations); });
        roof.fmaMacsPerS = macs * 8 / (fmaMs * 1e-3);
        roof.int16MacsPerS = macs * 16 / (int16Ms * 1e-3);
    }
    return roof;
}

// Multiply-adds a classifier needs per frame: every band of every pixel against each reference row (SID has
// two per class), the pixel's own sums not counted.
double frameMacs(const Cube& cube, const std::string& measure, int classes) {
    return static_cast<double>(cube.pixelCount()) * cube.bands() * classes * (measure == "sid" ? 2 : 1);
}

// One warm-up (page in, spin up threads), then `repeat` timed runs of body.
std::vector<double> timeRepeats(int repeat, const std::function<void()>& body) {
    body();
    std::vector<double> samples;
    for (int r = 0; r < repeat; ++r) {
        Stopwatch watch;
        body();
        samples.push_back(watch.elapsedMs());
    }
    return samples;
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
    parser.addOption({"scene",
                      "The frame: random (the demo's ground classified against pixels picked at random, the "
                      "worst case: speckle everywhere) or textured (grass blades, leaf litter, gravel, crop "
                      "rows and a folded tarp at 1.3 cm GSD, classified against its five materials, with "
                      "its accuracy against the truth).",
                      "name", "random"});
    parser.addOption({"min-area-m2", "The area filter's minimum region area on the ground.", "m2", "0.1"});
    parser.addOption({"majority-px",
                      "Also run the majority filter (each pixel takes the most frequent label of the K x K "
                      "window) before the area filter; K odd. Timed as majority_filter.",
                      "K", "0"});
    parser.addOption({"json", "Print JSON rows instead of a table."});
    parser.addOption({"no-stages", "Time classification only, not the later stages."});
    parser.addOption({"roofline",
                      "Also measure the limits classification is held against: the time to stream the frame "
                      "once from memory (a sum of its bytes on the same threads, ms and GB/s) and the peak "
                      "multiply-add rates of float FMA and int16 vpmaddwd (the uint8 kernel's); then each "
                      "classification as a multiple of the stream time and as its share of the peak of the "
                      "kernel it ran."});
    parser.addOption(
        {"calibrated",
         "Also time classification with a radiometric calibration, the pipeline's first stage (a "
         "white reference's per-band affine map: dark levels subtracted, gains ten times apart), "
         "the references calibrated alike: as the pipeline runs it (folded into a classifier "
         "that takes one, else a float32 pass over the frame first). Timed as "
         "classification_calibrated."});
    parser.addOption({"calibration-pass",
                      "With --calibrated: also time the float32 pass over the frame followed by plain "
                      "classification, what the pipeline does for a classifier that takes no calibration "
                      "(needs four times the frame's memory). Timed as classification_calibration_pass."});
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
    const QString sceneName = parser.value("scene");
    if (sceneName != "random" && sceneName != "textured") {
        printError("--scene is random or textured");
        return kExitUsage;
    }
    const bool textured = sceneName == "textured";
    double minAreaM2 = 0;
    if (!parseNumberOption(parser, "min-area-m2", minAreaM2) || !(minAreaM2 >= 0)) {
        printError("--min-area-m2 wants a number >= 0");
        return kExitUsage;
    }
    bool majorityOk = false;
    const int majorityPx = parser.value("majority-px").toInt(&majorityOk);
    if (!majorityOk || majorityPx < 0 || (majorityPx > 1 && majorityPx % 2 == 0)) {
        printError("--majority-px wants an odd window size such as 3 or 5 (0: off)");
        return kExitUsage;
    }
    if (textured && parser.isSet("classes"))
        std::fprintf(stderr,
                     "note: the textured scene is classified against its own %zu materials; "
                     "--classes is not used\n",
                     texturedSceneMaterials().size());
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
    const bool calibrated = parser.isSet("calibrated");
    const bool calibrationPass = parser.isSet("calibration-pass");
    if (calibrationPass && !calibrated) {
        printError("--calibration-pass goes with --calibrated");
        return kExitUsage;
    }

    if (!json)
        std::fprintf(stderr, "generating a %d x %d x %d uint8 %s frame...\n", width, height, bands,
                     textured ? "textured" : "random-pick");
    Cube cube;
    TexturedScene scene;
    double pixelAreaM2 = 0;
    if (textured) {
        TexturedSceneOptions sceneOptions;
        sceneOptions.widthPx = width;
        sceneOptions.heightPx = height;
        sceneOptions.bands = bands;
        // The frame covers the whole scene once: 1.3 cm GSD at the camera's 1886 px, coarser when smaller.
        sceneOptions.gsdM = kTexturedScenePeriodM / width;
        scene = renderTexturedScene(sceneOptions);
        cube = std::move(scene.cube);
        pixelAreaM2 = sceneOptions.gsdM * sceneOptions.gsdM;
        classCounts = {static_cast<int>(scene.library.size())};
    } else {
        DemoFlightOptions demo;
        demo.widthPx = width;
        demo.heightPx = height;
        demo.bands = bands;
        demo.frames = 1;
        cube = renderDemoFrame(demo, 0);
        pixelAreaM2 = FrameGeometry::square(width, height, demo.heightAglM, demo.fovDeg).pixelAreaM2();
    }
    const std::vector<ClassReference> sceneReferences =
        textured ? referencesForCube(scene.library, cube) : std::vector<ClassReference>{};
    std::vector<std::string> accuracyLines;

    const BandAffine calibration = calibrated ? benchCalibration(bands) : BandAffine{};
    std::vector<BenchRow> rows;
    ClassifierSettings settings;
    settings.threads = threads;
    std::vector<std::string> implementations;  // per classifier, for the closing line
    const bool roofline = parser.isSet("roofline") && !json;
    const Roofline roof = roofline ? measureRoofline(cube, threads, repeat) : Roofline{};
    std::vector<std::string> rooflineLines;
    for (const std::string& classifierId : *classifierIds) {
        const auto classifier = registry.createClassifier(classifierId);
        const std::string measure = PluginRegistry::shortName(classifierId);
        implementations.push_back(measure + (classifier->implementation().empty()
                                                 ? std::string()
                                                 : " " + classifier->implementation()));
        // The textured scene is classified as a user would: with the plugin's default threshold, so shadowed
        // and odd pixels stay unknown. The random picks accept every pixel (the most regions).
        settings.threshold = textured ? registry.classifierThreshold(classifierId).defaultValue : 1e30;
        for (int classes : classCounts) {
            const auto refs = textured ? sceneReferences : pickedReferences(cube, classes, 7u + classes);
            classifier->classify(cube, refs, settings);  // warm-up: page in, spin up threads
            std::vector<double> samples;
            StageTimes stages;
            for (int r = 0; r < repeat; ++r) {
                Stopwatch watch;
                const auto result = classifier->classify(cube, refs, settings);
                samples.push_back(watch.elapsedMs());
                if (!withStages) continue;
                const FilteredFrame filtered =
                    timePipelineStages(result, pixelAreaM2, minAreaM2, majorityPx, samples.back(), stages);
                if (r > 0) continue;
                char line[240];
                std::snprintf(
                    line, sizeof line, "%s, %d classes: %d regions, %d after the area filter (%g m^2)",
                    measure.c_str(), classes, filtered.regionsBefore, filtered.regionsAfter, minAreaM2);
                std::string text = line;
                if (textured) {
                    std::snprintf(
                        line, sizeof line,
                        "; accuracy against the truth: classified %.1f %%, after the area filter %.1f %%",
                        100 * overallAccuracy(result, scene.truth),
                        100 * overallAccuracy(filtered.labels, scene.truth));
                    text += line;
                }
                accuracyLines.push_back(text);
            }
            if (roofline) {
                // The uint8 kernel for the measures that have one (the plugin says "int16"), else float FMA.
                const bool int16 = classifier->implementation().find("int16") != std::string::npos;
                const double peak = int16 ? roof.int16MacsPerS : roof.fmaMacsPerS;
                const double ms = summarise(samples).medianMs;
                const double macsPerS = frameMacs(cube, measure, classes) / (ms * 1e-3);
                char line[240];
                std::snprintf(
                    line, sizeof line,
                    "%s, %d classes: %.1f ms = %.1f x the stream time; %.1f G multiply-adds/s = %.0f "
                    "%% of the %s peak",
                    measure.c_str(), classes, ms, ms / roof.streamMs, macsPerS * 1e-9,
                    peak > 0 ? 100 * macsPerS / peak : 0.0, int16 ? "int16" : "float FMA");
                rooflineLines.push_back(line);
            }
            std::vector<std::pair<std::string, std::vector<double>>> stageSamples{
                {"classification", samples}};
            if (calibrated) {
                // As FrameClassifier runs a calibrated frame: folded where the classifier takes the map.
                const std::vector<ClassReference> calibratedRefs = calibratedReferences(refs, calibration);
                ClassifierSettings withMap = settings;
                withMap.inputAffine = calibration;
                const bool folds = classifier->takesInputAffine();
                auto pass = [&] {
                    const Cube reflectance = applyBandAffine(cube, calibration);
                    classifier->classify(reflectance, calibratedRefs, settings);
                };
                stageSamples.push_back({"classification_calibrated", timeRepeats(repeat, [&] {
                                            if (folds)
                                                classifier->classify(cube, calibratedRefs, withMap);
                                            else
                                                pass();
                                        })});
                if (calibrationPass)
                    stageSamples.push_back({"classification_calibration_pass", timeRepeats(repeat, pass)});
            }
            if (withStages) {
                stageSamples.push_back({"edge_detection", stages.edges});
                if (majorityPx > 1) stageSamples.push_back({"majority_filter", stages.majority});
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
                        "%-31s %-10s %3d classes  %4dx%dx%d  %d threads  median %8.1f ms  (min %.1f, max "
                        "%.1f)\n",
                        row.stage.c_str(), row.measure.c_str(), classes, width, height, bands, threads,
                        row.timing.medianMs, row.timing.minMs, row.timing.maxMs);
            }
        }
    }
    if (!json)
        for (const std::string& line : accuracyLines) std::printf("%s\n", line.c_str());
    if (roofline) {
        std::printf(
            "roofline (%d threads): streaming the %.0f MB frame takes %.1f ms (%.1f GB/s); peak %.1f G "
            "float FMA lanes/s, %.1f G int16 multiply-adds/s\n",
            threads, cube.pixelCount() * cube.bands() * bytesPerSample(cube.sampleType()) * 1e-6,
            roof.streamMs, roof.streamGBps, roof.fmaMacsPerS * 1e-9, roof.int16MacsPerS * 1e-9);
        for (const std::string& line : rooflineLines) std::printf("roofline %s\n", line.c_str());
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
