#include "evaluate/truthnames.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "util/error.h"
#include "util/inputfile.h"
#include "util/text.h"

namespace spectramap {

namespace {

std::string unquoted(const std::string& text) {
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') return text.substr(1, text.size() - 2);
    return text;
}

// The id field as a label value, nullopt when it is not a whole number from 0 to 65535.
std::optional<int> labelId(const std::string& field) {
    const std::optional<double> v = parseNumber(field);
    if (!v || *v != std::floor(*v) || *v < 0 || *v > 65535) return std::nullopt;
    return static_cast<int>(*v);
}

}  // namespace

std::map<int, std::string> readTruthNames(const std::filesystem::path& path) {
    std::istringstream in(readUserFile(path));
    std::map<int, std::string> names;
    std::string line;
    bool first = true;
    for (int number = 1; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (trimmed(line).empty()) continue;
        const auto comma = line.find(',');
        const std::string idField = trimmed(line.substr(0, comma));
        const std::string name =
            comma == std::string::npos ? std::string{} : trimmed(unquoted(trimmed(line.substr(comma + 1))));
        const std::optional<int> id = labelId(idField);
        // A header line: the first line, whose id field is no number.
        if (first && !id && !parseNumber(idField)) {
            first = false;
            continue;
        }
        first = false;
        const std::string where = "line " + std::to_string(number) + " (\"" + trimmed(line) + "\"): ";
        if (!id) throwFileError(path, where + "wants id,name with id a truth label value from 0 to 65535");
        if (name.empty()) throwFileError(path, where + "wants id,name: the name is missing");
        if (*id == 0) continue;  // 0 is unlabelled whatever it is called
        if (!names.emplace(*id, name).second)
            throwFileError(path, where + "id " + std::to_string(*id) + " is named twice");
    }
    if (names.empty()) throwFileError(path, "names no class (want lines id,name)");
    return names;
}

void applyTruthNames(LabelRaster& truth, const std::map<int, std::string>& names) {
    for (const auto& entry : names) {
        auto it = std::find_if(truth.categories.begin(), truth.categories.end(),
                               [&](const LabelCategory& c) { return c.value == entry.first; });
        if (it == truth.categories.end()) {
            truth.categories.push_back({entry.first, entry.second, {}});
        } else {
            it->name = entry.second;
        }
    }
    std::sort(truth.categories.begin(), truth.categories.end(),
              [](const LabelCategory& a, const LabelCategory& b) { return a.value < b.value; });
}

}  // namespace spectramap
