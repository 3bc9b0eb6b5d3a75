#include "util/text.h"

#include <algorithm>
#include <cctype>
#include <charconv>

namespace spectramap {

std::string trimmed(const std::string& text) {
    const auto isBlank = [](unsigned char ch) { return std::isspace(ch) != 0; };
    auto begin = std::find_if_not(text.begin(), text.end(), isBlank);
    auto end = std::find_if_not(text.rbegin(), std::string::const_reverse_iterator(begin), isBlank).base();
    return std::string(begin, end);
}

std::string lowerCase(std::string text) {
    for (char& ch : text) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return text;
}

std::string collapseSpaces(const std::string& text) {
    std::string out;
    bool pendingSpace = false;
    for (char ch : text) {
        if (std::isspace(static_cast<unsigned char>(ch))) {
            pendingSpace = !out.empty();
            continue;
        }
        if (pendingSpace) out += ' ';
        pendingSpace = false;
        out += ch;
    }
    return out;
}

std::optional<double> parseNumber(const std::string& text) {
    std::string field = trimmed(text);
    if (!field.empty() && field[0] == '+') field.erase(0, 1);
    if (field.empty()) return std::nullopt;
    double value = 0;
    // from_chars: locale independent, and it must consume the whole field ("1.5x" is not a number).
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (ec != std::errc() || end != field.data() + field.size()) return std::nullopt;
    return value;
}

}  // namespace spectramap
