#include "classifieroption.h"

#include <cstdio>
#include <map>

#include "cliparser.h"
#include "plugin/pluginregistry.h"
#include "util/error.h"

namespace spectramap::cli {

namespace {

// "classifiers.euclidean, classifiers.sam, ..." or the short names, for error messages.
std::string loadedClassifiers(const PluginRegistry& registry, bool shortNames) {
    std::string text;
    for (const std::string& id : registry.loadedIds("classifier"))
        text += (text.empty() ? "" : ", ") + (shortNames ? PluginRegistry::shortName(id) : id);
    return text.empty() ? "none" : text;
}

std::optional<std::string> resolve(const std::string& name, const PluginRegistry& registry, bool alias,
                                   const std::string& option) {
    if (auto id = registry.findClassifier(name)) return id;
    printError(std::string(alias ? "unknown measure \"" : "no classifier plugin \"") + name + "\" for " +
               option + " (loaded: " + loadedClassifiers(registry, alias) + ")");
    return std::nullopt;
}

}  // namespace

void addClassifierOptions(QCommandLineParser& parser) {
    parser.addOption({"classifier",
                      "The classifier plugin's id (see `spectramap-cli plugins`; default classifiers.sam).",
                      "id"});
    parser.addOption(
        {"measure", "Short for --classifier classifiers.NAME: sam, sid, scm, euclidean, ...", "name"});
    parser.addOption({"exclude-nm",
                      "Wavelength ranges in nm to leave out of every comparison, e.g. 1340-1460,1790-1960 "
                      "(bands the header's bbl marks bad and bands without data in any pixel are always "
                      "left out).",
                      "ranges"});
    parser.addOption(
        {"bands",
         "The band numbers to compare over, counted from 1 as ENVI and GDAL do, e.g. 1-120,135-218 "
         "(default: every band; the cube's bad and empty bands are left out all the same).",
         "ranges"});
}

bool readBandSelectionOptions(const QCommandLineParser& parser, BandSelection& selection) {
    try {
        if (parser.isSet("exclude-nm"))
            selection.excludeNm = parseNmRanges(parser.value("exclude-nm").toStdString());
    } catch (const Error& e) {
        printError(std::string("--exclude-nm: ") + e.what());
        return false;
    }
    try {
        if (parser.isSet("bands")) selection.useBands = parseBandRanges(parser.value("bands").toStdString());
    } catch (const Error& e) {
        printError(std::string("--bands: ") + e.what());
        return false;
    }
    return true;
}

void noteBandsLeftOut(const BandMask& mask) {
    if (mask.allKept()) return;
    std::map<BandUse, int> counts;
    for (int b = 0; b < mask.bands(); ++b)
        if (!mask.kept(b)) ++counts[mask.use(b)];
    std::string why;
    for (const auto& [use, n] : counts)
        why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + bandUseName(use);
    std::fprintf(stderr, "note: %d of %d bands left out (%s); compared over the other %d\n",
                 mask.bands() - mask.keptCount(), mask.bands(), why.c_str(), mask.keptCount());
}

std::optional<std::string> readClassifierOption(const QCommandLineParser& parser,
                                                const PluginRegistry& registry) {
    if (parser.isSet("classifier") && parser.isSet("measure")) {
        printError("give --classifier or --measure, not both");
        return std::nullopt;
    }
    if (parser.isSet("measure"))
        return resolve(parser.value("measure").toStdString(), registry, true, "--measure");
    return resolve(
        parser.isSet("classifier") ? parser.value("classifier").toStdString() : kDefaultClassifierId,
        registry, false, "--classifier");
}

std::optional<std::vector<std::string>> readClassifierList(const QString& list,
                                                           const PluginRegistry& registry,
                                                           const std::string& option) {
    std::vector<std::string> ids;
    for (const QString& name : list.split(',', Qt::SkipEmptyParts)) {
        const auto id = resolve(name.trimmed().toStdString(), registry, option == "--measures", option);
        if (!id) return std::nullopt;
        ids.push_back(*id);
    }
    if (ids.empty()) {
        printError(option + " names no classifier");
        return std::nullopt;
    }
    return ids;
}

bool readThresholdOption(const QCommandLineParser& parser, const QString& option, const ThresholdInfo& info,
                         double& value) {
    if (parseThreshold(parser.value(option), info.unit, value)) return true;
    printError("--" + option.toStdString() + " wants a non-negative number in " + info.unit +
               (info.unit == "rad" ? " (or degrees with a deg suffix)" : ""));
    return false;
}

}  // namespace spectramap::cli
