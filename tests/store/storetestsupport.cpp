#include "storetestsupport.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "export/mapimport.h"

extern char** environ;

namespace spectramap::test {

namespace fs = std::filesystem;

fs::path scratchDir(const std::string& name) {
    // Under the running test's name: ctest -j runs each test in its own process at the same time.
    std::string test = "none";
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
        test = std::string(info->test_suite_name()) + "." + info->name();
    std::replace(test.begin(), test.end(), '/', '_');
    const fs::path dir = fs::path(SPECTRAMAP_STORE_TEST_WORK) / test / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

const SemanticMap& demoMap() {
    static const SemanticMap map = [] {
        const fs::path dir = scratchDir("demo");
        const fs::path log = dir / "demo.log";
        if (runCli({"demo-data", "--out", (dir / "flight").string(), "--frames", "6", "--size", "64x64",
                    "--bands", "40"},
                   log) != 0 ||
            runCli({"process", "--flight", (dir / "flight").string(), "--measure", "sam", "--out",
                    (dir / "map.gpkg").string()},
                   log) != 0)
            throw std::runtime_error("the demo flight did not process: " + readText(log));
        return readMapGeoPackage(dir / "map.gpkg");
    }();
    return map;
}

namespace {

void shiftGeometry(OGRGeometry& g, double dx, double dy) {
    const auto type = wkbFlatten(g.getGeometryType());
    if (type == wkbMultiPolygon) {
        for (OGRPolygon* p : *g.toMultiPolygon()) shiftGeometry(*p, dx, dy);
    } else if (type == wkbPolygon) {
        for (OGRLinearRing* ring : *g.toPolygon())
            for (int i = 0; i < ring->getNumPoints(); ++i)
                ring->setPoint(i, ring->getX(i) + dx, ring->getY(i) + dy);
    }
}

}  // namespace

SemanticMap shiftedMap(const SemanticMap& map, double dxM, double dyM, std::int64_t dtMs, int copies) {
    OGREnvelope extent;
    for (const MapFootprint& fp : map.footprints()) {
        OGREnvelope e;
        fp.polygon().getEnvelope(&e);
        extent.Merge(e);
    }
    const double tileM = extent.MaxX - extent.MinX + 10;
    std::vector<MapFootprint> footprints;
    std::vector<MapFeature> features;
    for (int k = 0; k < copies; ++k) {
        const double dx = dxM + k * tileM;
        for (MapFootprint fp : map.footprints()) {
            fp.frameId += 1000 * k;
            fp.timeUtcMs += dtMs + 60000 * k;
            fp.centre.eastingM += dx;
            fp.centre.northingM += dyM;
            for (UtmPoint& c : fp.outline) {
                c.eastingM += dx;
                c.northingM += dyM;
            }
            footprints.push_back(fp);
        }
        for (const auto& [id, f] : map.features()) {
            MapFeature copy = f;
            copy.id = id + 100000 * k;
            copy.frameIds.clear();
            for (int frame : f.frameIds) copy.frameIds.insert(frame + 1000 * k);
            shiftGeometry(copy.geometry, dx, dyM);
            features.push_back(std::move(copy));
        }
    }
    return SemanticMap::restore(map.zone(), map.classes(), std::move(footprints), std::move(features));
}

std::map<std::string, double> areasByName(const SemanticMap& map) {
    std::map<std::string, double> out;
    for (const auto& [id, f] : map.features()) out[f.className] += f.areaM2;
    return out;
}

pid_t spawnCli(const std::vector<std::string>& arguments, const fs::path& logFile) {
    std::vector<std::string> all{SPECTRAMAP_CLI};
    all.insert(all.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, logFile.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    pid_t pid = 0;
    const int rc = posix_spawn(&pid, SPECTRAMAP_CLI, &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) throw std::runtime_error("cannot start spectramap-cli");
    return pid;
}

int waitChild(pid_t pid) {
    int status = 0;
    if (waitpid(pid, &status, 0) != pid) return -1000;
    if (WIFSIGNALED(status)) return -WTERMSIG(status);
    return WEXITSTATUS(status);
}

int runCli(const std::vector<std::string>& arguments, const fs::path& logFile) {
    return waitChild(spawnCli(arguments, logFile));
}

std::optional<std::string> freshPostGisStore(const std::string& database) {
    // Only the throw-away cluster: a developer's own PGHOST must never see these drops.
    const char* enabled = std::getenv("SPECTRAMAP_TEST_POSTGIS");
    if (!enabled || std::string(enabled) != "1") return std::nullopt;
    const std::string create = "dropdb --if-exists " + database + " && createdb " + database +
                               " && psql -q -d " + database + " -c 'CREATE EXTENSION postgis' >/dev/null";
    if (std::system(create.c_str()) != 0) throw std::runtime_error("cannot create the database " + database);
    return "PG:dbname=" + database;
}

std::string readText(const fs::path& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace spectramap::test
