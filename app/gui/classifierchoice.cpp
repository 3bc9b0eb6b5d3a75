#include "classifierchoice.h"

#include <QCoreApplication>

#include <algorithm>
#include <cctype>
#include <optional>

#include "classify/spectralclassifier.h"
#include "pipeline/flightprocessor.h"
#include "plugin/pluginmetadata.h"
#include "plugin/pluginregistry.h"
#include "util/error.h"

namespace spectramap::gui {

namespace {
// The enum's only use in the workstation (delete with it).
std::optional<SimilarityMeasure> measureOfClassifier(const std::string& id) {
    for (SimilarityMeasure m : {SimilarityMeasure::Sam, SimilarityMeasure::Sid, SimilarityMeasure::Scm,
                                SimilarityMeasure::Euclidean})
        if (PluginRegistry::classifierIdFor(m) == id) return m;
    return std::nullopt;
}
}  // namespace

void setMappingClassifier(ProcessOptions& options, const std::string& pluginId) {
    const std::optional<SimilarityMeasure> measure = measureOfClassifier(pluginId);
    if (!measure)
        throw Error(QCoreApplication::translate("spectramap::gui::MainWindow",
                                                "The map pipeline cannot use the classifier plugin '%1' yet: "
                                                "choose SAM, SID, SCM or Euclidean to map")
                        .arg(QString::fromStdString(pluginId))
                        .toStdString());
    options.measure = *measure;
}

std::string classifierIdOfSessionName(const std::string& name) {
    if (isValidPluginId(name)) return name;
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return "classifiers." + lower;
}

}  // namespace spectramap::gui
