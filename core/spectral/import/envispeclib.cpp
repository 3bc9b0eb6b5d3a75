#include "spectral/import/envispeclib.h"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "cube/enviheader.h"
#include "util/error.h"
#include "util/inputfile.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

std::vector<std::string> listItems(const std::string& value) {
    std::string body = value;
    if (!body.empty() && body.front() == '{') body.erase(0, 1);
    if (auto close = body.rfind('}'); close != std::string::npos) body.erase(close);
    std::vector<std::string> items;
    std::string item;
    std::istringstream parts(body);
    while (std::getline(parts, item, ',')) items.push_back(collapseSpaces(item));
    if (items.size() == 1 && items[0].empty()) items.clear();
    return items;
}

std::vector<double> numberList(const fs::path& header, const std::string& key, const std::string& value) {
    std::vector<double> numbers;
    for (const std::string& item : listItems(value)) {
        const auto number = parseNumber(item);
        if (!number) throwFileError(header, "\"" + key + "\" holds \"" + item + "\", which is not a number");
        numbers.push_back(*number);
    }
    return numbers;
}

long long integerField(const fs::path& header, const std::map<std::string, std::string>& fields,
                       const std::string& key, std::optional<long long> fallback) {
    const auto it = fields.find(key);
    if (it == fields.end()) {
        if (fallback) return *fallback;
        throwFileError(header, "the header has no \"" + key + "\"");
    }
    const auto number = parseNumber(it->second);
    // The upper bound keeps the conversion defined (and no file has 2^53 of anything).
    if (!number || std::trunc(*number) != *number || *number < 0 || *number > 9.0e15)
        throwFileError(header, "\"" + key + " = " + it->second + "\" is not a non-negative integer");
    return static_cast<long long>(*number);
}

template <typename T>
T readSample(const unsigned char* bytes, bool swap) {
    unsigned char copy[sizeof(T)];
    std::memcpy(copy, bytes, sizeof(T));
    if (swap) std::reverse(copy, copy + sizeof(T));
    T value;
    std::memcpy(&value, copy, sizeof(T));
    return value;
}

double sampleAsDouble(int dataType, const unsigned char* bytes, bool swap) {
    switch (dataType) {
        case 1:
            return bytes[0];
        case 2:
            return readSample<std::int16_t>(bytes, swap);
        case 3:
            return readSample<std::int32_t>(bytes, swap);
        case 4:
            return readSample<float>(bytes, swap);
        case 5:
            return readSample<double>(bytes, swap);
        case 12:
            return readSample<std::uint16_t>(bytes, swap);
        case 13:
            return readSample<std::uint32_t>(bytes, swap);
        case 14:
            return static_cast<double>(readSample<std::int64_t>(bytes, swap));
        case 15:
            return static_cast<double>(readSample<std::uint64_t>(bytes, swap));
    }
    return std::nan("");
}

}  // namespace

EnviLibraryFiles findEnviLibraryFiles(const fs::path& path) {
    // Side files that are there but no regular file (a FIFO, a folder) are Errors, not "not found".
    const auto isFile = [](const fs::path& p) {
        std::error_code ec;
        return !fs::is_directory(p, ec) && regularFileIfPresent(p);
    };
    EnviLibraryFiles files;
    if (lowerCase(path.extension().string()) == ".hdr") {
        if (!isFile(path)) throwFileError(path, "does not exist");
        files.header = path;
        std::vector<fs::path> candidates{fs::path(path).replace_extension()};
        for (const char* ext : {".sli", ".spl", ".lib", ".dat", ".img"})
            candidates.push_back(fs::path(path).replace_extension(ext));
        for (const auto& candidate : candidates)
            if (isFile(candidate)) {
                files.data = candidate;
                return files;
            }
        throwFileError(path, "the data file of this ENVI header was not found (looked for " +
                                 candidates.front().filename().string() + ", .sli, .spl, .lib, .dat, .img)");
    }
    if (!isFile(path)) throwFileError(path, "does not exist");
    files.data = path;
    for (const fs::path& candidate :
         {fs::path(path.string() + ".hdr"), fs::path(path).replace_extension(".hdr")})
        if (isFile(candidate)) {
            files.header = candidate;
            return files;
        }
    throwFileError(path, "no ENVI header found next to it (" +
                             fs::path(path).replace_extension(".hdr").filename().string() + " or " +
                             path.filename().string() + ".hdr)");
}

std::vector<ImportedSpectrum> readEnviSpectralLibrary(const fs::path& path, const ImportOptions& options) {
    const EnviLibraryFiles files = findEnviLibraryFiles(path);
    const fs::path& header = files.header;
    const EnviHeaderFields fields = readEnviHeader(header);
    const auto field = [&](const std::string& key) -> std::string {
        const auto it = fields.find(key);
        return it == fields.end() ? std::string() : it->second;
    };

    const long long channels = integerField(header, fields, "samples", std::nullopt);
    const long long spectraCount = integerField(header, fields, "lines", std::nullopt);
    const long long bands = integerField(header, fields, "bands", 1);
    const long long offset = integerField(header, fields, "header offset", 0);
    const long long byteOrder = integerField(header, fields, "byte order", 0);
    const int dataType = static_cast<int>(integerField(header, fields, "data type", std::nullopt));
    if (bands != 1)
        throwFileError(header, "has " + std::to_string(bands) +
                                   " bands: it is an image cube, not a spectral library (open it as a cube)");
    // The real-valued ENVI types; complex ones hold no reflectance.
    const bool readable = std::find(std::begin(kEnviCubeDataTypes), std::end(kEnviCubeDataTypes), dataType) !=
                          std::end(kEnviCubeDataTypes);
    const std::size_t sampleBytes = readable ? static_cast<std::size_t>(enviBytesPerSample(dataType)) : 0;
    if (sampleBytes == 0)
        throwFileError(header, "data type " + std::to_string(dataType) + " is not supported");
    if (channels < 1) throwFileError(header, "the library has no channels (samples = 0)");
    if (spectraCount < 1) throwFileError(header, "the library has no spectra (lines = 0)");

    // The data file must hold what the header describes; checked before anything of that size is allocated.
    const fs::path& data = files.data;
    std::error_code sizeError;
    const std::uintmax_t fileBytes = fs::file_size(data, sizeError);
    if (sizeError) throwFileError(data, "cannot be read: " + sizeError.message());
    const std::uintmax_t available =
        fileBytes > static_cast<std::uintmax_t>(offset) ? fileBytes - static_cast<std::uintmax_t>(offset) : 0;
    if (static_cast<std::uintmax_t>(channels) >
        available / sampleBytes / static_cast<std::uintmax_t>(spectraCount))
        throwFileError(data, "is too short: the header describes " + std::to_string(spectraCount) +
                                 " spectra x " + std::to_string(channels) + " channels of " +
                                 std::to_string(sampleBytes) + " bytes after an offset of " +
                                 std::to_string(offset) + ", the file holds " + std::to_string(fileBytes) +
                                 " bytes");

    // Wavelengths, their unit, and FWHM.
    if (field("wavelength").empty())
        throwFileError(header, "has no \"wavelength\" list, which a spectral library needs to be resampled");
    std::vector<double> wavelengths = numberList(header, "wavelength", field("wavelength"));
    if (static_cast<long long>(wavelengths.size()) != channels)
        throwFileError(header, "has " + std::to_string(wavelengths.size()) + " wavelengths for " +
                                   std::to_string(channels) + " channels (samples)");
    std::vector<double> fwhm;
    if (!field("fwhm").empty()) {
        fwhm = numberList(header, "fwhm", field("fwhm"));
        if (static_cast<long long>(fwhm.size()) != channels)
            throwFileError(header, "has " + std::to_string(fwhm.size()) + " FWHM values for " +
                                       std::to_string(channels) + " channels (samples)");
    }
    const std::string unitText = field("wavelength units");
    double toNm = 0;
    if (const auto factor = nanometresPerUnit(unitText)) {
        toNm = *factor;
    } else if (unitText.empty() || lowerCase(trimmed(unitText)) == "unknown") {
        toNm = nanometresPerUnit(options.wavelengthUnit, wavelengths);
    } else {
        throwFileError(header,
                       "wavelength units \"" + unitText + "\" are not supported (nanometres or micrometres)");
    }
    toNanometres(wavelengths, toNm);
    toNanometres(fwhm, toNm);

    // Names.
    std::vector<std::string> names = listItems(field("spectra names"));
    if (names.empty()) {
        for (long long i = 0; i < spectraCount; ++i) names.push_back("spectrum " + std::to_string(i + 1));
    } else if (static_cast<long long>(names.size()) != spectraCount) {
        throwFileError(header, "has " + std::to_string(names.size()) + " spectra names for " +
                                   std::to_string(spectraCount) + " spectra (lines)");
    }

    // Samples.
    requireRegularFile(data);
    std::ifstream in(data, std::ios::binary);
    if (!in) throwFileError(data, std::string("cannot be opened: ") + std::strerror(errno));
    const std::size_t count = static_cast<std::size_t>(channels) * static_cast<std::size_t>(spectraCount);
    std::vector<unsigned char> raw(count * sampleBytes);
    in.seekg(offset);
    in.read(reinterpret_cast<char*>(raw.data()), static_cast<std::streamsize>(raw.size()));
    if (static_cast<std::size_t>(in.gcount()) != raw.size())
        throwFileError(data, "is too short: the header describes " + std::to_string(spectraCount) +
                                 " spectra x " + std::to_string(channels) + " channels (" +
                                 std::to_string(raw.size()) + " bytes after an offset of " +
                                 std::to_string(offset) + "), the file holds " + std::to_string(in.gcount()) +
                                 " of them");
    const bool swap = (byteOrder == 1) != (std::endian::native == std::endian::big);
    std::optional<double> ignoreValue;
    if (const std::string text = field("data ignore value"); !text.empty()) ignoreValue = parseNumber(text);
    std::vector<double> values(count);
    for (std::size_t i = 0; i < count; ++i) {
        values[i] = sampleAsDouble(dataType, raw.data() + i * sampleBytes, swap);
        if (ignoreValue && values[i] == *ignoreValue) values[i] = std::nan("");
    }

    // Scale into reflectance fractions; one factor for the whole file.
    double scale = 1.0;
    if (options.valueScale) {
        scale = *options.valueScale;
    } else if (const std::string text = field("reflectance scale factor"); !text.empty()) {
        const auto factor = parseNumber(text);
        if (!factor || !(*factor > 0))
            throwFileError(header, "bad reflectance scale factor \"" + text + "\"");
        scale = 1.0 / *factor;
    } else {
        scale = guessReflectanceScale(maxAbsFinite(values));
    }

    const std::string file = fs::absolute(data).lexically_normal().string();
    std::vector<ImportedSpectrum> spectra;
    spectra.reserve(static_cast<std::size_t>(spectraCount));
    for (long long s = 0; s < spectraCount; ++s) {
        const auto begin = values.begin() + static_cast<std::ptrdiff_t>(s * channels);
        ImportedSpectrum imported = makeImportedSpectrum(
            names[static_cast<std::size_t>(s)], wavelengths, fwhm,
            std::vector<double>(begin, begin + static_cast<std::ptrdiff_t>(channels)), scale, file);
        spectra.push_back(std::move(imported));
    }
    return spectra;
}

}  // namespace spectramap
