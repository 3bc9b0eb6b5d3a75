#include "source/inputkind.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cctype>
#include <fstream>

#include "source/flight.h"
#include "util/error.h"

namespace spectramap {

namespace fs = std::filesystem;

namespace {

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return ext;
}

std::string headOf(const fs::path& path, std::size_t bytes) {
    std::ifstream in(path, std::ios::binary);
    std::string head(bytes, '\0');
    in.read(head.data(), static_cast<std::streamsize>(bytes));
    head.resize(static_cast<std::size_t>(std::max<std::streamsize>(0, in.gcount())));
    return head;
}

bool containsCaseless(std::string text, const std::string& lowerNeedle) {
    std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
    return text.find(lowerNeedle) != std::string::npos;
}

// A Spectramap JSON file: a flight has "frames", a library "classes".
InputKind jsonKind(const fs::path& path) {
    QFile file(QString::fromStdString(path.string()));
    if (!file.open(QIODevice::ReadOnly)) throwFileError(path, "cannot read: " + file.errorString().toStdString());
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
    if (doc.isNull())
        throwFileError(path, "not valid JSON: " + parseError.errorString().toStdString() + " at byte " +
                                 std::to_string(parseError.offset));
    const QJsonObject root = doc.object();
    if (root.contains("frames")) return InputKind::Flight;
    if (root.contains("classes")) return InputKind::LibraryJson;
    throwFileError(path, "a JSON file that is neither a Spectramap flight (no \"frames\") nor a spectral "
                         "library (no \"classes\")");
}

}  // namespace

DetectedInput detectInputKind(const fs::path& path) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throwFileError(path, "does not exist");
    if (fs::is_directory(path, ec)) {
        const fs::path flightFile = path / kFlightFileName;
        if (!fs::is_regular_file(flightFile, ec))
            throwFileError(path, std::string("is a folder without ") + kFlightFileName +
                                     ": open a flight folder, a flight file, a cube or a library");
        return {InputKind::Flight, flightFile};
    }
    if (!fs::is_regular_file(path, ec)) throwFileError(path, "is not a regular file");

    const std::string ext = lowerExtension(path);
    if (ext == ".json") return {jsonKind(path), path};
    if (ext == ".sli" || ext == ".csv" || ext == ".txt") return {InputKind::LibraryImport, path};
    if (ext == ".hdr")  // an ENVI header: of a spectral library or of a cube
        return {containsCaseless(headOf(path, 8192), "spectral library") ? InputKind::LibraryImport
                                                                           : InputKind::Cube,
                path};
    // Everything else is handed to the cube reader, which says clearly what it cannot read.
    return {InputKind::Cube, path};
}

}  // namespace spectramap
