// spectramap-cli evaluate --labels PRED.tif --truth GT [--ignore V] [--json] [--csv FILE]
// spectramap-cli evaluate --cube FILE [--flight F] | --frame ID --flight F [--source-option K=V]
//                         --truth GT [--classifier ID | --measure M] [--threshold T]
//                         [--references mean|one-pixel]
//                         [--draws N] [--seed S] [--sweep FROM:TO:STEP] [--ignore V] [--json] [--csv FILE]
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include "classifieroption.h"
#include "clicommand.h"
#include "cliparser.h"
#include "cube/cubereader.h"
#include "cube/falsergb.h"
#include "cube/labelraster.h"
#include "cube/rgbimagewriter.h"
#include "evaluate/accuracycsv.h"
#include "evaluate/classmatching.h"
#include "evaluate/confusionmatrix.h"
#include "evaluate/referenceevaluation.h"
#include "evaluate/thresholdsweep.h"
#include "pipeline/pluginsessionframes.h"
#include "plugin/pluginregistry.h"
#include "source/flight.h"
#include "source/flightframecube.h"
#include "truthoption.h"
#include "util/atomicfile.h"
#include "util/error.h"
#include "util/outputguard.h"

namespace spectramap::cli {

namespace {

// NaN (an undefined ratio) becomes JSON null.
QJsonValue jsonNumber(double v) {
    return std::isnan(v) ? QJsonValue() : QJsonValue(v);
}
QJsonObject reportJson(const ConfusionMatrix& m) {
    QJsonObject root;
    root["overall_accuracy"] = jsonNumber(m.overallAccuracy());
    root["kappa"] = jsonNumber(m.kappa());
    root["mean_iou"] = jsonNumber(m.meanIou());
    QJsonArray perClass;
    for (const ClassAccuracy& c : m.perClass())
        perClass.append(QJsonObject{{"name", QString::fromStdString(c.name)},
                                    {"value", c.value},
                                    {"producers_accuracy", jsonNumber(c.producersAccuracy)},
                                    {"users_accuracy", jsonNumber(c.usersAccuracy)},
                                    {"f1", jsonNumber(c.f1)},
                                    {"iou", jsonNumber(c.iou)},
                                    {"truth_pixels", static_cast<qint64>(c.truthPixels)},
                                    {"predicted_pixels", static_cast<qint64>(c.predictedPixels)}});
    root["per_class"] = perClass;
    QJsonArray names, columns, rows;
    for (const EvaluationClass& c : m.classes()) {
        names.append(QString::fromStdString(c.name));
        columns.append(QString::fromStdString(c.name));
    }
    columns.append("unknown");
    for (std::size_t r = 0; r < m.classes().size(); ++r) {
        QJsonArray row;
        for (std::size_t c = 0; c < m.columns(); ++c) row.append(static_cast<qint64>(m.count(r, c)));
        rows.append(row);
    }
    root["confusion_matrix"] = QJsonObject{{"rows", names}, {"columns", columns}, {"counts", rows}};
    root["unknown"] = static_cast<qint64>(m.unknown());
    root["unknown_fraction"] = jsonNumber(m.unknownFraction());
    root["evaluated_pixels"] = static_cast<qint64>(m.total());
    return root;
}

void printReport(const ConfusionMatrix& m) {
    std::printf("%zu labelled pixels evaluated, %zu left unknown (%.1f %%)\n", m.total(), m.unknown(),
                100.0 * m.unknownFraction());
    std::printf("overall accuracy %.3f   kappa %.3f   mean IoU %.3f\n\n", m.overallAccuracy(), m.kappa(),
                m.meanIou());
    std::printf("%-3s %-28s %9s %9s %7s %7s %9s %9s\n", "#", "class", "producer", "user", "F1", "IoU",
                "truth px", "unknown");
    const auto figure = [](double v) {
        char text[32];
        std::snprintf(text, sizeof text, "%.3f", v);
        return std::isnan(v) ? std::string("-") : std::string(text);  // "-": undefined (0/0)
    };
    int index = 1;
    for (const ClassAccuracy& c : m.perClass())
        std::printf("%-3d %-28s %9s %9s %7s %7s %9zu %9zu\n", index++, c.name.substr(0, 28).c_str(),
                    figure(c.producersAccuracy).c_str(), figure(c.usersAccuracy).c_str(),
                    figure(c.f1).c_str(), figure(c.iou).c_str(), c.truthPixels, c.unknownPixels);
    std::printf("\nconfusion matrix (rows: truth, columns: predicted class #, then unknown)\n%-32s", "");
    for (std::size_t c = 0; c < m.classes().size(); ++c) std::printf(" %7zu", c + 1);
    std::printf(" %7s\n", "unknown");
    for (std::size_t r = 0; r < m.classes().size(); ++r) {
        std::printf("%-3zu %-28s", r + 1, m.classes()[r].name.substr(0, 28).c_str());
        for (std::size_t c = 0; c < m.columns(); ++c) std::printf(" %7zu", m.count(r, c));
        std::printf("\n");
    }
}

// Thresholds as classify takes them, in the plugin's unit.
bool parseSweep(const QString& text, double& from, double& to, double& step, const std::string& unit) {
    const QStringList parts = text.split(':');
    return parts.size() == 3 && parseThreshold(parts[0], unit, from) && parseThreshold(parts[1], unit, to) &&
           parseThreshold(parts[2], unit, step) && step > 0 && to >= from && (to - from) / step <= 100000;
}

// The sweep as a PNG: y from 0 (bottom) to 1 (top) with a grey line every 0.1, x from FROM to TO; OA in
// blue, kappa in green, the unknown fraction in orange. No text: GDAL has no fonts, the table has the
// numbers.
void writeSweepPlot(const std::vector<std::array<double, 4>>& rows, const std::string& path) {
    constexpr int kWidth = 640, kHeight = 400, kMargin = 20;
    RgbImage image;
    image.width = kWidth;
    image.height = kHeight;
    image.rgb.assign(static_cast<std::size_t>(kWidth) * kHeight * 3, 255);
    const auto put = [&](int x, int y, std::array<std::uint8_t, 3> colour) {
        if (x < 0 || y < 0 || x >= kWidth || y >= kHeight) return;
        std::copy(colour.begin(), colour.end(),
                  image.rgb.begin() + (static_cast<std::size_t>(y) * kWidth + x) * 3);
    };
    const int plotW = kWidth - 2 * kMargin, plotH = kHeight - 2 * kMargin;
    for (int k = 0; k <= 10; ++k)
        for (int x = kMargin; x <= kMargin + plotW; ++x)
            put(x, kMargin + plotH - k * plotH / 10,
                k == 0 ? std::array<std::uint8_t, 3>{0, 0, 0} : std::array<std::uint8_t, 3>{220, 220, 220});
    for (int y = kMargin; y <= kMargin + plotH; ++y) put(kMargin, y, {0, 0, 0});
    const double from = rows.front()[0], span = std::max(rows.back()[0] - from, 1e-300);
    const auto px = [&](double t) {
        return kMargin + static_cast<int>(std::lround((t - from) / span * plotW));
    };
    const auto py = [&](double v) { return kMargin + plotH - static_cast<int>(std::lround(v * plotH)); };
    const std::array<std::array<std::uint8_t, 3>, 3> colours{{{31, 119, 180}, {44, 160, 44}, {255, 127, 14}}};
    for (std::size_t series = 0; series < 3; ++series)
        for (std::size_t i = 0; i + 1 < rows.size(); ++i) {
            const double a = rows[i][series + 1], b = rows[i + 1][series + 1];
            if (std::isnan(a) || std::isnan(b)) continue;
            const int x0 = px(rows[i][0]), y0 = py(a), x1 = px(rows[i + 1][0]), y1 = py(b);
            const int n = std::max({std::abs(x1 - x0), std::abs(y1 - y0), 1});
            for (int k = 0; k <= n; ++k) {
                const int x = x0 + (x1 - x0) * k / n, y = y0 + (y1 - y0) * k / n;
                for (int d = 0; d < 4; ++d) put(x + d % 2, y + d / 2, colours[series]);  // 2 px thick
            }
        }
    writeRgbImage(image, path);
}

// What the reports call the classifier: the short name of a built-in ("sam"), the plugin id otherwise.
struct ClassifierChoice {
    std::string id;
    std::string name;  // PluginRegistry::shortName(id)
    const SpectralClassifier* classifier = nullptr;
};

int runSweep(const ClassifierChoice& choice, const Cube& cube, const LabelRaster& truth,
             const ReferenceEvaluationSettings& settings, double from, double to, double step, bool asJson,
             const QString& csvPath, const QString& plotPath) {
    const ClassificationResult result = classifyWithClassMeans(*choice.classifier, cube, truth, settings);
    const std::vector<SweepRow> sweep =
        thresholdSweep(result, truth.labels, sweepThresholds(from, to, step), settings.ignoreTruth);
    QJsonArray rows;
    std::vector<std::array<double, 4>> plotRows;
    if (!asJson)
        std::printf("%s, class-mean references\n%12s %9s %9s %9s\n", choice.name.c_str(), "threshold", "OA",
                    "kappa", "unknown");
    for (const SweepRow& row : sweep) {
        if (asJson)
            rows.append(QJsonObject{{"threshold", row.threshold},
                                    {"overall_accuracy", jsonNumber(row.overallAccuracy)},
                                    {"kappa", jsonNumber(row.kappa)},
                                    {"unknown_fraction", jsonNumber(row.unknownFraction)}});
        else
            std::printf("%12.6g %9.3f %9.3f %9.3f\n", row.threshold, row.overallAccuracy, row.kappa,
                        row.unknownFraction);
        plotRows.push_back({row.threshold, row.overallAccuracy, row.kappa, row.unknownFraction});
    }
    if (asJson)
        std::printf("%s", QJsonDocument(QJsonObject{{"measure", QString::fromStdString(choice.name)},
                                                    {"classifier", QString::fromStdString(choice.id)},
                                                    {"sweep", rows}})
                              .toJson(QJsonDocument::Indented)
                              .constData());
    if (!csvPath.isEmpty()) writeFileAtomically(pathArgument(csvPath), thresholdSweepCsv(sweep));
    if (!plotPath.isEmpty()) writeSweepPlot(plotRows, pathArgument(plotPath));
    return kExitOk;
}

void checkSameSize(const LabelRaster& a, const QString& aPath, const LabelRaster& b, const QString& bPath) {
    if (a.width != b.width || a.height != b.height)
        throw Error(pathArgument(aPath).string() + ": " + std::to_string(a.width) + " x " +
                    std::to_string(a.height) + " pixels, but the truth " + pathArgument(bPath).string() +
                    " is " + std::to_string(b.width) + " x " + std::to_string(b.height));
}

// The frame of the flight whose cube file is cubePath (evaluate --cube FILE --flight F).
const FlightFrame& frameOfCube(const Flight& flight, const std::filesystem::path& cubePath) {
    std::error_code ec;
    for (const FlightFrame& f : flight.frames)
        if (!f.sessionFrame && std::filesystem::equivalent(flight.cubePath(f), cubePath, ec)) return f;
    throwFileError(
        cubePath,
        "is not a frame of the flight " + flight.file.string() +
            (hasSessionFrames(flight) ? " (its frames are in a camera session: give --frame ID)" : ""));
}

// The frame of the flight with this id (evaluate --frame ID --flight F).
const FlightFrame& frameById(const Flight& flight, int id) {
    if (const FlightFrame* frame = flight.findFrame(id)) return *frame;
    throwFileError(flight.file, "the flight has no frame " + std::to_string(id));
}

// The cube as the pipeline classifies it: calibrated with its flight's calibration at its own exposure.
Cube calibratedFrame(const Flight& flight, const FlightFrame& frame, Cube cube, bool quiet) {
    if (!flight.radiometry.calibration) {
        if (!quiet) std::printf("the flight has no calibration: the cube is classified as stored\n");
        return cube;
    }
    const StoredCalibration& c = *flight.radiometry.calibration;
    if (!quiet)
        std::printf("calibrated (%s, frame %d%s)\n", calibrationMethodName(c.method), frame.id,
                    frame.integrationMs
                        ? (", " + QString::number(*frame.integrationMs).toStdString() + " ms").c_str()
                        : "");
    return c.calibration.apply(cube, frame.integrationMs, frame.timeUtcMs);
}

}  // namespace

int runEvaluate(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Accuracy of a classification against a ground-truth raster: confusion matrix, overall accuracy, "
        "Cohen's kappa, per-class producer's/user's accuracy, F1 and IoU. Truth 0 (unlabelled) is excluded; "
        "pixels left unknown count as errors, in their own column. Either evaluate a label raster (--labels) "
        "or classify a cube against references taken from the truth (--cube).");
    parser.addOption({"labels", "A classification result (label raster with class names).", "file"});
    parser.addOption({"cube", "A cube to classify with references from the truth.", "file"});
    parser.addOption(
        {"truth",
         "The ground-truth label raster (0 = unlabelled; whole numbers stored as floats are read, "
         "NaN and the raster's no-data value count as unlabelled).",
         "file"});
    addTruthNamesOption(parser);
    parser.addOption({"flight",
                      "With --cube: the flight the cube is a frame of; its calibration (raw counts to "
                      "reflectance, at the frame's exposure) is applied first.",
                      "path"});
    parser.addOption({"frame",
                      "With --flight, instead of --cube: the flight's frame with this id, read from its cube "
                      "file or its camera session (Cuvis .cu3s, through sources.cuvis).",
                      "id"});
    addSourceOption(parser);  // the camera session's plugin settings, for --frame
    parser.addOption(
        {"ignore", "A further truth value to exclude (default 0: none besides 0).", "value", "0"});
    addClassifierOptions(parser);  // with --cube
    parser.addOption({"threshold",
                      "Largest accepted score, in the classifier plugin's threshold unit (SAM/SCM radians or "
                      "e.g. 14deg; SID nats; Euclidean data units). Default: no rejection.",
                      "t"});
    parser.addOption({"references",
                      "mean (class means of the truth) or one-pixel (one random labelled "
                      "pixel per class, repeated --draws times).",
                      "kind", "mean"});
    parser.addOption({"draws", "Draws for one-pixel references (default 25).", "n", "25"});
    parser.addOption({"seed", "Seed of the one-pixel draws (default 1).", "s", "1"});
    parser.addOption({"sweep",
                      "Print OA, kappa and the unknown fraction for thresholds FROM:TO:STEP "
                      "(class-mean references).",
                      "from:to:step"});
    parser.addOption({"plot",
                      "With --sweep: also write the sweep as a PNG (OA blue, kappa green, unknown "
                      "fraction orange; y 0..1, grid every 0.1).",
                      "file.png"});
    parser.addOption({"json", "Print the figures as JSON."});
    parser.addOption(
        {"csv", "Also write the per-class figures and confusion matrix (or the sweep) as CSV.", "file"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    if (!requireOption(parser, "truth", exitCode)) return exitCode;
    if (int(parser.isSet("labels")) + int(parser.isSet("cube")) + int(parser.isSet("frame")) != 1) {
        printError("evaluate wants one of --labels, --cube or --frame (with --flight)");
        return kExitUsage;
    }
    if (parser.isSet("frame") && !parser.isSet("flight")) {
        printError("--frame names a frame of the flight: give --flight too");
        return kExitUsage;
    }
    SourceOptions sessionOptions;
    if (!parseSourceOptions(parser, sessionOptions)) return kExitUsage;
    bool ok = false;
    ReferenceEvaluationSettings settings;
    settings.ignoreTruth = parser.value("ignore").toInt(&ok);
    if (!ok || settings.ignoreTruth < 0) {
        printError("--ignore wants a label value (a non-negative integer)");
        return kExitUsage;
    }
    const bool asJson = parser.isSet("json");
    const QString truthPath = parser.value("truth");
    const QString csvPath = parser.value("csv");
    RunFiles files;
    for (const char* option : {"labels", "cube", "truth", "truth-names"})
        if (parser.isSet(option)) files.addInput(pathOption(parser, option), std::string("--") + option);
    files.addOutput(pathArgument(csvPath), "--csv");
    files.addOutput(pathOption(parser, "plot"), "--plot", true);
    files.refuseOverlaps();
    StagedOutputs outputs;  // the CSV and the plot: both or neither

    if (parser.isSet("labels")) {
        for (const char* name : {"classifier", "measure", "threshold", "references", "draws", "seed", "sweep",
                                 "plot", "exclude-nm", "bands"})
            if (parser.isSet(name)) {
                printError(std::string("--") + name + " needs --cube or --frame, not --labels");
                return kExitUsage;
            }
        const QString labelsPath = parser.value("labels");
        const LabelRaster predicted = readLabelRaster(pathArgument(labelsPath));
        const LabelRaster truth = readTruthOption(parser);
        checkSameSize(predicted, labelsPath, truth, truthPath);
        ClassMatching matching;
        try {
            matching = matchClasses(predicted, truth, settings.ignoreTruth);
        } catch (const TruthNamesMissing& e) {
            throw Error(pathArgument(labelsPath).string() + " vs " + pathArgument(truthPath).string() + ": " +
                        e.what() + "; " + kTruthNamesHint);
        } catch (const Error& e) {
            throw Error(pathArgument(labelsPath).string() + " vs " + pathArgument(truthPath).string() + ": " +
                        e.what());
        }
        if (matching.matchedBy == MatchedBy::Id)
            std::fprintf(stderr, "note: neither raster has class names: the classes are matched by id\n");
        for (const std::string& name : matching.unmatchedTruth)
            std::fprintf(stderr, "note: no predicted class for the truth class \"%s\"\n", name.c_str());
        const ConfusionMatrix m(toTruthNumbering(predicted.labels, matching), truth.labels, matching.classes,
                                settings.ignoreTruth);
        if (asJson)
            std::printf("%s", QJsonDocument(reportJson(m)).toJson(QJsonDocument::Indented).constData());
        else
            printReport(m);
        if (!csvPath.isEmpty()) writeFileAtomically(pathArgument(csvPath), confusionReportCsv(m));
        outputs.commit();
        return kExitOk;
    }

    const PluginRegistry registry;
    const std::optional<std::string> classifierId = readClassifierOption(parser, registry);
    if (!classifierId) return kExitUsage;
    const ThresholdInfo& thresholdInfo = registry.classifierThreshold(*classifierId);
    if (parser.isSet("threshold") &&
        !readThresholdOption(parser, "threshold", thresholdInfo, settings.threshold))
        return kExitUsage;
    if (!readBandSelectionOptions(parser, settings.bandSelection)) return kExitUsage;
    const QString references = parser.value("references");
    if (references != "mean" && references != "one-pixel") {
        printError("--references is mean or one-pixel");
        return kExitUsage;
    }
    settings.draws = parser.value("draws").toInt(&ok);
    if (!ok || settings.draws < 1) {
        printError("--draws wants a positive integer");
        return kExitUsage;
    }
    settings.seed = parser.value("seed").toUInt(&ok);
    if (!ok) {
        printError("--seed wants a non-negative integer");
        return kExitUsage;
    }
    if (parser.isSet("plot") && !parser.isSet("sweep")) {
        printError("--plot needs --sweep");
        return kExitUsage;
    }
    double from = 0, to = 0, step = 0;
    if (parser.isSet("sweep")) {
        if (!parseSweep(parser.value("sweep"), from, to, step, thresholdInfo.unit)) {
            printError("--sweep wants FROM:TO:STEP, non-negative, FROM <= TO, STEP > 0");
            return kExitUsage;
        }
        if (references != "mean") {
            printError("--sweep works with --references mean");
            return kExitUsage;
        }
    }

    Cube cube;
    QString cubePath = parser.value("cube");
    if (parser.isSet("frame")) {
        const Flight flight = loadFlight(pathOption(parser, "flight"));
        const int id = parser.value("frame").toInt(&ok);
        if (!ok) {
            printError("--frame wants a frame id (a whole number)");
            return kExitUsage;
        }
        const FlightFrame& frame = frameById(flight, id);
        PluginSessionFrames sessions(registry, sessionOptions);
        cube = calibratedFrame(flight, frame, readFlightFrameCube(flight, frame, &sessions), asJson);
        cubePath = QString::fromStdString(flightFrameOrigin(flight, frame));  // how messages name it
    } else {
        cube = readCube(pathArgument(cubePath));
        if (parser.isSet("flight")) {
            const Flight flight = loadFlight(pathOption(parser, "flight"));
            cube =
                calibratedFrame(flight, frameOfCube(flight, pathArgument(cubePath)), std::move(cube), asJson);
        }
    }
    const LabelRaster truth = readTruthOption(parser);
    if (truth.width != cube.width() || truth.height != cube.height())
        throw Error(pathArgument(truthPath).string() + ": " + std::to_string(truth.width) + " x " +
                    std::to_string(truth.height) + " pixels, but the cube " +
                    pathArgument(cubePath).string() + " is " + std::to_string(cube.width()) + " x " +
                    std::to_string(cube.height()));
    noteBandsLeftOut(bandMaskFor(cube, settings.bandSelection));  // the evaluation takes the same mask
    // References come from the truth, so its ids are the classes; without names the report says so.
    const QString classMatching =
        hasClassNames(truth) ? "the truth's own classes" : "by id (the truth has no class names)";
    if (!asJson && !hasClassNames(truth))
        std::printf("classes matched by id: the truth has no class names; %s\n", kTruthNamesHint);
    const std::unique_ptr<SpectralClassifier> classifier = registry.createClassifier(*classifierId);
    const ClassifierChoice choice{*classifierId, PluginRegistry::shortName(*classifierId), classifier.get()};
    if (parser.isSet("sweep")) {
        const int code =
            runSweep(choice, cube, truth, settings, from, to, step, asJson, csvPath, parser.value("plot"));
        outputs.commit();
        if (parser.isSet("plot") && !asJson) std::printf("wrote %s\n", pathOption(parser, "plot").c_str());
        return code;
    }

    if (references == "mean") {
        const ConfusionMatrix m = evaluateClassMeans(*classifier, cube, truth, settings);
        if (asJson) {
            QJsonObject root = reportJson(m);
            root["measure"] = QString::fromStdString(choice.name);
            root["classifier"] = QString::fromStdString(choice.id);
            root["references"] = "mean";
            root["class_matching"] = classMatching;
            std::printf("%s", QJsonDocument(root).toJson(QJsonDocument::Indented).constData());
        } else {
            std::printf("%s, class-mean references, threshold %g\n", choice.name.c_str(), settings.threshold);
            printReport(m);
        }
        if (!csvPath.isEmpty()) writeFileAtomically(pathArgument(csvPath), confusionReportCsv(m));
        outputs.commit();
        return kExitOk;
    }

    const OnePixelEvaluation e = evaluateOnePixel(*classifier, cube, truth, settings);
    const ConfusionMatrix& median = e.draws[e.medianDraw];
    const auto spreadJson = [](const Spread& s) {
        return QJsonObject{{"min", s.min}, {"q1", s.q1}, {"median", s.median}, {"q3", s.q3}, {"max", s.max}};
    };
    if (asJson) {
        // The figures of the median draw (by OA), with OA and kappa replaced by the medians over all draws.
        QJsonObject root = reportJson(median);
        root["measure"] = QString::fromStdString(choice.name);
        root["classifier"] = QString::fromStdString(choice.id);
        root["references"] = "one-pixel";
        root["class_matching"] = classMatching;
        root["draws"] = settings.draws;
        root["seed"] = static_cast<qint64>(settings.seed);
        root["median_draw"] = static_cast<qint64>(e.medianDraw);
        root["overall_accuracy"] = e.overallAccuracy.median;
        root["kappa"] = e.kappa.median;
        root["overall_accuracy_spread"] = spreadJson(e.overallAccuracy);
        root["kappa_spread"] = spreadJson(e.kappa);
        QJsonArray perDraw;
        for (const ConfusionMatrix& m : e.draws)
            perDraw.append(QJsonObject{{"overall_accuracy", jsonNumber(m.overallAccuracy())},
                                       {"kappa", jsonNumber(m.kappa())}});
        root["per_draw"] = perDraw;
        std::printf("%s", QJsonDocument(root).toJson(QJsonDocument::Indented).constData());
    } else {
        std::printf("%s, one random labelled pixel per class, %d draws (seed %u), threshold %g\n",
                    choice.name.c_str(), settings.draws, settings.seed, settings.threshold);
        std::printf("%-18s %7s %7s %7s %7s %7s\n", "", "min", "q1", "median", "q3", "max");
        for (const auto& [label, s] : {std::pair{"overall accuracy", e.overallAccuracy}, {"kappa", e.kappa}})
            std::printf("%-18s %7.3f %7.3f %7.3f %7.3f %7.3f\n", label, s.min, s.q1, s.median, s.q3, s.max);
        std::printf("\nthe median draw (#%zu):\n", e.medianDraw + 1);
        printReport(median);
    }
    if (!csvPath.isEmpty()) writeFileAtomically(pathArgument(csvPath), confusionReportCsv(median));
    outputs.commit();
    return kExitOk;
}

}  // namespace spectramap::cli
