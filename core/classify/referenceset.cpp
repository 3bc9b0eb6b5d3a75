#include "classify/referenceset.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "util/error.h"

namespace spectramap {

std::string referenceLabel(const ClassReference& ref) {
    return "class \"" + ref.name + "\" (id " + std::to_string(ref.classId) + ")";
}

std::vector<ClassReference> sortedValidatedReferences(const Cube& cube,
                                                      const std::vector<ClassReference>& references) {
    if (references.empty()) throw Error("the library has no classes to classify with");
    std::set<int> ids;
    for (const auto& ref : references) {
        const std::string who = referenceLabel(ref);
        if (ref.classId <= 0 || ref.classId > 65535) throw Error(who + ": class ids must be 1-65535");
        if (!ids.insert(ref.classId).second) throw Error(who + ": duplicate class id");
        if (static_cast<int>(ref.spectrum.size()) != cube.bands())
            throw Error(who + " has " + std::to_string(ref.spectrum.size()) + " values but the cube has " +
                        std::to_string(cube.bands()) + " bands");
        if (!std::all_of(ref.spectrum.begin(), ref.spectrum.end(), [](double v) { return std::isfinite(v); }))
            throw Error(who + " has missing (NaN) or infinite values; resample it to the cube's bands first");
        if (ref.threshold && !(*ref.threshold >= 0)) throw Error(who + ": its threshold must be >= 0");
    }
    std::vector<ClassReference> sorted = references;
    std::sort(sorted.begin(), sorted.end(),
              [](const auto& a, const auto& b) { return a.classId < b.classId; });
    return sorted;
}

}  // namespace spectramap
