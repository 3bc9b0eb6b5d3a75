#pragma once
// Which truth class each classifier class is: the library (or a predicted raster's categories, or a map's
// class names) and the truth raster number their classes independently, so ids never say which classes
// agree. Classes are matched by name (case-insensitive, trimmed), by a mapping the user gave, or, where the
// references were made from the truth itself, by construction. Ids are taken as they are only when neither
// side has names, and the matching says so.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cube/labelraster.h"
#include "evaluate/confusionmatrix.h"
#include "spectral/spectrallibrary.h"
#include "util/error.h"

namespace spectramap {

enum class MatchedBy {
    Name,         // the classifier's class names found among the truth's
    Hand,         // a mapping truth value -> classifier class the user chose
    TruthItself,  // references built from the truth (class means, picked pixels): their ids are its values
    Id,           // neither side has names: the ids are all there is
};
// "by name", "by hand", ... for the figures and reports.
std::string matchedByText(MatchedBy how);

struct ClassMatching {
    std::map<int, int> truthValueOf;          // classifier class id -> truth value
    std::vector<EvaluationClass> classes;     // the evaluation classes, truth numbering and truth names
    std::vector<std::string> unmatchedTruth;  // truth classes no classifier class matched (never predicted)
    MatchedBy matchedBy = MatchedBy::Name;
};

// The truth has no class names but the classifier's classes have: only a mapping by hand can say which is
// which (the message lists both sides).
class TruthNamesMissing : public Error {
  public:
    using Error::Error;
};

// `predicted`: the classifier's classes as {id, name} (value 0, "unknown", is skipped). Truth categories
// with value 0 or `ignoreTruth` are skipped. Throws Error listing both sides when a classifier class has no
// truth class of the same name or the classifier's classes have no names while the truth's have, and
// TruthNamesMissing when the truth has no names while the classifier's classes have.
ClassMatching matchClasses(const std::vector<EvaluationClass>& predicted,
                           const std::vector<LabelCategory>& truthCategories, int ignoreTruth = 0);
ClassMatching matchClasses(const SpectralLibrary& library, const LabelRaster& truth, int ignoreTruth = 0);
ClassMatching matchClasses(const LabelRaster& predicted, const LabelRaster& truth, int ignoreTruth = 0);

// The truth's classes: every named category and every value present (0 and `ignoreTruth` skipped), by
// value, named by the truth or "class N" where it has no name.
std::vector<EvaluationClass> truthClasses(const LabelRaster& truth, int ignoreTruth = 0);

// The user's mapping: `classifierOfTruth` gives each truth value the classifier class id it is (0: none of
// them; its pixels count as errors). Throws Error when a classifier class is chosen for two truth values, a
// truth value or class id is unknown, or a classifier class is left without a truth value (as matching by
// name refuses such a class).
ClassMatching matchClassesByHand(const std::vector<EvaluationClass>& predicted, const LabelRaster& truth,
                                 const std::map<int, int>& classifierOfTruth, int ignoreTruth = 0);
ClassMatching matchClassesByHand(const SpectralLibrary& library, const LabelRaster& truth,
                                 const std::map<int, int>& classifierOfTruth, int ignoreTruth = 0);

// References made from the truth (libraryFromLabels, a picked pixel per class) carry its values as ids.
ClassMatching matchTruthItself(const LabelRaster& truth, int ignoreTruth = 0);

// The predicted labels in the truth's numbering (0 stays unknown). Throws Error for a label value the
// matching does not know (where ids are taken as they are, a value without a category keeps its id).
std::vector<std::uint16_t> toTruthNumbering(const std::vector<std::uint16_t>& predicted,
                                            const ClassMatching& matching);

}  // namespace spectramap
