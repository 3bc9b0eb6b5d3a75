#pragma once
// The plain double-precision definition of every measure, pixel by pixel: the oracle the optimised classifier
// is tested against (and a readable statement of the formulas). Slow on purpose. Test support: not in the
// product.
#include <span>

#include "similarity/similaritymeasure.h"

namespace spectramap {

// Score of one spectrum against one reference, natural units (see spectralclassifier.h); NaN when undefined
// (zero or constant spectrum, non-finite samples).
double referenceScore(SimilarityMeasure measure, std::span<const double> pixel,
                      std::span<const double> reference, bool euclideanUnitNorm = false);

ClassificationResult classifyReference(SimilarityMeasure measure, const Cube& cube,
                                       const std::vector<ClassReference>& references,
                                       const ClassifierSettings& settings);

}  // namespace spectramap
