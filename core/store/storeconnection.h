#pragma once
// What a map store string names, and its text made safe to print.
//
// A store is a GeoPackage path ("team.gpkg") or a PostGIS database in OGR's form ("PG:service=team",
// "PG:dbname=maps host=db.example"). Credentials belong in the libpq service file (~/.pg_service.conf),
// the password file (PGPASSFILE, ~/.pgpass) or the environment (PGPASSWORD); libpq still accepts
// "password=..." in the string, so every message that shows a store string shows it redacted.
#include <string>

namespace spectramap {

enum class StoreKind { GeoPackage, PostGis };

StoreKind storeKindOf(const std::string& store);

// The text with every libpq password hidden: "password=secret" and "password='se cret'" become
// "password=***", and the password of a URI (postgresql://user:secret@host) becomes "***". Applied to every
// message the store code throws, since GDAL's own errors may quote the connection string.
std::string redactPassword(const std::string& text);

// Flight ids are letters, digits, '.', '_' and '-', 1 to 64 characters: they go into attribute filters and
// lock keys, and are what a GIS user types to filter. Throws Error naming the id otherwise.
void checkFlightId(const std::string& flightId);

}  // namespace spectramap
