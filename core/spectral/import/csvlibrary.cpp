#include "spectral/import/csvlibrary.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "util/error.h"
#include "util/inputfile.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

// Splits a row on the separator; double quotes protect separators ("a, b") and "" is a literal quote.
std::vector<std::string> splitRow(const std::string& line, char separator) {
    std::vector<std::string> fields;
    std::string field;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char ch = line[i];
        if (quoted) {
            if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (ch == '"') {
                quoted = false;
            } else {
                field += ch;
            }
        } else if (ch == '"') {
            quoted = true;
        } else if (ch == separator) {
            fields.push_back(trimmed(field));
            field.clear();
        } else {
            field += ch;
        }
    }
    fields.push_back(trimmed(field));
    return fields;
}

std::optional<double> parseCell(std::string cell, char separator) {
    // "0,25" with ';' or tab separators is a decimal comma.
    if (separator != ',' && cell.find(',') != std::string::npos && cell.find('.') == std::string::npos)
        std::replace(cell.begin(), cell.end(), ',', '.');
    return parseNumber(cell);
}

// "450.5 nm" -> 450.5 and a unit hint; a plain number has no hint.
std::optional<double> parseWavelengthCell(const std::string& cell, char separator,
                                          std::optional<double>& unitHint) {
    std::string number = cell;
    const std::string lower = lowerCase(cell);
    for (const auto& [suffix, factor] : {std::pair{"nm", 1.0}, std::pair{"um", 1000.0},
                                         std::pair{"\xc2\xb5m", 1000.0}, std::pair{"\xce\xbcm", 1000.0}}) {
        const std::string s = suffix;
        if (lower.size() > s.size() && lower.compare(lower.size() - s.size(), s.size(), s) == 0) {
            number = cell.substr(0, cell.size() - s.size());
            unitHint = factor;
            break;
        }
    }
    return parseCell(number, separator);
}

}  // namespace

char detectCsvSeparator(const std::string& headerLine) {
    std::size_t commas = 0, semicolons = 0, tabs = 0;
    bool quoted = false;
    for (char ch : headerLine) {
        if (ch == '"') quoted = !quoted;
        if (quoted) continue;
        commas += ch == ',';
        semicolons += ch == ';';
        tabs += ch == '\t';
    }
    if (semicolons > commas && semicolons >= tabs) return ';';
    if (tabs > commas && tabs > semicolons) return '\t';
    return ',';
}

std::vector<ImportedSpectrum> readCsvLibrary(const fs::path& path, const ImportOptions& options) {
    requireRegularFile(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throwFileError(path, std::string("cannot be opened: ") + std::strerror(errno));

    std::string line;
    int lineNumber = 0;
    const auto nextLine = [&]() {
        while (std::getline(in, line)) {
            ++lineNumber;
            if (lineNumber == 1 && line.rfind("\xef\xbb\xbf", 0) == 0)
                line.erase(0, 3);  // UTF-8 byte order mark
            if (!line.empty() && line.back() == '\r') line.pop_back();
            const std::string text = trimmed(line);
            if (!text.empty() && text[0] != '#') return true;
        }
        return false;
    };

    if (!nextLine()) throwFileError(path, "is empty (expected a header row \"name,wavelength,...\")");
    const char separator = detectCsvSeparator(line);
    std::vector<std::string> header = splitRow(line, separator);
    while (header.size() > 1 && header.back().empty()) header.pop_back();  // a trailing separator
    if (header.size() < 3)
        throwFileError(path, "line " + std::to_string(lineNumber) +
                                 ": the header needs a name column and at least two wavelength columns");
    std::vector<double> wavelengths;
    std::optional<double> unitHint;
    for (std::size_t c = 1; c < header.size(); ++c) {
        const auto w = parseWavelengthCell(header[c], separator, unitHint);
        if (!w || !std::isfinite(*w))
            throwFileError(path, "line " + std::to_string(lineNumber) + ", column " + std::to_string(c + 1) +
                                     ": \"" + header[c] +
                                     "\" is not a wavelength (the header must be name,wavelength,...)");
        wavelengths.push_back(*w);
    }
    double toNm = 1.0;
    if (options.wavelengthUnit != WavelengthUnit::Guess || !unitHint)
        toNm = nanometresPerUnit(options.wavelengthUnit, wavelengths);
    else
        toNm = *unitHint;
    toNanometres(wavelengths, toNm);

    struct Row {
        std::string name;
        int line;
        std::vector<double> values;
    };
    std::vector<Row> rows;
    const std::size_t expected = wavelengths.size();
    while (nextLine()) {
        std::vector<std::string> cells = splitRow(line, separator);
        while (cells.size() > expected + 1 && cells.back().empty()) cells.pop_back();
        if (cells.size() != expected + 1)
            throwFileError(path, "line " + std::to_string(lineNumber) + ": has " +
                                     std::to_string(cells.size() - 1) + " values, but the header has " +
                                     std::to_string(expected) + " wavelengths");
        Row row{cells[0].empty() ? "line " + std::to_string(lineNumber) : cells[0], lineNumber, {}};
        row.values.reserve(expected);
        for (std::size_t c = 1; c < cells.size(); ++c) {
            if (cells[c].empty()) {
                row.values.push_back(std::nan(""));
                continue;
            }
            const auto v = parseCell(cells[c], separator);
            if (!v)
                throwFileError(path, "line " + std::to_string(lineNumber) + ", column " +
                                         std::to_string(c + 1) + ": \"" + cells[c] + "\" is not a number");
            row.values.push_back(*v);
        }
        rows.push_back(std::move(row));
    }
    if (rows.empty()) throwFileError(path, "has a header but no spectra");

    double maxAbs = 0;
    for (const Row& row : rows) maxAbs = std::max(maxAbs, maxAbsFinite(row.values));
    const double scale = options.valueScale.value_or(guessReflectanceScale(maxAbs));

    const std::string file = fs::absolute(path).lexically_normal().string();
    std::vector<ImportedSpectrum> spectra;
    spectra.reserve(rows.size());
    for (Row& row : rows) {
        ImportedSpectrum imported =
            makeImportedSpectrum(row.name, wavelengths, {}, std::move(row.values), scale, file);
        imported.spectrum.provenance.note = "line " + std::to_string(row.line);
        spectra.push_back(std::move(imported));
    }
    return spectra;
}

}  // namespace spectramap
