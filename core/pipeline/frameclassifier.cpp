#include "pipeline/frameclassifier.h"

#include "classify/libraryreferences.h"
#include "plugin/pluginregistry.h"
#include "util/error.h"
#include "util/feedback.h"

namespace spectramap {

FrameClassifier::FrameClassifier(const PluginRegistry& registry, const ClassifyOptions& options)
    : classifier_(registry.createClassifier(options.classifierId)),
      classThresholds_(options.classThresholds) {
    settings_.threads = options.threads;
    settings_.threshold =
        options.threshold.value_or(registry.classifierThreshold(options.classifierId).defaultValue);
}

FrameClassifier::~FrameClassifier() = default;
FrameClassifier::FrameClassifier(FrameClassifier&&) noexcept = default;
FrameClassifier& FrameClassifier::operator=(FrameClassifier&&) noexcept = default;

ClassificationResult FrameClassifier::classify(const Cube& cube, const SpectralLibrary& library,
                                               Feedback* feedback) const {
    if (cube.empty()) throw Error("no cube to classify");
    if (library.empty()) throw Error("the library has no classes");
    std::vector<ClassReference> references = referencesForCube(library, cube);
    applyClassThresholds(references, classThresholds_);
    ClassificationResult result = classifier_->classify(cube, references, settings_, feedback);
    throwIfCanceled(feedback);
    return result;
}

}  // namespace spectramap
