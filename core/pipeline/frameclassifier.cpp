#include "pipeline/frameclassifier.h"

#include "calibrate/radiometriccalibration.h"
#include "classify/libraryreferences.h"
#include "plugin/pluginregistry.h"
#include "util/error.h"
#include "util/feedback.h"

namespace spectramap {

FrameClassifier::FrameClassifier(const PluginRegistry& registry, const ClassifyOptions& options)
    : classifier_(registry.createClassifier(options.classifierId)),
      classThresholds_(options.classThresholds),
      bandSelection_(options.bandSelection) {
    settings_.threads = options.threads;
    settings_.threshold =
        options.threshold.value_or(registry.classifierThreshold(options.classifierId).defaultValue);
}

FrameClassifier::~FrameClassifier() = default;
FrameClassifier::FrameClassifier(FrameClassifier&&) noexcept = default;
FrameClassifier& FrameClassifier::operator=(FrameClassifier&&) noexcept = default;

bool FrameClassifier::foldsCalibration() const {
    return classifier_->takesInputAffine();
}

ClassificationResult FrameClassifier::classify(const Cube& cube, const SpectralLibrary& library,
                                               Feedback* feedback, const BandAffine* calibration) const {
    if (cube.empty()) throw Error("no cube to classify");
    if (library.empty()) throw Error("the library has no classes");
    const BandMask mask = bandMaskFor(cube, bandSelection_);
    if (!mask.allKept()) {
        // A copy of the kept bands, so the kernels keep their contiguous rows: one pass over the cube, made
        // only where a band is left out.
        const Cube kept = keepBands(cube, mask, settings_.threads);
        const BandAffine keptCalibration = calibration ? keepBands(*calibration, mask) : BandAffine{};
        return classifyAllBands(kept, library, feedback, calibration ? &keptCalibration : nullptr);
    }
    return classifyAllBands(cube, library, feedback, calibration);
}

ClassificationResult FrameClassifier::classifyAllBands(const Cube& cube, const SpectralLibrary& library,
                                                       Feedback* feedback,
                                                       const BandAffine* calibration) const {
    std::vector<ClassReference> references = referencesForCube(library, cube);
    applyClassThresholds(references, classThresholds_);
    if (calibration && calibration->bands() != cube.bands())
        throw Error("the calibration has " + std::to_string(calibration->bands()) + " bands, the cube " +
                    std::to_string(cube.bands()));
    if (!calibration) return finish(classifier_->classify(cube, references, settings_, feedback), feedback);
    if (!classifier_->takesInputAffine()) {
        const Cube calibrated = applyBandAffine(cube, *calibration);
        return finish(classifier_->classify(calibrated, references, settings_, feedback), feedback);
    }
    ClassifierSettings settings = settings_;
    settings.inputAffine = *calibration;
    return finish(classifier_->classify(cube, references, settings, feedback), feedback);
}

ClassificationResult FrameClassifier::finish(ClassificationResult result, Feedback* feedback) {
    throwIfCanceled(feedback);
    return result;
}

}  // namespace spectramap
