#pragma once
// One-shot accuracy of a classifier on a labelled scene: references taken from the truth itself, either the
// class means or (the paper's workflow) one random labelled pixel per class, repeated over seeded draws.
#include <cstdint>
#include <limits>
#include <vector>

#include "classify/spectralclassifier.h"
#include "cube/cube.h"
#include "cube/labelraster.h"
#include "evaluate/confusionmatrix.h"
#include "spectral/bandmask.h"

namespace spectramap {

// The classifier comes from a plugin (PluginRegistry::createClassifier); the threshold is in its unit.
struct ReferenceEvaluationSettings {
    double threshold = std::numeric_limits<double>::infinity();  // +inf: no rejection
    int ignoreTruth = 0;
    int draws = 25;          // one-pixel only
    std::uint32_t seed = 1;  // one-pixel only: std::mt19937 seed
    // Left out besides the cube's bad and empty bands: references and scores use the kept bands only.
    BandSelection bandSelection;
};

// Every evaluation compares over the cube's kept bands (bandMaskFor with settings.bandSelection): the class
// means, the drawn pixels and the scores alike.

// Class-mean references (libraryFromLabels), classified and compared with the truth.
ConfusionMatrix evaluateClassMeans(const SpectralClassifier& classifier, const Cube& cube,
                                   const LabelRaster& truth, const ReferenceEvaluationSettings& settings);

// The class-mean classification's best scores and labels (truth numbering), for a threshold sweep.
ClassificationResult classifyWithClassMeans(const SpectralClassifier& classifier, const Cube& cube,
                                            const LabelRaster& truth,
                                            const ReferenceEvaluationSettings& settings);
// `result` with every pixel whose best score exceeds `threshold` set to unknown.
std::vector<std::uint16_t> labelsAtThreshold(const ClassificationResult& result, double threshold);

struct Spread {
    double min = 0, q1 = 0, median = 0, q3 = 0, max = 0;
};
Spread spreadOf(std::vector<double> values);  // quartiles by linear interpolation (numpy's default)

struct OnePixelEvaluation {
    std::vector<ConfusionMatrix> draws;  // one per draw, in draw order
    Spread overallAccuracy;
    Spread kappa;
    std::size_t medianDraw = 0;  // the draw whose overall accuracy is the (lower) median
};

// Each draw: one uniformly chosen labelled pixel with a valid spectrum per truth class as that class's
// reference. Throws Error when a class has no such pixel or draws < 1.
OnePixelEvaluation evaluateOnePixel(const SpectralClassifier& classifier, const Cube& cube,
                                    const LabelRaster& truth, const ReferenceEvaluationSettings& settings);

}  // namespace spectramap
