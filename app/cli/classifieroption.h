#pragma once
// How every command that classifies names its classifier: --classifier ID (a classifier plugin's id) or the
// short alias --measure NAME (the id's last part: "sam" for "classifiers.sam"), and its --threshold, whose
// unit comes from the plugin's metadata. Declared and read in one place.
#include <QCommandLineParser>

#include <optional>
#include <string>
#include <vector>

#include "spectral/bandmask.h"

namespace spectramap {
class PluginRegistry;
struct ThresholdInfo;
}  // namespace spectramap

namespace spectramap::cli {

inline constexpr const char* kDefaultClassifierId = "classifiers.sam";

// --classifier and --measure (and no --threshold: its help text differs by command), --exclude-nm and
// --bands.
void addClassifierOptions(QCommandLineParser& parser);
// --exclude-nm FROM-TO,... (wavelengths) and --bands FIRST-LAST,... (band numbers to use): left out besides
// the cube's bad bands. Prints the problem and returns false on a bad value; an option not given keeps
// `selection`'s.
bool readBandSelectionOptions(const QCommandLineParser& parser, BandSelection& selection);
// One line on stderr saying how many bands the mask leaves out and why; nothing when it keeps all.
void noteBandsLeftOut(const BandMask& mask);
// The loaded classifier plugin the options name (default classifiers.sam). Prints the problem (naming the
// loaded classifiers) and returns nullopt when both options are given or no such plugin is loaded.
std::optional<std::string> readClassifierOption(const QCommandLineParser& parser,
                                                const PluginRegistry& registry);
// A comma-separated list of classifier ids or short names, each resolved as above; nullopt (printed) when
// one is unknown.
std::optional<std::vector<std::string>> readClassifierList(const QString& list,
                                                           const PluginRegistry& registry,
                                                           const std::string& option);
// The value of a threshold option in the plugin's unit ("14deg" where the unit is radians). Prints the
// problem and returns false on a bad value.
bool readThresholdOption(const QCommandLineParser& parser, const QString& option, const ThresholdInfo& info,
                         double& value);

}  // namespace spectramap::cli
