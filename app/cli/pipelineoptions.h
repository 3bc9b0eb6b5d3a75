#pragma once
// The pipeline options `process` and `live` share: measure, threshold, area filter, approximation,
// heading reference and threads, declared and read in one place.
#include <QCommandLineParser>

#include "pipeline/flightprocessor.h"

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::cli {

void addPipelineOptions(QCommandLineParser& parser);
// Everything but the threshold (its unit comes from the plugin, read after the registry is loaded). Prints
// the problem and returns false on a bad value.
bool readPipelineOptions(const QCommandLineParser& parser, ProcessOptions& options);
// --threshold in the unit of the plugin for options.measure (after readPipelineOptions). Prints the problem
// and returns false on a bad value.
bool readPipelineThreshold(const QCommandLineParser& parser, const PluginRegistry& registry,
                           ProcessOptions& options);

}  // namespace spectramap::cli
