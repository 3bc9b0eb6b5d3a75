#pragma once
// The pipeline's first stage: a classifier plugin with its settings, run on one cube against a library's
// references (put on the cube's bands; each class with its own threshold where it has one). Used by every
// path that classifies a frame: the map stage (FrameProcessor) and the workstation's shown frame.
#include <memory>

#include "classify/spectralclassifier.h"
#include "pipeline/pipelineoptions.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

class Feedback;
class PluginRegistry;

class FrameClassifier {
  public:
    // Creates the classifier from the registry's plugin for options.classifierId (throws Error when it is
    // missing); the threshold defaults to the plugin's.
    FrameClassifier(const PluginRegistry& registry, const ClassifyOptions& options);
    ~FrameClassifier();
    FrameClassifier(FrameClassifier&&) noexcept;
    FrameClassifier& operator=(FrameClassifier&&) noexcept;

    double thresholdUsed() const { return settings_.threshold; }

    // Compares over the cube's kept bands only (bandMaskFor with the options' band selection): the cube, the
    // references and the calibration are compacted to them first where a band is left out.
    // Throws Error for a library that does not fit the cube; Canceled when feedback is canceled.
    // calibration: the frame's raw-to-reflectance map (RadiometricCalibration::affineFor), applied first:
    // folded into the classifier where it takes one (takesInputAffine), as a pass over the cube otherwise.
    ClassificationResult classify(const Cube& cube, const SpectralLibrary& library, Feedback* feedback = nullptr,
                                  const BandAffine* calibration = nullptr) const;
    // Whether the classifier takes the calibration itself (no pass over the cube).
    bool foldsCalibration() const;

  private:
    ClassificationResult classifyAllBands(const Cube& cube, const SpectralLibrary& library,
                                          Feedback* feedback, const BandAffine* calibration) const;
    static ClassificationResult finish(ClassificationResult result, Feedback* feedback);

    std::unique_ptr<SpectralClassifier> classifier_;
    ClassifierSettings settings_;
    std::map<int, double> classThresholds_;
    BandSelection bandSelection_;
};

}  // namespace spectramap
