#include "segment/approximationchoice.h"

#include <algorithm>
#include <cctype>

namespace spectramap {

std::string approximationChoiceName(const ApproximationChoice& choice) {
    if (!choice) return "none";
    return *choice == ApproximationMethod::DouglasPeucker ? "dp" : "thickness";
}

std::optional<ApproximationChoice> approximationChoiceFromName(const std::string& name) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    for (const ApproximationChoice& choice : approximationChoices())
        if (approximationChoiceName(choice) == lower) return choice;
    return std::nullopt;
}

std::vector<ApproximationChoice> approximationChoices() {
    return {ApproximationMethod::Thickness, ApproximationMethod::DouglasPeucker, std::nullopt};
}

}  // namespace spectramap
