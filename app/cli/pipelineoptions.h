#pragma once
// The pipeline options `process` and `live` share: classifier, threshold, area filter, approximation,
// heading reference and threads, declared and read in one place.
#include <QCommandLineParser>

#include "pipeline/pipelineoptions.h"
#include "segment/approximationchoice.h"

namespace spectramap {
class PluginRegistry;
}

namespace spectramap::cli {

void addPipelineOptions(QCommandLineParser& parser);
// --approx thickness|dp|none (process, live, vectorize). The read prints the problem and returns nullopt for a
// name that is no choice.
void addApproximationOption(QCommandLineParser& parser);
std::optional<ApproximationChoice> readApproximationOption(const QCommandLineParser& parser);
// Everything but the classifier and its threshold (read once the registry is loaded). Prints the problem
// and returns false on a bad value.
bool readPipelineOptions(const QCommandLineParser& parser, PipelineOptions& options);
// --classifier / --measure, and --threshold in that plugin's unit. Prints the problem and returns false on a
// bad value.
bool readPipelineClassifier(const QCommandLineParser& parser, const PluginRegistry& registry,
                            PipelineOptions& options);

}  // namespace spectramap::cli
