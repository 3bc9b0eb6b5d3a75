#include "cliparser.h"

#include <cmath>
#include <cstdio>

namespace spectramap::cli {

bool parseOrExplain(QCommandLineParser& parser, const QStringList& arguments, int& exitCode) {
    parser.addHelpOption();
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
