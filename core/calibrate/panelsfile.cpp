#include "calibrate/panelsfile.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <algorithm>
#include <cmath>
#include <set>

#include "spectral/import/libraryimport.h"
#include "spectral/resample.h"
#include "util/atomicfile.h"
#include "util/error.h"
#include "util/inputfile.h"
#include "util/jsonfieldreader.h"
#include "util/jsontext.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

constexpr int kPanelsVersion = 1;

}  // namespace

fs::path PanelsFile::resolve(const fs::path& relative) const {
    if (relative.empty() || relative.is_absolute() || file.empty()) return relative;
    return file.parent_path() / relative;
}

PanelsFile panelsFromJson(const std::string& text, const fs::path& sourcePath) {
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(QByteArray::fromStdString(text), &parseError);
    if (parseError.error != QJsonParseError::NoError)
        throwFileError(sourcePath, "not valid JSON (" + parseError.errorString().toStdString() + " at byte " +
                                       std::to_string(parseError.offset) + ")");
    if (!document.isObject()) throwFileError(sourcePath, "a panels file must hold a JSON object");
    const QJsonObject root = document.object();
    if (root.value("format").toString() != QLatin1String(kPanelsFormatName))
        throwFileError(sourcePath,
                       std::string("not a panels file (\"format\" must be \"") + kPanelsFormatName + "\")");
    const QJsonValue version = root.value("version");
    if (!version.isDouble() || version.toDouble() < 1 || version.toDouble() > kPanelsVersion)
        throwFileError(sourcePath, "panels format version " +
                                       (version.isDouble() ? json::number(version.toDouble()) : "(none)") +
                                       " is not one this Spectramap reads (1)");
    if (!root.value("panels").isArray()) throwFileError(sourcePath, "\"panels\" must be an array");
    const QJsonArray panels = root.value("panels").toArray();
    if (panels.isEmpty()) throwFileError(sourcePath, "\"panels\" is empty: a calibration needs a panel");
    PanelsFile out;
    out.file = sourcePath;
    std::set<std::string> names;
    for (qsizetype i = 0; i < panels.size(); ++i) {
        const std::string index = "panels[" + std::to_string(i) + "]";
        if (!panels[i].isObject()) throwFileError(sourcePath, index + " must be an object");
        const QJsonObject object = panels[i].toObject();
        PanelSpec panel;
        panel.name = JsonFieldReader(object, sourcePath, index).string("name");
        const JsonFieldReader field(object, sourcePath, "panel \"" + panel.name + "\"");
        if (panel.name.empty()) field.fail("\"name\" is empty");
        if (!names.insert(panel.name).second) field.fail("the name is used by an earlier panel too");
        panel.frameId = field.integer("frame");
        panel.rect = {field.integer("x"), field.integer("y"), field.integer("width"), field.integer("height")};
        if (panel.rect.width <= 0 || panel.rect.height <= 0)
            field.fail("the rectangle " + std::to_string(panel.rect.width) + " x " +
                       std::to_string(panel.rect.height) + " px is empty");
        if (panel.rect.x < 0 || panel.rect.y < 0)
            field.fail("the rectangle starts outside the frame (x and y must be >= 0)");
        const bool constant = field.hasValue("reflectance"), spectrum = field.hasValue("reflectanceFile");
        if (constant == spectrum)
            field.fail("give exactly one of \"reflectance\" (a fraction) and \"reflectanceFile\" (a spectrum)");
        if (constant) {
            const double r = field.number("reflectance");
            if (!(r > 0 && r <= 1.5))
                field.fail("\"reflectance\" " + json::number(r) +
                           " is not a fraction in (0, 1.5] (a percentage? 95 % is 0.95)");
            panel.reflectance = r;
        } else {
            panel.reflectanceFile = field.string("reflectanceFile");
            if (panel.reflectanceFile.empty()) field.fail("\"reflectanceFile\" is empty");
        }
        out.panels.push_back(std::move(panel));
    }
    return out;
}

PanelsFile loadPanelsFile(const fs::path& path) {
    if (!regularFileIfPresent(path)) throwFileError(path, "the panels file does not exist");
    return panelsFromJson(readUserFile(path), path);
}

std::string panelsToJson(const PanelsFile& panels) {
    std::string out = "{\n  \"format\": " + json::quoted(kPanelsFormatName) + ",\n  \"version\": " +
                      std::to_string(kPanelsVersion) + ",\n  \"panels\": [";
    for (std::size_t i = 0; i < panels.panels.size(); ++i) {
        const PanelSpec& p = panels.panels[i];
        out += i ? ",\n" : "\n";
        out += "    { \"name\": " + json::quoted(p.name) + ", \"frame\": " + std::to_string(p.frameId) +
               ", \"x\": " + std::to_string(p.rect.x) + ", \"y\": " + std::to_string(p.rect.y) +
               ", \"width\": " + std::to_string(p.rect.width) + ", \"height\": " + std::to_string(p.rect.height);
        if (p.reflectance)
            out += ", \"reflectance\": " + json::number(*p.reflectance);
        else
            out += ", \"reflectanceFile\": " + json::quoted(p.reflectanceFile.generic_string());
        out += " }";
    }
    return out + (panels.panels.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

void savePanelsFile(const PanelsFile& panels, const fs::path& path) {
    writeFileAtomically(path, panelsToJson(panels));
}

std::vector<double> panelReflectanceOnBands(const PanelSpec& panel, const PanelsFile& file,
                                            const std::vector<double>& wavelengthsNm,
                                            const std::vector<double>& fwhmNm, int bands) {
    if (panel.reflectance) return std::vector<double>(bands, *panel.reflectance);
    const fs::path path = file.resolve(panel.reflectanceFile);
    if (static_cast<int>(wavelengthsNm.size()) != bands)
        throwFileError(path, "the frames have no wavelengths, so a panel spectrum cannot be put on their bands");
    const SpectralLibrary library = importLibrary(path);
    if (library.empty() || library.classes().front().spectra.empty())
        throwFileError(path, "the panel spectrum file holds no spectrum");
    const ReferenceSpectrum& spectrum = library.classes().front().spectra.front();
    const ResampledSpectrum resampled = resampleSpectrum(spectrum, wavelengthsNm, fwhmNm);
    std::vector<int> missing = resampled.outOfRangeBands;
    missing.insert(missing.end(), resampled.noDataBands.begin(), resampled.noDataBands.end());
    if (!missing.empty()) {
        std::sort(missing.begin(), missing.end());
        throwFileError(path, "the panel spectrum (" + json::number(spectrum.wavelengthsNm.front()) + "-" +
                                 json::number(spectrum.wavelengthsNm.back()) + " nm) does not cover " +
                                 bandList(missing) + " (" + json::number(wavelengthsNm[missing.front()]) +
                                 "-" + json::number(wavelengthsNm[missing.back()]) + " nm)");
    }
    return resampled.values;
}

}  // namespace spectramap
