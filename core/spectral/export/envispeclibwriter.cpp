#include "spectral/export/envispeclibwriter.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "spectral/resample.h"
#include "util/atomicfile.h"
#include "util/error.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

// ENVI lists are comma separated inside braces: those characters cannot appear in a name.
std::string enviListItem(const std::string& text) {
    std::string out;
    for (char ch : text) {
        if (ch == ',')
            out += ';';
        else if (ch == '{')
            out += '(';
        else if (ch == '}')
            out += ')';
        else if (ch == '\n' || ch == '\r' || ch == '\t')
            out += ' ';
        else
            out += ch;
    }
    return out;
}

std::string numberText(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, result.ptr);
}

void appendList(std::string& out, const char* key, const std::vector<std::string>& items) {
    out += key;
    out += " = {\n ";
    std::size_t lineLength = 1;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (i > 0) {
            // Lines of about 100 characters, as ENVI writes them.
            const bool wrap = lineLength + items[i].size() + 2 > 100;
            out += wrap ? ",\n " : ", ";
            lineLength = wrap ? 1 : lineLength + 2;
        }
        out += items[i];
        lineLength += items[i].size();
    }
    out += "}\n";
}

std::vector<std::string> numberItems(const std::vector<double>& values) {
    std::vector<std::string> items;
    for (double v : values) items.push_back(numberText(v));
    return items;
}

}  // namespace

void writeEnviSpectralLibrary(const SpectralLibrary& library, const fs::path& path,
                              const EnviLibraryExportOptions& options) {
    if (path.extension().empty())
        throwFileError(path, "needs an extension (such as .sli) so that its header can be named <stem>.hdr");
    if (!options.fwhmNm.empty() && options.fwhmNm.size() != options.wavelengthsNm.size())
        throwFileError(path, "the export has " + std::to_string(options.wavelengthsNm.size()) +
                                 " wavelengths but " + std::to_string(options.fwhmNm.size()) +
                                 " FWHM values");

    // Rows: one per spectrum, on common bands.
    std::vector<std::string> names;
    std::vector<std::vector<double>> rows;
    std::vector<double> wavelengths = options.wavelengthsNm;
    std::vector<double> fwhm = options.fwhmNm;
    const bool resample = !options.wavelengthsNm.empty();
    std::string valueUnit;
    bool firstSpectrum = true;
    for (const SpectralClass& cls : library.classes()) {
        for (std::size_t s = 0; s < cls.spectra.size(); ++s) {
            const ReferenceSpectrum& sp = cls.spectra[s];
            names.push_back(enviListItem(s == 0 ? cls.name : cls.name + " (" + std::to_string(s + 1) + ")"));
            if (firstSpectrum) valueUnit = sp.valueUnit;
            if (resample) {
                try {
                    rows.push_back(resampleSpectrum(sp, options.wavelengthsNm, options.fwhmNm).values);
                } catch (const Error& e) {
                    throwFileError(path, "class \"" + cls.name + "\": " + e.what());
                }
            } else {
                if (sp.wavelengthsNm.empty() || sp.wavelengthsNm.size() != sp.values.size())
                    throwFileError(
                        path, "class \"" + cls.name + "\" has a spectrum without one wavelength per value");
                if (firstSpectrum) {
                    wavelengths = sp.wavelengthsNm;
                    fwhm = sp.fwhmNm;
                } else if (sp.wavelengthsNm != wavelengths) {
                    throwFileError(path, "class \"" + cls.name +
                                             "\" has other wavelengths than the classes before "
                                             "it: choose target wavelengths to resample all spectra onto");
                } else if (sp.fwhmNm != fwhm) {
                    fwhm.clear();  // the header can only hold one FWHM list
                }
                rows.push_back(sp.values);
            }
            firstSpectrum = false;
        }
    }
    if (rows.empty()) throwFileError(path, "the library has no spectra to export");

    // Data: float32, little endian (byte order = 0).
    std::string data;
    data.reserve(rows.size() * wavelengths.size() * 4);
    for (const auto& row : rows)
        for (double v : row) {
            const auto bits = std::bit_cast<std::uint32_t>(static_cast<float>(v));
            for (int shift = 0; shift < 32; shift += 8) data += static_cast<char>((bits >> shift) & 0xffu);
        }

    std::string header = "ENVI\n";
    header += "description = {" +
              enviListItem(library.description.empty() ? library.name : library.description) +
              " (written by Spectramap)}\n";
    header += "samples = " + std::to_string(wavelengths.size()) + "\n";
    header += "lines = " + std::to_string(rows.size()) + "\n";
    header += "bands = 1\nheader offset = 0\nfile type = ENVI Spectral Library\ndata type = 4\n";
    header += "interleave = bsq\nbyte order = 0\n";
    header += "wavelength units = Nanometers\n";
    if (valueUnit == "reflectance") header += "reflectance scale factor = 1\n";
    appendList(header, "spectra names", names);
    appendList(header, "wavelength", numberItems(wavelengths));
    if (!fwhm.empty() && fwhm.size() == wavelengths.size()) appendList(header, "fwhm", numberItems(fwhm));

    StagedOutput staged(path);
    const fs::path tempHeader = fs::path(staged.tempPath()).replace_extension(".hdr");
    staged.write(data);
    writeWholeFile(tempHeader, header, fs::path(path).replace_extension(".hdr"));
    staged.commit();
}

}  // namespace spectramap
