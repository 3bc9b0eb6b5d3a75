// spectramap-cli publish --map FLIGHT.gpkg --to STORE [--flight-id ID] [--name NAME]
//                        [--library LIB.json] [--classifier ID] [--threshold T]
#include "clicommand.h"
#include "cliparser.h"
#include "export/mapimport.h"
#include "spectral/import/libraryimport.h"
#include "store/storeconnection.h"
#include "storepublish.h"

namespace spectramap::cli {

int runPublish(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Publish a flight's map (the GeoPackage process wrote) into a team map store: a GeoPackage "
        "(many flights in one file) or PostGIS (PG:service=NAME or PG:dbname=... host=...; the password "
        "from the service file, PGPASSFILE or PGPASSWORD, never on the command line). A flight published "
        "again is replaced in one transaction.");
    parser.addOption({"map", "The flight's map GeoPackage (written by process or the workstation).", "file"});
    parser.addOption({"to", "The store: a .gpkg path or PG:...", "store"});
    parser.addOption({"flight-id", "The flight's id in the store (default: the map file's name).", "id"});
    parser.addOption({"name", "The flight's name (default: its id).", "text"});
    // What the map file does not hold: the run that made it (process --publish fills these itself).
    parser.addOption(
        {"library", "The library the map was classified with (its name and SHA-256 recorded).", "file"});
    parser.addOption({"classifier", "The classifier plugin id the map was made with.", "id"});
    parser.addOption({"threshold", "The threshold it ran with (the classifier's unit).", "t"});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    for (const char* name : {"map", "to"})
        if (!requireOption(parser, name, exitCode)) return exitCode;
    const std::filesystem::path mapPath = pathOption(parser, "map");
    const std::string flightId =
        parser.isSet("flight-id") ? parser.value("flight-id").toStdString() : mapPath.stem().string();
    const std::string name = parser.isSet("name") ? parser.value("name").toStdString() : flightId;
    checkFlightId(flightId);
    const std::unique_ptr<MapStore> store = openStoreForPublish(parser.value("to").toStdString());
    double threshold = 0;
    if (parser.isSet("threshold") && !parseNumberOption(parser, "threshold", threshold)) return kExitUsage;
    const SemanticMap map = readMapGeoPackage(mapPath);
    FlightRecord record = recordForMap(map, flightId, name);
    if (parser.isSet("library")) {
        const std::filesystem::path libraryPath = pathOption(parser, "library");
        const SpectralLibrary library = importLibrary(libraryPath);
        record.libraryName = library.name.empty() ? libraryPath.filename().string() : library.name;
        record.librarySha256 = sha256OfFile(libraryPath);
    }
    record.classifier = parser.value("classifier").toStdString();
    record.threshold = threshold;
    publishAndReport(*store, record, map);
    return kExitOk;
}

}  // namespace spectramap::cli
