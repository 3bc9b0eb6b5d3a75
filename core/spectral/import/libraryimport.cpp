#include "spectral/import/libraryimport.h"

#include <fstream>

#include "spectral/import/csvlibrary.h"
#include "spectral/import/ecostress.h"
#include "spectral/import/envispeclib.h"
#include "spectral/import/usgsrecord.h"
#include "spectral/libraryjson.h"
#include "util/error.h"
#include "util/inputfile.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

std::string firstBytes(const fs::path& path, std::size_t count) {
    std::ifstream in(path, std::ios::binary);
    std::string text(count, '\0');
    in.read(text.data(), static_cast<std::streamsize>(count));
    text.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    if (text.rfind("\xef\xbb\xbf", 0) == 0) text.erase(0, 3);
    return text;
}

std::string firstLine(const std::string& text) {
    const auto end = text.find_first_of("\r\n");
    return text.substr(0, end);
}

std::string uniqueName(const SpectralLibrary& library, const std::string& name) {
    if (!library.findByName(name)) return name;
    for (int n = 2;; ++n) {
        std::string candidate = name + " (" + std::to_string(n) + ")";
        if (!library.findByName(candidate)) return candidate;
    }
}

}  // namespace

LibraryFileFormat detectLibraryFormat(const fs::path& path) {
    std::error_code ec;
    // Checked before anything opens it: a FIFO would block the first read for ever.
    if (!regularFileIfPresent(path)) throwFileError(path, "does not exist");
    const std::string ext = lowerCase(path.extension().string());
    if (ext == ".json") return LibraryFileFormat::SpectramapJson;
    if (ext == ".sli" || ext == ".hdr") return LibraryFileFormat::EnviSpectralLibrary;
    if (ext == ".csv") return LibraryFileFormat::Csv;

    const std::string head = firstBytes(path, 4096);
    if (isUsgsTitleLine(firstLine(head))) return LibraryFileFormat::UsgsRecord;
    if (looksLikeEcostressHeader(head)) return LibraryFileFormat::Ecostress;
    // Data files of ENVI libraries often have no (or any) extension; their header sits next to them.
    if (fs::is_regular_file(fs::path(path.string() + ".hdr"), ec) ||
        fs::is_regular_file(fs::path(path).replace_extension(".hdr"), ec))
        return LibraryFileFormat::EnviSpectralLibrary;
    if (head.rfind("ENVI", 0) == 0) return LibraryFileFormat::EnviSpectralLibrary;
    if (!head.empty() && head.find_first_not_of(" \t\r\n") != std::string::npos &&
        head[head.find_first_not_of(" \t\r\n")] == '{')
        return LibraryFileFormat::SpectramapJson;
    throwFileError(path,
                   "not a spectral library Spectramap reads (a Spectramap .json, an ENVI .sli/.hdr, a USGS "
                   "splib07 record, an ECOSTRESS spectrum .txt, or a .csv with a name,wavelength... header)");
}

int addImportedSpectra(SpectralLibrary& library, std::vector<ImportedSpectrum> spectra,
                       const std::string& instanceLabel) {
    int added = 0;
    for (ImportedSpectrum& imported : spectra) {
        SpectralClass cls;
        cls.name = uniqueName(library, imported.name.empty() ? "spectrum" : imported.name);
        cls.colour = paletteColour(static_cast<int>(library.size()));
        cls.instanceLabel = instanceLabel;
        cls.spectra.push_back(std::move(imported.spectrum));
        library.addClass(std::move(cls));
        ++added;
    }
    return added;
}

int mergeClasses(SpectralLibrary& into, const SpectralLibrary& from) {
    int added = 0;
    for (SpectralClass cls : from.classes()) {
        cls.id = 0;  // next free id in `into`
        cls.name = uniqueName(into, cls.name);
        into.addClass(std::move(cls));
        ++added;
    }
    return added;
}

SpectralLibrary importLibrary(const fs::path& path, const ImportOptions& options) {
    const LibraryFileFormat format = detectLibraryFormat(path);
    if (format == LibraryFileFormat::SpectramapJson) return loadLibraryJson(path);

    std::vector<ImportedSpectrum> spectra;
    switch (format) {
        case LibraryFileFormat::EnviSpectralLibrary:
            spectra = readEnviSpectralLibrary(path, options);
            break;
        case LibraryFileFormat::UsgsRecord:
            spectra.push_back(readUsgsRecord(path, options));
            break;
        case LibraryFileFormat::Ecostress:
            spectra.push_back(readEcostressSpectrum(path, options));
            break;
        case LibraryFileFormat::Csv:
            spectra = readCsvLibrary(path, options);
            break;
        case LibraryFileFormat::SpectramapJson:
            break;
    }
    SpectralLibrary library;
    // "x.sli" and "x.hdr" both name the library "x"; so does "x.spectrum.txt".
    std::string name = path.filename().string();
    for (const char* suffix : {".spectrum.txt", ".sli", ".hdr", ".txt", ".csv"}) {
        const std::string s = suffix;
        if (name.size() > s.size() && lowerCase(name.substr(name.size() - s.size())) == s) {
            name.erase(name.size() - s.size());
            break;
        }
    }
    library.name = name;
    library.description = "Imported from " + path.filename().string();
    addImportedSpectra(library, std::move(spectra), options.instanceLabel);
    return library;
}

}  // namespace spectramap
