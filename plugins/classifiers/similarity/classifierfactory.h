#pragma once
#include <memory>

#include "similarity/similaritymeasure.h"

namespace spectramap {

// The optimised classifier for a measure, on the best instruction set this CPU supports.
std::unique_ptr<SpectralClassifier> makeClassifier(SimilarityMeasure measure);

}  // namespace spectramap
