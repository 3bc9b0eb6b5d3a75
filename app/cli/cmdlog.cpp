// spectramap-cli log info LOG [--log-columns role=column,...] [--json]
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

#include "clicommand.h"
#include "cliparser.h"
#include "flightlog/flightlogreader.h"
#include "util/error.h"
#include "util/utctime.h"

namespace spectramap::cli {

namespace {

std::string utcText(std::int64_t timeUtcUs) {
    return formatUtcTime(timeUtcUs / 1000);
}

QJsonObject positionJson(const LogPositionSample& p) {
    QJsonObject json;
    json["time_utc"] = QString::fromStdString(utcText(p.timeUtcUs));
    json["latitude_deg"] = p.latitudeDeg;
    json["longitude_deg"] = p.longitudeDeg;
    json["altitude_msl_m"] = p.altitudeMslM;
    if (p.heightAboveTakeoffM) json["height_above_takeoff_m"] = *p.heightAboveTakeoffM;
    return json;
}

QJsonObject logJson(const FlightLog& log) {
    QJsonObject json;
    json["file"] = QString::fromStdString(log.path);
    json["format"] = QString::fromStdString(log.format);
    json["start_utc"] = QString::fromStdString(utcText(log.firstUtcUs()));
    json["end_utc"] = QString::fromStdString(utcText(log.lastUtcUs()));
    json["duration_s"] = double(log.lastUtcUs() - log.firstUtcUs()) / 1e6;
    json["positions"] = static_cast<qint64>(log.positions.size());
    json["attitudes"] = static_cast<qint64>(log.attitudes.size());
    json["headings"] = static_cast<qint64>(log.headings.size());
    json["gimbal"] = static_cast<qint64>(log.gimbal.size());
    json["first_position"] = positionJson(log.positions.front());
    json["last_position"] = positionJson(log.positions.back());
    QJsonArray warnings;
    for (const auto& w : log.warnings) warnings.append(QString::fromStdString(w));
    json["warnings"] = warnings;
    return json;
}

void printPosition(const char* label, const LogPositionSample& p) {
    std::printf("%s %.7f, %.7f, %.2f m above sea level at %s\n", label, p.latitudeDeg, p.longitudeDeg,
                p.altitudeMslM, utcText(p.timeUtcUs).c_str());
}

void printText(const FlightLog& log) {
    std::printf("File:       %s\n", log.path.c_str());
    std::printf("Format:     %s\n", log.format.c_str());
    std::printf("Time span:  %s - %s (%.1f s)\n", utcText(log.firstUtcUs()).c_str(),
                utcText(log.lastUtcUs()).c_str(), double(log.lastUtcUs() - log.firstUtcUs()) / 1e6);
    std::printf("Positions:  %zu\n", log.positions.size());
    std::printf("Attitudes:  %zu\n", log.attitudes.size());
    std::printf("Headings:   %zu\n", log.headings.size());
    std::printf("Gimbal:     %zu\n", log.gimbal.size());
    printPosition("First:     ", log.positions.front());
    printPosition("Last:      ", log.positions.back());
    for (const auto& w : log.warnings) std::printf("Warning:    %s\n", w.c_str());
}

int info(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Describe a drone flight log (PX4 ULog, ArduPilot DataFlash .bin, CSV flight record): format, time "
        "span, samples, the track's first and last position, warnings.");
    parser.addPositionalArgument("log", "The flight log.");
    parser.addOption({"log-columns",
                      "For a CSV that is not a DJI flight record: which column holds what, as "
                      "time=...,lat=...,lon=...[,alt=...,yaw=...,height=...,gimbal_yaw=...,gimbal_pitch=...,"
                      "gimbal_roll=...].",
                      "mapping"});
    parser.addOption({"json", "Print JSON instead of text."});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    if (parser.positionalArguments().size() != 1) {
        printError("log info takes exactly one log file (try --help)");
        return kExitUsage;
    }
    LogReadOptions options;
    if (parser.isSet("log-columns")) {
        try {
            options.columns = parseLogColumns(parser.value("log-columns").toStdString());
        } catch (const Error& e) {
            printError(std::string("--log-columns: ") + e.what());
            return kExitUsage;
        }
    }
    const FlightLog log = readFlightLog(pathArgument(parser.positionalArguments().front()).string(), options);
    if (parser.isSet("json"))
        std::printf("%s", QJsonDocument(logJson(log)).toJson(QJsonDocument::Indented).constData());
    else
        printText(log);
    return kExitOk;
}

}  // namespace

int runLog(const QStringList& arguments) {
    const QString action = arguments.size() > 1 ? arguments[1] : QString();
    if (action == "info") {
        QStringList rest = arguments;
        rest.removeAt(1);
        rest[0] += " info";
        return info(rest);
    }
    printError("log wants an action: info (try log info --help)");
    return kExitUsage;
}

}  // namespace spectramap::cli
