#include "cliparser.h"

#include <QFile>

#include <cmath>
#include <cstdio>
#include <string_view>
#include <vector>

#include "cube/userraster.h"

namespace spectramap::cli {

namespace {
std::vector<std::string>& rawArguments() {
    static std::vector<std::string> arguments;
    return arguments;
}
}  // namespace

void keepRawArguments(int argc, char** argv) {
    rawArguments().assign(argv, argv + argc);
}

std::filesystem::path pathArgument(const QString& value) {
    for (const std::string& raw : rawArguments()) {
        std::string_view candidate = raw;
        if (QString::fromLocal8Bit(candidate.data(), qsizetype(candidate.size())) == value)
            return std::string(candidate);
        const auto equals = candidate.find('=');
        if (candidate.rfind("--", 0) != 0 || equals == std::string_view::npos) continue;
        candidate.remove_prefix(equals + 1);
        if (QString::fromLocal8Bit(candidate.data(), qsizetype(candidate.size())) == value)
            return std::string(candidate);
    }
    return QFile::encodeName(value).toStdString();
}

std::filesystem::path pathOption(const QCommandLineParser& parser, const QString& name) {
    return pathArgument(parser.value(name));
}

bool parseOrExplain(QCommandLineParser& parser, const QStringList& arguments, int& exitCode) {
    parser.addHelpOption();
    // Every command that reads a cube or a label raster takes it; a VRT is refused without it.
    parser.addOption(
        {"allow-vrt",
         "Also read cubes and label rasters that are GDAL VRT files (their sources must be local "
         "ENVI, GeoTIFF or VRT files; no /vsi path, no network). Same as SPECTRAMAP_ALLOW_VRT=1."});
    if (!parser.parse(arguments)) {
        printError(parser.errorText().toStdString() + " (try --help)");
        exitCode = 2;
        return false;
    }
    if (parser.isSet("help")) {
        std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
        exitCode = 0;
        return false;
    }
    if (parser.isSet("allow-vrt")) setUserVrtAllowed(true);
    return true;
}

void printError(const std::string& message) {
    std::fprintf(stderr, "spectramap-cli: %s\n", message.c_str());
}

bool requireOption(const QCommandLineParser& parser, const QString& name, int& exitCode) {
    if (parser.isSet(name)) return true;
    printError("missing required option --" + name.toStdString() + " (try --help)");
    exitCode = 2;
    return false;
}

bool parseNumberOption(const QCommandLineParser& parser, const QString& name, double& out) {
    bool ok = false;
    out = parser.value(name).toDouble(&ok);
    if (!ok)
        printError("--" + name.toStdString() + " wants a number, not '" + parser.value(name).toStdString() +
                   "'");
    return ok;
}

void addSourceOption(QCommandLineParser& parser) {
    parser.addOption(
        {"source-option",
         "A setting the source plugin declares, KEY=VALUE (repeatable; each plugin's keys, types, "
         "units and defaults: spectramap-cli sources).",
         "key=value"});
}

bool parseSourceOptions(const QCommandLineParser& parser, SourceOptions& options, const char* optionName) {
    for (const QString& entry : parser.values(optionName)) {
        const qsizetype eq = entry.indexOf('=');
        if (eq <= 0) {
            printError(std::string("--") + optionName + " wants KEY=VALUE, not \"" + entry.toStdString() +
                       "\"");
            return false;
        }
        options[entry.left(eq).toStdString()] = entry.mid(eq + 1).toStdString();
    }
    return true;
}

bool parseThreshold(const QString& text, const std::string& unit, double& value) {
    QString t = text.trimmed();
    double factor = 1.0;
    for (const QString& suffix : {QStringLiteral("deg"), QStringLiteral("°")})
        if (t.endsWith(suffix)) {
            if (unit != "rad") return false;
            t.chop(suffix.size());
            factor = M_PI / 180.0;
        }
    bool ok = false;
    value = t.toDouble(&ok) * factor;
    return ok && value >= 0;
}

bool parseSize(const QString& text, int& width, int& height) {
    const QStringList parts = text.toLower().split('x');
    if (parts.size() != 2) return false;
    bool okW = false, okH = false;
    width = parts[0].toInt(&okW);
    height = parts[1].toInt(&okH);
    return okW && okH && width > 0 && height > 0;
}

}  // namespace spectramap::cli
