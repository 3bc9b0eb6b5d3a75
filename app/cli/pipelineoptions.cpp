#include "pipelineoptions.h"

#include "classify/spectralclassifier.h"
#include "cliparser.h"
#include "plugin/pluginregistry.h"

namespace spectramap::cli {

void addPipelineOptions(QCommandLineParser& parser) {
    parser.addOption({"measure", "sam, sid, scm or euclidean.", "name", "sam"});
    parser.addOption(
        {"threshold", "Largest accepted score (measure units, or e.g. 14deg). Default: the plugin's.", "t"});
    parser.addOption({"min-area-m2", "Absorb regions smaller than this ground area.", "m2", "0"});
    parser.addOption({"approx", "Polygon approximation: thickness, dp or none.", "method", "thickness"});
    parser.addOption({"tolerance-px", "Approximation tolerance in pixels.", "px", "2"});
    parser.addOption(
        {"heading-north",
         "What the headings are measured from: true (telemetry; meridian convergence applied) or grid "
         "(UTM grid north: headings already measured on the map grid). The demo flight records true north.",
         "ref", "true"});
    parser.addOption({"threads", "Classification threads (default: one per core).", "n", "0"});
}

bool readPipelineOptions(const QCommandLineParser& parser, ProcessOptions& options) {
    const auto measure = measureFromName(parser.value("measure").toStdString());
    if (!measure) {
        printError("unknown measure \"" + parser.value("measure").toStdString() +
                   "\" (sam, sid, scm, euclidean)");
        return false;
    }
    options.measure = *measure;
    if (!parseNumberOption(parser, "min-area-m2", options.minAreaM2) ||
        !parseNumberOption(parser, "tolerance-px", options.tolerancePx))
        return false;
    if (options.minAreaM2 < 0 || options.tolerancePx < 0) {
        printError("--min-area-m2 and --tolerance-px cannot be negative");
        return false;
    }
    const QString method = parser.value("approx");
    if (method == "thickness") {
        options.approximation = ApproximationMethod::Thickness;
    } else if (method == "dp") {
        options.approximation = ApproximationMethod::DouglasPeucker;
    } else if (method == "none") {
        options.approximation.reset();
    } else {
        printError("--approx is thickness, dp or none");
        return false;
    }
    const QString north = parser.value("heading-north");
    if (north != "true" && north != "grid") {
        printError("--heading-north is true or grid");
        return false;
    }
    options.headingReference = north == "grid" ? HeadingReference::GridNorth : HeadingReference::TrueNorth;
    options.threads = parser.value("threads").toInt();
    return true;
}

bool readPipelineThreshold(const QCommandLineParser& parser, const PluginRegistry& registry,
                           ProcessOptions& options) {
    if (!parser.isSet("threshold")) return true;
    const std::string& unit =
        registry.classifierThreshold(PluginRegistry::classifierIdFor(options.measure)).unit;
    double value = 0;
    if (!parseThreshold(parser.value("threshold"), unit, value)) {
        printError("--threshold wants a non-negative number in " + unit);
        return false;
    }
    options.threshold = value;
    return true;
}

}  // namespace spectramap::cli
