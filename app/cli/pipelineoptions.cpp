#include "pipelineoptions.h"

#include "classifieroption.h"
#include "cliparser.h"
#include "plugin/pluginregistry.h"

namespace spectramap::cli {

void addPipelineOptions(QCommandLineParser& parser) {
    addClassifierOptions(parser);
    parser.addOption({"threshold",
                      "Largest accepted score, in the classifier plugin's threshold unit (or e.g. 14deg "
                      "where it is radians). Default: the plugin's.",
                      "t"});
    parser.addOption({"majority-px",
                      "Before the area filter, each pixel takes the most frequent label of the K x K window "
                      "(ENVI's majority analysis); K odd, 0: off.",
                      "K", "0"});
    parser.addOption({"min-area-m2", "Absorb regions smaller than this ground area.", "m2", "0"});
    addApproximationOption(parser);
    parser.addOption({"tolerance-px", "Approximation tolerance in pixels.", "px", "2"});
    parser.addOption(
        {"heading-north",
         "What the headings are measured from: true (telemetry; meridian convergence applied) or grid "
         "(UTM grid north: headings already measured on the map grid). The demo flight records true north.",
         "ref", "true"});
    parser.addOption({"threads", "Classification threads (default: one per core).", "n", "0"});
}

bool readPipelineOptions(const QCommandLineParser& parser, PipelineOptions& options) {
    SegmentOptions& segment = options.segment;
    if (!parseNumberOption(parser, "min-area-m2", segment.minAreaM2) ||
        !parseNumberOption(parser, "tolerance-px", segment.tolerancePx))
        return false;
    if (segment.minAreaM2 < 0 || segment.tolerancePx < 0) {
        printError("--min-area-m2 and --tolerance-px cannot be negative");
        return false;
    }
    bool ok = false;
    segment.majorityPx = parser.value("majority-px").toInt(&ok);
    if (!ok || segment.majorityPx < 0 || (segment.majorityPx > 1 && segment.majorityPx % 2 == 0)) {
        printError("--majority-px wants an odd window size such as 3 or 5 (0: off)");
        return false;
    }
    const auto approximation = readApproximationOption(parser);
    if (!approximation) return false;
    segment.approximation = *approximation;
    const QString north = parser.value("heading-north");
    if (north != "true" && north != "grid") {
        printError("--heading-north is true or grid");
        return false;
    }
    options.headingReference = north == "grid" ? HeadingReference::GridNorth : HeadingReference::TrueNorth;
    options.classify.threads = parser.value("threads").toInt();
    return true;
}

void addApproximationOption(QCommandLineParser& parser) {
    parser.addOption({"approx",
                      "Polygon approximation: thickness (the paper's), dp (Douglas-Peucker) or none.",
                      "method", "thickness"});
}

std::optional<ApproximationChoice> readApproximationOption(const QCommandLineParser& parser) {
    const auto choice = approximationChoiceFromName(parser.value("approx").toStdString());
    if (!choice) printError("--approx is thickness, dp or none");
    return choice;
}

bool readPipelineClassifier(const QCommandLineParser& parser, const PluginRegistry& registry,
                            PipelineOptions& options) {
    const std::optional<std::string> id = readClassifierOption(parser, registry);
    if (!id) return false;
    options.classify.classifierId = *id;
    if (!readBandSelectionOptions(parser, options.classify.bandSelection)) return false;
    if (!parser.isSet("threshold")) return true;
    double value = 0;
    if (!readThresholdOption(parser, "threshold", registry.classifierThreshold(*id), value)) return false;
    options.classify.threshold = value;
    return true;
}

}  // namespace spectramap::cli
