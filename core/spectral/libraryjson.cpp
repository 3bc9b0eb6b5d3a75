#include "spectral/libraryjson.h"

#include <QByteArray>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QJsonValue>
#include <QString>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>

#include "util/atomicfile.h"
#include "util/error.h"
#include "util/inputfile.h"
#include "util/jsontext.h"

// Writing is done by hand rather than with QJsonDocument::toJson: numeric arrays stay on one line (a
// 2151-channel spectrum would otherwise take 2151 lines) and every double is written with std::to_chars'
// shortest form, which reads back bit for bit. Reading uses QJsonDocument, whose number parser is exact
// (tested in test_library_json.cpp). JSON has no NaN: non-finite values (bad-value NaNs of imported records)
// are written as null and read back as NaN.

namespace spectramap {

namespace {

constexpr const char* kFormatName = "spectramap-library";

// -----------------------------------------------------------------------------------------------------
// writing

void appendString(std::string& out, const std::string& text) {
    // Through QString so that what is written is valid UTF-8 (names from old headers may be Latin-1).
    out += json::quoted(QString::fromStdString(text).toUtf8().toStdString());
}

// NaN (a bad value in an imported spectrum) has no JSON form: null, read back as NaN.
void appendNumber(std::string& out, double value) {
    out += std::isfinite(value) ? json::number(value) : "null";
}

void appendNumbers(std::string& out, const std::vector<double>& values) {
    out += '[';
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (i) out += ", ";
        appendNumber(out, values[i]);
    }
    out += ']';
}

// Writes `"key": ` at the given indentation, with the separator for the previous member.
class ObjectWriter {
  public:
    ObjectWriter(std::string& out, int indent) : out_(out), indent_(indent) { out_ += "{"; }
    std::string& key(const char* name) {
        out_ += first_ ? "\n" : ",\n";
        first_ = false;
        out_.append(static_cast<std::size_t>(indent_ + 2), ' ');
        appendString(out_, name);
        out_ += ": ";
        return out_;
    }
    void string(const char* name, const std::string& value) { appendString(key(name), value); }
    void integer(const char* name, long long value) { key(name) += std::to_string(value); }
    void number(const char* name, double value) { appendNumber(key(name), value); }
    void close() {
        out_ += "\n";
        out_.append(static_cast<std::size_t>(indent_), ' ');
        out_ += "}";
    }

  private:
    std::string& out_;
    int indent_;
    bool first_ = true;
};

void appendSpectrum(std::string& out, const ReferenceSpectrum& spectrum, int indent) {
    ObjectWriter w(out, indent);
    appendNumbers(w.key("wavelengthsNm"), spectrum.wavelengthsNm);
    if (!spectrum.fwhmNm.empty()) appendNumbers(w.key("fwhmNm"), spectrum.fwhmNm);
    appendNumbers(w.key("values"), spectrum.values);
    w.string("valueUnit", spectrum.valueUnit);

    const Provenance& p = spectrum.provenance;
    std::string& pout = w.key("provenance");
    ObjectWriter pw(pout, indent + 2);
    pw.string("kind", provenanceKindName(p.kind));
    pw.string("file", p.file);
    pw.string("record", p.record);
    pw.integer("frame", p.frame);
    pw.integer("x", p.x);
    pw.integer("y", p.y);
    pw.integer("pixelCount", p.pixelCount);
    pw.number("scaleApplied", p.scaleApplied);
    pw.string("note", p.note);
    pw.close();
    w.close();
}

// The rules a library must follow to be written; the reader enforces the same ones, so that whatever saves
// also loads.
void checkWritable(const SpectralLibrary& library) {
    std::set<int> ids;
    std::set<std::string> names;
    for (const SpectralClass& cls : library.classes()) {
        const std::string where = "class \"" + cls.name + "\"";
        if (cls.name.empty()) throw Error("a class without a name cannot be saved");
        if (cls.id < 1 || cls.id > 65535)
            throw Error(where + " has id " + std::to_string(cls.id) + ", not 1-65535");
        if (!ids.insert(cls.id).second) throw Error("two classes share the id " + std::to_string(cls.id));
        if (!names.insert(cls.name).second) throw Error("two classes share the name \"" + cls.name + "\"");
        for (std::size_t s = 0; s < cls.spectra.size(); ++s) {
            const ReferenceSpectrum& sp = cls.spectra[s];
            const std::string spWhere = where + ", spectrum " + std::to_string(s + 1);
            if (!sp.wavelengthsNm.empty() && sp.wavelengthsNm.size() != sp.values.size())
                throw Error(spWhere + " has " + std::to_string(sp.values.size()) + " values but " +
                            std::to_string(sp.wavelengthsNm.size()) + " wavelengths");
            if (!sp.fwhmNm.empty() && sp.fwhmNm.size() != sp.values.size())
                throw Error(spWhere + " has " + std::to_string(sp.values.size()) + " values but " +
                            std::to_string(sp.fwhmNm.size()) + " FWHM entries");
            for (double w : sp.wavelengthsNm)
                if (!std::isfinite(w)) throw Error(spWhere + " has a wavelength that is not a finite number");
            if (!std::isfinite(sp.provenance.scaleApplied))
                throw Error(spWhere + ": the provenance scale is not a finite number");
        }
    }
}

// -----------------------------------------------------------------------------------------------------
// reading

class JsonReader {
  public:
    explicit JsonReader(const std::string& sourceName) : source_(sourceName) {}

    [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
        throwFileError(source_, where.empty() ? problem : where + ": " + problem);
    }

    QJsonValue member(const QJsonObject& object, const char* key, const std::string& where,
                      bool required) const {
        const QJsonValue value = object.value(QLatin1String(key));
        if (required && value.isUndefined()) fail(where, std::string("the field \"") + key + "\" is missing");
        return value;
    }

    std::string string(const QJsonObject& object, const char* key, const std::string& where,
                       bool required) const {
        const QJsonValue value = member(object, key, where, required);
        if (value.isUndefined()) return {};
        if (!value.isString()) fail(where, std::string("\"") + key + "\" must be a string");
        return value.toString().toStdString();
    }

    int integer(const QJsonObject& object, const char* key, const std::string& where, bool required,
                int fallback) const {
        const QJsonValue value = member(object, key, where, required);
        if (value.isUndefined()) return fallback;
        const double number = value.toDouble(std::nan(""));
        if (!value.isDouble() || std::trunc(number) != number || number < std::numeric_limits<int>::min() ||
            number > std::numeric_limits<int>::max())
            fail(where, std::string("\"") + key + "\" must be an integer");
        return static_cast<int>(number);
    }

    double number(const QJsonObject& object, const char* key, const std::string& where,
                  double fallback) const {
        const QJsonValue value = member(object, key, where, false);
        if (value.isUndefined()) return fallback;
        if (!value.isDouble()) fail(where, std::string("\"") + key + "\" must be a number");
        return value.toDouble();
    }

    QJsonObject object(const QJsonValue& value, const std::string& where) const {
        if (!value.isObject()) fail(where, "must be an object");
        return value.toObject();
    }

    QJsonArray array(const QJsonObject& object, const char* key, const std::string& where,
                     bool required) const {
        const QJsonValue value = member(object, key, where, required);
        if (value.isUndefined()) return {};
        if (!value.isArray()) fail(where, std::string("\"") + key + "\" must be an array");
        return value.toArray();
    }

    // null stands for NaN where allowNull (bad values); wavelengths must be real numbers.
    std::vector<double> numbers(const QJsonObject& object, const char* key, const std::string& where,
                                bool required, bool allowNull) const {
        const QJsonArray items = array(object, key, where, required);
        std::vector<double> out;
        out.reserve(static_cast<std::size_t>(items.size()));
        for (qsizetype i = 0; i < items.size(); ++i) {
            const QJsonValue item = items.at(i);
            if (item.isDouble()) {
                out.push_back(item.toDouble());
            } else if (item.isNull() && allowNull) {
                out.push_back(std::nan(""));
            } else {
                fail(where, std::string("\"") + key + "\"[" + std::to_string(i) + "] must be a number" +
                                (allowNull ? " or null" : ""));
            }
        }
        return out;
    }

  private:
    std::string source_;
};

ReferenceSpectrum readSpectrum(const JsonReader& r, const QJsonObject& object, const std::string& where) {
    ReferenceSpectrum sp;
    sp.wavelengthsNm = r.numbers(object, "wavelengthsNm", where, true, false);
    sp.fwhmNm = r.numbers(object, "fwhmNm", where, false, true);
    sp.values = r.numbers(object, "values", where, true, true);
    sp.valueUnit = r.string(object, "valueUnit", where, false);
    if (!sp.wavelengthsNm.empty() && sp.wavelengthsNm.size() != sp.values.size())
        r.fail(where, std::to_string(sp.values.size()) + " values but " +
                          std::to_string(sp.wavelengthsNm.size()) + " wavelengths");
    if (!sp.fwhmNm.empty() && sp.fwhmNm.size() != sp.values.size())
        r.fail(where, std::to_string(sp.values.size()) + " values but " + std::to_string(sp.fwhmNm.size()) +
                          " FWHM entries");

    const QJsonValue provenanceValue = r.member(object, "provenance", where, false);
    if (!provenanceValue.isUndefined()) {
        const std::string pWhere = where + ".provenance";
        const QJsonObject po = r.object(provenanceValue, pWhere);
        Provenance& p = sp.provenance;
        const std::string kindName = r.string(po, "kind", pWhere, true);
        const auto kind = provenanceKindFromName(kindName);
        if (!kind)
            r.fail(pWhere,
                   "unknown kind \"" + kindName + "\" (expected pixel, import, label-mean or manual)");
        p.kind = *kind;
        p.file = r.string(po, "file", pWhere, false);
        p.record = r.string(po, "record", pWhere, false);
        p.frame = r.integer(po, "frame", pWhere, false, -1);
        p.x = r.integer(po, "x", pWhere, false, -1);
        p.y = r.integer(po, "y", pWhere, false, -1);
        p.pixelCount = r.integer(po, "pixelCount", pWhere, false, 0);
        p.scaleApplied = r.number(po, "scaleApplied", pWhere, 1.0);
        p.note = r.string(po, "note", pWhere, false);
    }
    return sp;
}

// 1-based line and column of a byte offset, for parse errors a user can find in an editor.
std::string lineAndColumn(const std::string& text, qsizetype offset) {
    int line = 1, column = 1;
    for (qsizetype i = 0; i < offset && i < static_cast<qsizetype>(text.size()); ++i) {
        if (text[static_cast<std::size_t>(i)] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

}  // namespace

std::string libraryToJson(const SpectralLibrary& library) {
    checkWritable(library);
    std::string out;
    ObjectWriter top(out, 0);
    top.string("format", kFormatName);
    top.integer("version", kLibrarySchemaVersion);
    top.string("name", library.name);
    top.string("description", library.description);
    std::string& classes = top.key("classes");
    classes += '[';
    for (std::size_t c = 0; c < library.classes().size(); ++c) {
        const SpectralClass& cls = library.classes()[c];
        classes += c ? ",\n    " : "\n    ";
        ObjectWriter cw(classes, 4);
        cw.integer("id", cls.id);
        cw.string("name", cls.name);
        cw.string("colour", toHex(cls.colour));
        cw.string("instanceLabel", cls.instanceLabel);
        std::string& spectra = cw.key("spectra");
        spectra += '[';
        for (std::size_t s = 0; s < cls.spectra.size(); ++s) {
            spectra += s ? ",\n        " : "\n        ";
            appendSpectrum(spectra, cls.spectra[s], 8);
        }
        spectra += cls.spectra.empty() ? "]" : "\n      ]";
        cw.close();
    }
    classes += library.classes().empty() ? "]" : "\n  ]";
    top.close();
    out += '\n';
    return out;
}

SpectralLibrary libraryFromJson(const std::string& json, const std::string& sourceName) {
    const JsonReader r(sourceName);
    QJsonParseError parseError;
    const QJsonDocument document =
        QJsonDocument::fromJson(QByteArray(json.data(), static_cast<qsizetype>(json.size())), &parseError);
    if (parseError.error != QJsonParseError::NoError)
        r.fail("", "not valid JSON: " + parseError.errorString().toStdString() + " at " +
                       lineAndColumn(json, parseError.offset) + " (offset " +
                       std::to_string(parseError.offset) + ")");
    if (!document.isObject()) r.fail("", "not a Spectramap library: the JSON document is not an object");
    const QJsonObject top = document.object();

    const QJsonValue format = top.value(QLatin1String("format"));
    if (!format.isString() || format.toString() != QLatin1String(kFormatName))
        r.fail("", std::string("not a Spectramap library (expected \"format\": \"") + kFormatName + "\")");
    const int version = r.integer(top, "version", "", true, 0);
    if (version > kLibrarySchemaVersion)
        r.fail("", "written by a newer Spectramap: schema version " + std::to_string(version) +
                       ", this build reads up to " + std::to_string(kLibrarySchemaVersion));
    if (version < 1) r.fail("", "unsupported schema version " + std::to_string(version));

    SpectralLibrary library;
    library.name = r.string(top, "name", "", false);
    library.description = r.string(top, "description", "", false);

    const QJsonArray classes = r.array(top, "classes", "", true);
    std::set<int> ids;
    std::set<std::string> names;
    for (qsizetype c = 0; c < classes.size(); ++c) {
        const std::string where = "classes[" + std::to_string(c) + "]";
        const QJsonObject co = r.object(classes.at(c), where);
        SpectralClass cls;
        cls.id = r.integer(co, "id", where, true, 0);
        cls.name = r.string(co, "name", where, true);
        const std::string named = where + " (\"" + cls.name + "\")";
        if (cls.name.empty()) r.fail(where, "the class name is empty");
        if (cls.id < 1 || cls.id > 65535)
            r.fail(named, "id " + std::to_string(cls.id) + " is not in 1-65535");
        if (!ids.insert(cls.id).second) r.fail(named, "duplicate class id " + std::to_string(cls.id));
        if (!names.insert(cls.name).second) r.fail(named, "duplicate class name \"" + cls.name + "\"");
        const std::string colourText = r.string(co, "colour", named, true);
        const auto colour = rgbFromHex(colourText);
        if (!colour) r.fail(named, "bad colour \"" + colourText + "\" (expected #rrggbb)");
        cls.colour = *colour;
        cls.instanceLabel = r.string(co, "instanceLabel", named, false);
        const QJsonArray spectra = r.array(co, "spectra", named, true);
        for (qsizetype s = 0; s < spectra.size(); ++s) {
            const std::string spWhere = named + ".spectra[" + std::to_string(s) + "]";
            cls.spectra.push_back(readSpectrum(r, r.object(spectra.at(s), spWhere), spWhere));
        }
        library.addClass(std::move(cls));
    }
    return library;
}

void saveLibraryJson(const SpectralLibrary& library, const std::filesystem::path& path) {
    std::string json;
    try {
        json = libraryToJson(library);
    } catch (const Error& e) {
        throwFileError(path, std::string("cannot be saved: ") + e.what());
    }
    writeFileAtomically(path, json);
}

SpectralLibrary loadLibraryJson(const std::filesystem::path& path) {
    return libraryFromJson(readUserFile(path), path.string());
}

}  // namespace spectramap
