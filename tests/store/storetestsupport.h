#pragma once
// Shared by the team map tests: demo flights made from one processed demo map (shifted in place and time),
// child processes of spectramap-cli, and the stores under test.
#include <sys/types.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "map/semanticmap.h"

namespace spectramap::test {

// A scratch folder of the running test (created, emptied).
std::filesystem::path scratchDir(const std::string& name);

// The 6-frame demo flight processed once per test program (spectramap-cli demo-data + process).
const SemanticMap& demoMap();

// The map moved by (dxM, dyM) and dtMs later; copies > 0 tiles that many copies side by side (frame and
// feature ids kept unique): a big flight.
SemanticMap shiftedMap(const SemanticMap& map, double dxM, double dyM, std::int64_t dtMs, int copies = 1);

// Areas per class name of a map (m^2).
std::map<std::string, double> areasByName(const SemanticMap& map);

// spectramap-cli with these arguments, started (not waited for); its output goes to logFile.
pid_t spawnCli(const std::vector<std::string>& arguments, const std::filesystem::path& logFile);
// Waits; the exit status (-signal when killed).
int waitChild(pid_t pid);
// Runs and waits.
int runCli(const std::vector<std::string>& arguments, const std::filesystem::path& logFile);

// A fresh PostGIS database on the server the environment names (PGHOST, PGPORT, PGUSER, PGPASSWORD: the
// throw-away cluster tests/store/postgis_tests.sh starts, which sets SPECTRAMAP_TEST_POSTGIS=1); its store
// string "PG:dbname=NAME", nullopt outside that cluster.
std::optional<std::string> freshPostGisStore(const std::string& database);

std::string readText(const std::filesystem::path& path);

}  // namespace spectramap::test
