#include "spectral/import/ecostress.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "util/error.h"
#include "util/inputfile.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

// The first two numbers of a data row ("0.3000\t 8.8200"), or nullopt if it is not one.
std::optional<std::pair<double, double>> dataRow(const std::string& line) {
    std::istringstream fields(line);
    std::string a, b;
    if (!(fields >> a >> b)) return std::nullopt;
    const auto x = parseNumber(a), y = parseNumber(b);
    if (!x || !y) return std::nullopt;
    return std::make_pair(*x, *y);
}

}  // namespace

bool looksLikeEcostressHeader(const std::string& firstLines) {
    const std::string lower = lowerCase(firstLines);
    return lower.rfind("name:", 0) == 0 ||
           (lower.find("\nname:") != std::string::npos && lower.find("x units:") != std::string::npos);
}

ImportedSpectrum readEcostressSpectrum(const fs::path& path, const ImportOptions& options) {
    requireRegularFile(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throwFileError(path, std::string("cannot be opened: ") + std::strerror(errno));

    std::map<std::string, std::string> header;
    std::vector<double> wavelengths, values;
    std::string line;
    int lineNumber = 0;
    bool inData = false;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        const std::string text = trimmed(line);
        if (!inData) {
            // The header ends at the blank line, or at the first row of numbers if a file has no blank line.
            if (text.empty() && !header.empty()) {
                inData = true;
                continue;
            }
            if (!dataRow(text) || header.empty()) {
                const auto colon = text.find(':');
                if (colon == std::string::npos) {
                    if (header.empty() && !text.empty())
                        throwFileError(path, "not an ECOSTRESS spectrum: line " + std::to_string(lineNumber) +
                                                 " is not a \"Key: value\" header line");
                    continue;
                }
                header[lowerCase(collapseSpaces(text.substr(0, colon)))] = trimmed(text.substr(colon + 1));
                continue;
            }
            inData = true;
        }
        if (text.empty()) continue;
        const auto row = dataRow(text);
        if (!row)
            throwFileError(path, "line " + std::to_string(lineNumber) + ": \"" + text +
                                     "\" is not a row of wavelength and value");
        wavelengths.push_back(row->first);
        values.push_back(row->second);
    }
    if (header.empty()) throwFileError(path, "not an ECOSTRESS spectrum: no \"Key: value\" header");
    if (wavelengths.empty()) throwFileError(path, "has a header but no data rows");
    const auto field = [&](const char* key) {
        const auto it = header.find(key);
        return it == header.end() ? std::string() : it->second;
    };
    if (const std::string expected = field("number of x values"); !expected.empty()) {
        const auto count = parseNumber(expected);
        if (count && *count != static_cast<double>(wavelengths.size()))
            throwFileError(path, "has " + std::to_string(wavelengths.size()) +
                                     " data rows, but its header says " +
                                     "\"Number of X Values: " + expected + "\" (a truncated file?)");
    }

    // Wavelengths to nm.
    const std::string xUnits = field("x units");
    double toNm = 0;
    if (lowerCase(xUnits).find("wavenumber") != std::string::npos) {
        throwFileError(path, "X Units \"" + xUnits + "\" are wavenumbers, which Spectramap does not read");
    } else if (const auto factor = nanometresPerUnit(xUnits)) {
        toNm = *factor;
    } else {
        toNm = nanometresPerUnit(options.wavelengthUnit, wavelengths);
    }
    toNanometres(wavelengths, toNm);

    // Values to a fraction.
    const std::string yUnits = lowerCase(field("y units"));
    double scale = 1.0;
    if (options.valueScale)
        scale = *options.valueScale;
    else if (yUnits.find("percent") != std::string::npos)
        scale = 0.01;
    else if (yUnits.empty())
        scale = guessReflectanceScale(maxAbsFinite(values));

    std::string name = collapseSpaces(field("name"));
    if (name.empty()) name = path.stem().string();
    const std::string valueUnit = yUnits.find("transmittance") != std::string::npos ? "transmittance"
                                  : yUnits.find("emissivity") != std::string::npos  ? "emissivity"
                                                                                    : "reflectance";
    ImportedSpectrum imported =
        makeImportedSpectrum(std::move(name), std::move(wavelengths), {}, std::move(values), scale,
                             fs::absolute(path).lexically_normal().string(), valueUnit);
    ReferenceSpectrum& sp = imported.spectrum;
    std::string note;
    for (const auto& [key, label] :
         {std::pair{"type", "Type"}, std::pair{"class", "Class"}, std::pair{"subclass", "Subclass"},
          std::pair{"sample no.", "Sample No."}})
        if (const std::string value = field(key); !value.empty())
            note += (note.empty() ? "" : "; ") + std::string(label) + ": " + value;
    sp.provenance.note = note;
    return imported;
}

}  // namespace spectramap
