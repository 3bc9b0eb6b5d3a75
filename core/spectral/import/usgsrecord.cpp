#include "spectral/import/usgsrecord.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>
#include <vector>

#include "util/error.h"
#include "util/inputfile.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

constexpr double kMicrometresToNm =
    1000.0;  // splib07 wavelength and bandpass files are always in micrometres
constexpr int kFoldersAbove = 3;

struct UsgsColumn {
    std::string title;
    std::vector<double> values;  // bad values (-1.23e+34) as NaN
};

UsgsColumn readColumn(const fs::path& path) {
    requireRegularFile(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throwFileError(path, std::string("cannot be opened: ") + std::strerror(errno));
    UsgsColumn column;
    std::string line;
    if (!std::getline(in, line)) throwFileError(path, "is empty");
    column.title = trimmed(line);
    int lineNumber = 1;
    while (std::getline(in, line)) {
        ++lineNumber;
        if (trimmed(line).empty()) continue;
        const auto value = parseNumber(line);
        if (!value)
            throwFileError(
                path, "line " + std::to_string(lineNumber) + ": \"" + trimmed(line) + "\" is not a number");
        // USGS marks deleted channels with -1.23e+34.
        column.values.push_back(*value < -1.0e33 ? std::nan("") : *value);
    }
    return column;
}

struct Families {
    std::string wavelength;  // "asd", "beck", "nic4", "aviris"
    std::string bandpass;    // "asdfr", "asdhr", "asdng", "beck", "nic4", "aviris"
};

std::optional<Families> familiesOf(const std::string& code) {
    static const std::regex pattern("^(ASDFR|ASDHR|ASDNG|BECK|NIC4|AVIRIS)[a-z]*$");
    std::smatch match;
    if (!std::regex_match(code, match, pattern)) return std::nullopt;
    const std::string family = lowerCase(match[1].str());
    return Families{family.rfind("asd", 0) == 0 ? "asd" : family, family};
}

// Candidate files, nearest folder first, sorted by name inside a folder.
std::vector<fs::path> candidates(const fs::path& recordPath, const std::string& needle1,
                                 const std::string& needle2) {
    std::vector<fs::path> found;
    fs::path dir = fs::absolute(recordPath).parent_path();
    for (int level = 0; level <= kFoldersAbove && !dir.empty(); ++level) {
        std::vector<fs::path> here;
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(dir, ec)) {
            const std::string name = lowerCase(entry.path().filename().string());
            if (entry.is_regular_file(ec) && name.find(needle1) != std::string::npos &&
                name.find(needle2) != std::string::npos && entry.path().extension() == ".txt")
                here.push_back(entry.path());
        }
        std::sort(here.begin(), here.end());
        found.insert(found.end(), here.begin(), here.end());
        if (dir == dir.parent_path()) break;
        dir = dir.parent_path();
    }
    return found;
}

std::size_t countValues(const fs::path& path) {
    try {
        return readColumn(path).values.size();
    } catch (const Error&) {
        return 0;  // an unreadable candidate simply does not fit
    }
}

}  // namespace

bool isUsgsTitleLine(const std::string& firstLine) {
    return firstLine.find("Record=") != std::string::npos &&
           lowerCase(firstLine).find("splib") != std::string::npos;
}

std::string usgsSpectrometerCode(const fs::path& recordPath) {
    // splib07a_Asphalt_GDS376_Blck_Road_old_ASDFRa_AREF.txt: the code is the last token that looks like one.
    std::vector<std::string> tokens;
    std::string token;
    for (char ch : recordPath.stem().string()) {
        if (ch == '_') {
            tokens.push_back(token);
            token.clear();
        } else {
            token += ch;
        }
    }
    tokens.push_back(token);
    for (auto it = tokens.rbegin(); it != tokens.rend(); ++it)
        if (familiesOf(*it)) return *it;
    return {};
}

UsgsRecordFiles findUsgsRecordFiles(const fs::path& recordPath, std::size_t valueCount) {
    const std::string code = usgsSpectrometerCode(recordPath);
    const auto families = familiesOf(code);
    if (!families)
        throwFileError(recordPath,
                       "no spectrometer code (ASDFR, ASDHR, ASDNG, BECK, NIC4, AVIRIS) in the file name, "
                       "so its wavelength file is unknown: give the wavelength file explicitly");
    UsgsRecordFiles files;
    const auto wavelengthFiles = candidates(recordPath, "wavelengths_" + families->wavelength + "_", "");
    std::string counts;
    for (const auto& candidate : wavelengthFiles) {
        const std::size_t n = countValues(candidate);
        if (n == valueCount) {
            files.wavelengths = candidate;
            break;
        }
        counts += (counts.empty() ? "" : ", ") + candidate.filename().string() + " has " + std::to_string(n);
    }
    if (files.wavelengths.empty()) {
        if (wavelengthFiles.empty())
            throwFileError(recordPath, "no wavelength file for spectrometer " + code +
                                           " (splib07a_Wavelengths_*.txt) in its folder or the " +
                                           std::to_string(kFoldersAbove) + " folders above it");
        throwFileError(recordPath, "has " + std::to_string(valueCount) +
                                       " values, but no wavelength file for " + code + " has as many (" +
                                       counts + ")");
    }
    for (const auto& candidate : candidates(recordPath, "bandpass", "_" + families->bandpass + "_"))
        if (countValues(candidate) == valueCount) {
            files.fwhm = candidate;
            break;
        }
    return files;
}

ImportedSpectrum readUsgsRecord(const fs::path& recordPath, const ImportOptions& options) {
    const UsgsColumn record = readColumn(recordPath);
    if (!isUsgsTitleLine(record.title))
        throwFileError(recordPath,
                       "not a USGS splib07 record (its first line has no \"splib07 Record=\" title)");
    if (record.values.empty()) throwFileError(recordPath, "the record holds no values");

    UsgsRecordFiles files;
    if (!options.usgsWavelengthFile.empty()) {
        files.wavelengths = options.usgsWavelengthFile;
        files.fwhm = options.usgsFwhmFile;
    } else {
        files = findUsgsRecordFiles(recordPath, record.values.size());
        if (!options.usgsFwhmFile.empty()) files.fwhm = options.usgsFwhmFile;
    }
    const UsgsColumn wavelengths = readColumn(files.wavelengths);
    if (wavelengths.values.size() != record.values.size())
        throwFileError(recordPath, "has " + std::to_string(record.values.size()) +
                                       " values, but its wavelength file " + files.wavelengths.string() +
                                       " has " + std::to_string(wavelengths.values.size()));
    std::vector<double> fwhm;
    if (!files.fwhm.empty()) {
        fwhm = readColumn(files.fwhm).values;
        if (fwhm.size() != record.values.size())
            throwFileError(recordPath, "has " + std::to_string(record.values.size()) +
                                           " values, but the bandpass file " + files.fwhm.string() + " has " +
                                           std::to_string(fwhm.size()));
    }

    // "splib07a Record=18269: Asphalt GDS376 Blck_Road old ASDFRa AREF" -> the part after the colon.
    const auto colon = record.title.find(':');
    std::string name =
        collapseSpaces(colon == std::string::npos ? record.title : record.title.substr(colon + 1));
    if (name.empty()) name = recordPath.stem().string();
    std::vector<double> wavelengthsNm = wavelengths.values;
    toNanometres(wavelengthsNm, kMicrometresToNm);
    std::vector<double> fwhmNm = fwhm;
    toNanometres(fwhmNm, kMicrometresToNm);
    const std::string stem = recordPath.stem().string();
    const bool transmittance = stem.size() > 5 && stem.substr(stem.size() - 5) == "_TRAN";
    // splib07 reflectance is a fraction already; sorting drops channels without a wavelength.
    ImportedSpectrum imported = makeImportedSpectrum(
        std::move(name), std::move(wavelengthsNm), std::move(fwhmNm), record.values,
        options.valueScale.value_or(1.0), fs::absolute(recordPath).lexically_normal().string(),
        transmittance ? "transmittance" : "reflectance");
    ReferenceSpectrum& sp = imported.spectrum;
    sp.provenance.note = collapseSpaces(record.title.substr(0, colon == std::string::npos ? 0 : colon)) +
                         "; wavelengths from " + files.wavelengths.filename().string();
    return imported;
}

}  // namespace spectramap
