#pragma once
// The normalised Chebyshev distance: each spectrum divided by its mean (so illumination scale cancels), then
// the largest band-wise absolute difference, in percent. A plain class: the plugin only creates it, and it
// could be unit-tested without loading anything.
#include <string>
#include <vector>

#include "classify/spectralclassifier.h"

namespace chebyshev {

// 100 * max_b |pixel_b / mean(pixel) - reference_b / mean(reference)|; NaN when the pixel's mean is not
// positive or a value is not finite.
double normalisedChebyshevPercent(const std::vector<double>& pixel,
                                  const std::vector<double>& unitMeanReference);

class ChebyshevClassifier : public spectramap::SpectralClassifier {
  public:
    spectramap::ClassificationResult classify(const spectramap::Cube& cube,
                                              const std::vector<spectramap::ClassReference>& references,
                                              const spectramap::ClassifierSettings& settings,
                                              spectramap::Feedback* feedback = nullptr) const override;
    std::string implementation() const override { return "scalar"; }
};

}  // namespace chebyshev
