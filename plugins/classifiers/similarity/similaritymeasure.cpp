#include <algorithm>
#include <cctype>

#include "similarity/similaritymeasure.h"

#include "classify/referenceset.h"
#include "util/error.h"

namespace spectramap {

std::string measureName(SimilarityMeasure measure) {
    switch (measure) {
        case SimilarityMeasure::Sam:
            return "sam";
        case SimilarityMeasure::Sid:
            return "sid";
        case SimilarityMeasure::Scm:
            return "scm";
        case SimilarityMeasure::Euclidean:
            return "euclidean";
    }
    return "sam";
}

std::optional<SimilarityMeasure> measureFromName(const std::string& name) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    for (auto m : {SimilarityMeasure::Sam, SimilarityMeasure::Sid, SimilarityMeasure::Scm,
                   SimilarityMeasure::Euclidean})
        if (measureName(m) == lower) return m;
    return std::nullopt;
}

std::vector<ClassReference> sortedValidatedReferences(SimilarityMeasure measure, const Cube& cube,
                                                      const std::vector<ClassReference>& references) {
    std::vector<ClassReference> sorted = sortedValidatedReferences(cube, references);
    for (const ClassReference& ref : sorted) {
        const auto [lo, hi] = std::minmax_element(ref.spectrum.begin(), ref.spectrum.end());
        if (measure == SimilarityMeasure::Scm && *lo == *hi)
            throw Error(referenceLabel(ref) + " is constant: its correlation with any spectrum is undefined");
        if (measure != SimilarityMeasure::Euclidean && *lo == 0 && *hi == 0)
            throw Error(referenceLabel(ref) + " is all zero");
    }
    return sorted;
}

}  // namespace spectramap
