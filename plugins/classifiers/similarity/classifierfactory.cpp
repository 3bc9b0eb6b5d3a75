#include "similarity/classifierfactory.h"

#include "similarity/similarityclassifier.h"

namespace spectramap {

std::unique_ptr<SpectralClassifier> makeClassifier(SimilarityMeasure measure) {
    return std::make_unique<SimilarityClassifier>(measure);
}

}  // namespace spectramap
