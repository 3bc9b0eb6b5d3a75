#include "cube/enviheader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cstdint>
#include <optional>
#include <set>
#include <sstream>

#include "util/error.h"
#include "util/inputfile.h"
#include "util/text.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

// Fields whose value Spectramap uses: given twice, which one counts would be a guess.
const std::set<std::string> kFieldsRead{
    "samples",       "lines",      "bands", "data type",  "interleave",       "byte order",
    "header offset", "wavelength", "fwhm",  "band names", "wavelength units", "data ignore value"};

std::string joined(const int* begin, const int* end) {
    std::string text;
    for (const int* it = begin; it != end; ++it) text += (text.empty() ? "" : ", ") + std::to_string(*it);
    return text;
}

// The whole text as a whole number (digits only), or nothing.
std::optional<unsigned long long> wholeNumber(const std::string& text) {
    unsigned long long value = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size())
        return std::nullopt;
    return value;
}

class FieldChecker {
  public:
    FieldChecker(const EnviHeaderFields& fields, const fs::path& header) : fields_(fields), header_(header) {}

    const std::string* find(const char* key) const {
        const auto it = fields_.find(key);
        return it == fields_.end() ? nullptr : &it->second;
    }
    [[noreturn]] void outside(const char* key, const std::string& value, const std::string& allowed) const {
        throwFileError(header_,
                       std::string("header field \"") + key + "\" is \"" + value + "\"; allowed: " + allowed);
    }
    // A required count: 1..INT_MAX (GDAL keeps sizes in int; a larger value would be cut to 32 bits).
    int count(const char* key) const {
        const std::string* value = find(key);
        if (!value) throwFileError(header_, std::string("the header has no \"") + key + "\" field");
        const auto number = wholeNumber(*value);
        if (!number || *number < 1 || *number > static_cast<unsigned long long>(INT_MAX))
            outside(key, *value, "a whole number from 1 to " + std::to_string(INT_MAX));
        return static_cast<int>(*number);
    }

  private:
    const EnviHeaderFields& fields_;
    const fs::path& header_;
};

}  // namespace

bool looksLikeEnviHeader(const std::string& text) {
    std::size_t start = 0;
    while (start < text.size() && std::isspace(static_cast<unsigned char>(text[start]))) ++start;
    return text.compare(start, 4, "ENVI") == 0;
}

EnviHeaderFields parseEnviHeaderText(const std::string& text, const fs::path& headerPath) {
    EnviHeaderFields fields;
    std::istringstream lines(text);
    std::string line;
    bool sawMagic = false;
    while (std::getline(lines, line)) {
        line = trimmed(line);
        if (line.empty() || line[0] == ';') continue;
        if (!sawMagic) {
            if (line.rfind("ENVI", 0) != 0)
                throwFileError(headerPath, "not an ENVI header (no \"ENVI\" first line)");
            sawMagic = true;
            continue;
        }
        const auto equals = line.find('=');
        if (equals == std::string::npos) continue;  // ENVI itself ignores such lines
        const std::string key = lowerCase(collapseSpaces(line.substr(0, equals)));
        std::string value = trimmed(line.substr(equals + 1));
        if (!value.empty() && value[0] == '{') {
            // Brace lists run over several lines until the closing brace.
            while (value.find('}') == std::string::npos && std::getline(lines, line)) value += "\n" + line;
            if (value.find('}') == std::string::npos)
                throwFileError(headerPath, "the list \"" + key + "\" has no closing brace");
        }
        if (!fields.emplace(key, value).second && kFieldsRead.count(key))
            throwFileError(headerPath, "header field \"" + key + "\" is given twice");
    }
    if (!sawMagic) throwFileError(headerPath, "empty header");
    return fields;
}

EnviHeaderFields readEnviHeader(const fs::path& headerPath) {
    return parseEnviHeaderText(readUserFile(headerPath), headerPath);
}

int enviBytesPerSample(int dataType) {
    switch (dataType) {
        case 1:
            return 1;
        case 2:
        case 12:
            return 2;
        case 3:
        case 4:
        case 13:
            return 4;
        case 5:
        case 6:
        case 14:
        case 15:
            return 8;
        case 9:
            return 16;
        default:
            return 0;
    }
}

std::string enviDataTypeName(int dataType) {
    switch (dataType) {
        case 1:
            return "Byte";
        case 2:
            return "Int16";
        case 3:
            return "Int32";
        case 4:
            return "Float32";
        case 5:
            return "Float64";
        case 6:
            return "CFloat32";
        case 9:
            return "CFloat64";
        case 12:
            return "UInt16";
        case 13:
            return "UInt32";
        case 14:
            return "Int64";
        case 15:
            return "UInt64";
        default:
            return "";
    }
}

std::uintmax_t EnviLayout::dataBytes() const {
    // Each factor is below 2^31 and the sample size at most 16, so the product of the two largest fits in 64
    // bits; the third is checked before it multiplies.
    const std::uintmax_t sampleBytes = static_cast<std::uintmax_t>(enviBytesPerSample(dataType));
    const std::uintmax_t plane = static_cast<std::uintmax_t>(samples) * static_cast<std::uintmax_t>(lines);
    const std::uintmax_t limit = UINTMAX_MAX / 2;
    if (plane > limit / sampleBytes / static_cast<std::uintmax_t>(bands)) return UINTMAX_MAX;
    const std::uintmax_t samplesBytes = plane * static_cast<std::uintmax_t>(bands) * sampleBytes;
    if (headerOffsetBytes > limit - samplesBytes) return UINTMAX_MAX;
    return headerOffsetBytes + samplesBytes;
}

EnviLayout validateEnviCubeHeader(const EnviHeaderFields& fields, const fs::path& headerPath) {
    const FieldChecker check(fields, headerPath);
    EnviLayout layout;
    layout.samples = check.count("samples");
    layout.lines = check.count("lines");
    layout.bands = check.count("bands");

    const std::string* type = check.find("data type");
    if (!type) throwFileError(headerPath, "the header has no \"data type\" field");
    const auto code = wholeNumber(*type);
    const std::string cubeTypes = joined(std::begin(kEnviCubeDataTypes), std::end(kEnviCubeDataTypes));
    if (!code || enviBytesPerSample(static_cast<int>(std::min<unsigned long long>(*code, 99))) == 0)
        check.outside("data type", *type,
                      joined(std::begin(kEnviDataTypes), std::end(kEnviDataTypes)) +
                          " (the ENVI types; Spectramap reads " + cubeTypes + ")");
    layout.dataType = static_cast<int>(*code);
    if (std::find(std::begin(kEnviCubeDataTypes), std::end(kEnviCubeDataTypes), layout.dataType) ==
        std::end(kEnviCubeDataTypes))
        check.outside("data type", *type,
                      cubeTypes + " (" + enviDataTypeName(layout.dataType) +
                          " is complex, which Spectramap does not read)");

    layout.interleave = "bsq";  // GDAL's default when the field is missing
    if (const std::string* interleave = check.find("interleave")) {
        layout.interleave = lowerCase(*interleave);
        if (layout.interleave != "bsq" && layout.interleave != "bil" && layout.interleave != "bip")
            check.outside("interleave", *interleave, "bsq, bil or bip");
    }
    if (const std::string* order = check.find("byte order")) {
        if (*order != "0" && *order != "1")
            check.outside("byte order", *order, "0 (little-endian) or 1 (big-endian)");
        layout.byteOrder = *order == "1" ? 1 : 0;
    }
    if (const std::string* offset = check.find("header offset")) {
        const auto bytes = wholeNumber(*offset);
        // The bound keeps every later sum in range; no header is petabytes long.
        if (!bytes || *bytes > 9'000'000'000'000'000ULL)
            check.outside("header offset", *offset, "a whole number of bytes, 0 or more");
        layout.headerOffsetBytes = *bytes;
    }
    return layout;
}

void checkEnviDataFileSize(const EnviLayout& layout, const fs::path& headerPath, const fs::path& dataPath) {
    std::error_code ec;
    const std::uintmax_t actual = fs::file_size(dataPath, ec);
    if (ec) throwFileError(dataPath, "cannot read the data file: " + ec.message());
    const std::uintmax_t expected = layout.dataBytes();
    if (actual == expected) return;
    const std::string offset = layout.headerOffsetBytes == 0
                                   ? ""
                                   : " after a header offset of " + std::to_string(layout.headerOffsetBytes);
    throwFileError(dataPath, "the data file holds " + std::to_string(actual) + " bytes but the header (" +
                                 headerPath.filename().string() + ") describes " +
                                 std::to_string(layout.samples) + " samples x " +
                                 std::to_string(layout.lines) + " lines x " + std::to_string(layout.bands) +
                                 " bands of " + enviDataTypeName(layout.dataType) + offset + " = " +
                                 (expected == UINTMAX_MAX ? std::string("more than any disk holds")
                                                          : std::to_string(expected) + " bytes") +
                                 (actual < expected ? " (truncated?)" : ""));
}

}  // namespace spectramap
