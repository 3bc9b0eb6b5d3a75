// spectramap-cli flights --store STORE [--json] [--remove FLIGHT_ID] [--changes OLDER,NEWER]
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

#include "clicommand.h"
#include "cliparser.h"
#include "store/mapstore.h"
#include "util/utctime.h"

namespace spectramap::cli {

namespace {

QJsonObject flightJson(const FlightSummary& s) {
    const FlightRecord& r = s.record;
    QJsonObject areas;
    for (const auto& [name, areaM2] : s.classAreasM2) areas[QString::fromStdString(name)] = areaM2;
    return QJsonObject{{"flight_id", QString::fromStdString(r.flightId)},
                       {"name", QString::fromStdString(r.name)},
                       {"start_utc", QString::fromStdString(formatUtcTime(r.startUtcMs))},
                       {"end_utc", QString::fromStdString(formatUtcTime(r.endUtcMs))},
                       {"n_frames", r.frameCount},
                       {"n_features", s.featureCount},
                       {"library", QString::fromStdString(r.libraryName)},
                       {"library_sha256", QString::fromStdString(r.librarySha256)},
                       {"classifier", QString::fromStdString(r.classifier)},
                       {"threshold", r.threshold},
                       {"version", QString::fromStdString(r.spectramapVersion)},
                       {"processed_by", QString::fromStdString(r.processedBy)},
                       {"processed_at", QString::fromStdString(formatUtcTime(r.processedAtUtcMs))},
                       {"class_areas_m2", areas}};
}

void printAreas(const std::map<std::string, double>& areas) {
    for (const auto& [name, areaM2] : areas) std::printf("    %-24s %12.1f m^2\n", name.c_str(), areaM2);
}

}  // namespace

int runFlights(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "List the flights of a team map store with their areas per class and the latest map's, remove a "
        "flight, or show the class changes between two flights.");
    parser.addOption({"store", "The store: a .gpkg path or PG:...", "store"});
    parser.addOption({"json", "Print JSON."});
    parser.addOption({"remove", "Remove this flight (and refresh the latest and changes layers).", "id"});
    parser.addOption(
        {"changes", "Class transitions from flight OLDER to NEWER on their overlap.", "older,newer"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    if (!requireOption(parser, "store", exitCode)) return exitCode;
    if (parser.isSet("remove") && parser.isSet("changes")) {
        printError("give --remove or --changes, not both");
        return kExitUsage;
    }
    const std::unique_ptr<MapStore> store = MapStore::open(parser.value("store").toStdString());
    if (parser.isSet("remove")) {
        const std::string id = parser.value("remove").toStdString();
        store->removeFlight(id);
        std::printf("removed flight %s from %s\n", id.c_str(), store->displayName().c_str());
        return kExitOk;
    }
    if (parser.isSet("changes")) {
        const QStringList pair = parser.value("changes").split(',');
        if (pair.size() != 2) {
            printError("--changes wants two flight ids: OLDER,NEWER");
            return kExitUsage;
        }
        const std::vector<ClassChange> changes =
            store->changesBetween(pair[0].toStdString(), pair[1].toStdString());
        if (parser.isSet("json")) {
            QJsonArray rows;
            for (const ClassChange& c : changes)
                rows.append(QJsonObject{{"from_flight", QString::fromStdString(c.fromFlight)},
                                        {"to_flight", QString::fromStdString(c.toFlight)},
                                        {"from_class", QString::fromStdString(c.fromClass)},
                                        {"to_class", QString::fromStdString(c.toClass)},
                                        {"area_m2", c.areaM2}});
            std::printf("%s", QJsonDocument(rows).toJson().constData());
            return kExitOk;
        }
        std::printf("%zu class changes from %s to %s:\n", changes.size(), pair[0].toUtf8().constData(),
                    pair[1].toUtf8().constData());
        for (const ClassChange& c : changes)
            std::printf("  %-20s -> %-20s %12.1f m^2\n", c.fromClass.c_str(), c.toClass.c_str(), c.areaM2);
        return kExitOk;
    }
    const std::vector<FlightSummary> flights = store->listFlights();
    const std::map<std::string, double> latest = store->latestClassAreasM2();
    if (parser.isSet("json")) {
        QJsonArray list;
        for (const FlightSummary& s : flights) list.append(flightJson(s));
        QJsonObject areas;
        for (const auto& [name, areaM2] : latest) areas[QString::fromStdString(name)] = areaM2;
        const QJsonObject out{{"store", QString::fromStdString(store->displayName())},
                              {"flights", list},
                              {"latest_class_areas_m2", areas}};
        std::printf("%s", QJsonDocument(out).toJson().constData());
        return kExitOk;
    }
    std::printf("%zu flights in %s:\n", flights.size(), store->displayName().c_str());
    for (const FlightSummary& s : flights) {
        const FlightRecord& r = s.record;
        std::printf("  %s \"%s\" %s .. %s, %d frames, %d features, by %s at %s\n", r.flightId.c_str(),
                    r.name.c_str(), formatUtcTime(r.startUtcMs).c_str(), formatUtcTime(r.endUtcMs).c_str(),
                    r.frameCount, s.featureCount, r.processedBy.c_str(),
                    formatUtcTime(r.processedAtUtcMs).c_str());
        printAreas(s.classAreasM2);
    }
    std::printf("  latest:\n");
    printAreas(latest);
    return kExitOk;
}

}  // namespace spectramap::cli
