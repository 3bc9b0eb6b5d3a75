// The team map store against a real GeoPackage and a real PostGIS server (no mocks): three partly
// overlapping demo flights published by concurrent processes, republish, kill -9 mid-publish, bad stores.
#include <gtest/gtest.h>
#include <ogrsf_frmts.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <random>
#include <thread>

#include "export/mapexport.h"
#include "store/mapstore.h"
#include "storetestsupport.h"
#include "util/error.h"
#include "util/gdalsupport.h"

namespace spectramap {

// gtest names the parameter in test names (ctest -N) by this.
void PrintTo(StoreKind kind, std::ostream* os) {
    *os << (kind == StoreKind::GeoPackage ? "GeoPackage" : "PostGIS");
}

namespace {

namespace fs = std::filesystem;
using test::areasByName;

// Three flights over the demo ground: B 12 m east of A, an hour later; C 8 m north of A, a day later.
struct ThreeFlights {
    fs::path a, b, c;
};

ThreeFlights writeThreeFlights(const fs::path& dir) {
    const SemanticMap& demo = test::demoMap();
    ThreeFlights files{dir / "A.gpkg", dir / "B.gpkg", dir / "C.gpkg"};
    writeMapGeoPackage(demo, files.a);
    writeMapGeoPackage(test::shiftedMap(demo, 12, 0, 3600 * 1000), files.b);
    writeMapGeoPackage(test::shiftedMap(demo, 0, 8, 24 * 3600 * 1000), files.c);
    return files;
}

const FlightSummary* findFlight(const std::vector<FlightSummary>& flights, const std::string& id) {
    for (const FlightSummary& f : flights)
        if (f.record.flightId == id) return &f;
    return nullptr;
}

// The latest layer cuts features to their flight's coverage: features reach past the footprints by the
// 1 mm grid's rounding, a few cm^2 in 1700 m^2.
constexpr double kLatestTolerance = 1e-4;

bool sameAreas(const std::map<std::string, double>& a, const std::map<std::string, double>& b, double rel) {
    if (a.size() != b.size()) return false;
    for (const auto& [name, area] : a) {
        auto it = b.find(name);
        if (it == b.end() || std::abs(it->second - area) > rel * std::max(area, 1e-9)) return false;
    }
    return true;
}

double total(const std::map<std::string, double>& areas) {
    double sum = 0;
    for (const auto& [name, area] : areas) sum += area;
    return sum;
}

// The store a test uses: a fresh GeoPackage path or a fresh PostGIS database.
class StoreTest : public ::testing::TestWithParam<StoreKind> {
  protected:
    std::string freshStore(const std::string& name) {
        if (GetParam() == StoreKind::GeoPackage)
            return (test::scratchDir("gpkg_" + name) / "team.gpkg").string();
        const auto store = test::freshPostGisStore("spm_" + name);
        if (!store) return {};
        return *store;
    }
    void SetUp() override {
        const char* enabled = std::getenv("SPECTRAMAP_TEST_POSTGIS");
        if (GetParam() == StoreKind::PostGis && !(enabled && std::string(enabled) == "1"))
            GTEST_SKIP() << "no PostgreSQL server: the PostGIS tests run through `ctest -R store.postgis` "
                            "(tests/store/postgis_tests.sh starts a throw-away cluster)";
    }
};

// Publishes the three flights, A and B by two processes at once, then C; the latest layer's areas.
std::map<std::string, double> publishThree(const std::string& store, const fs::path& dir) {
    const ThreeFlights files = writeThreeFlights(dir);
    const pid_t a = test::spawnCli({"publish", "--map", files.a.string(), "--to", store}, dir / "a.log");
    const pid_t b = test::spawnCli({"publish", "--map", files.b.string(), "--to", store}, dir / "b.log");
    EXPECT_EQ(test::waitChild(a), 0) << test::readText(dir / "a.log");
    EXPECT_EQ(test::waitChild(b), 0) << test::readText(dir / "b.log");
    EXPECT_EQ(test::runCli({"publish", "--map", files.c.string(), "--to", store}, dir / "c.log"), 0)
        << test::readText(dir / "c.log");
    return MapStore::open(store)->latestClassAreasM2();
}

TEST_P(StoreTest, ThreeOverlappingFlightsFromTwoProcessesAllLand) {
    const std::string store = freshStore("three");
    const fs::path dir = test::scratchDir("three_" + std::to_string(static_cast<int>(GetParam())));
    const std::map<std::string, double> latest = publishThree(store, dir);
    auto opened = MapStore::open(store);
    const std::vector<FlightSummary> flights = opened->listFlights();
    ASSERT_EQ(flights.size(), 3u);
    // Oldest first, each whole.
    EXPECT_EQ(flights[0].record.flightId, "A");
    EXPECT_EQ(flights[2].record.flightId, "C");
    const SemanticMap& demo = test::demoMap();
    for (const FlightSummary& f : flights) {
        EXPECT_EQ(f.featureCount, static_cast<int>(demo.features().size())) << f.record.flightId;
        EXPECT_TRUE(sameAreas(f.classAreasM2, areasByName(demo), 1e-9)) << f.record.flightId;
        EXPECT_EQ(f.record.frameCount, 6);
    }
    // The latest map covers the union of the flights once: more than one flight, less than three.
    const double one = total(areasByName(demo));
    EXPECT_GT(total(latest), 1.2 * one);
    EXPECT_LT(total(latest), 2.5 * one);
    // Where C (the newest) flew, nothing older shows in latest.
    gdal::ensureInitialised();
    const char* drivers[] = {GetParam() == StoreKind::GeoPackage ? "GPKG" : "PostgreSQL", nullptr};
    gdal::DatasetPtr ds(
        GDALDataset::FromHandle(GDALOpenEx(store.c_str(), GDAL_OF_VECTOR, drivers, nullptr, nullptr)));
    ASSERT_TRUE(ds);
    OGRLayer* flightsLayer = ds->GetLayerByName("flights");
    flightsLayer->SetAttributeFilter("flight_id = 'C'");
    std::unique_ptr<OGRFeature> c(flightsLayer->GetNextFeature());
    ASSERT_TRUE(c && c->GetGeometryRef());
    OGRLayer* latestLayer = ds->GetLayerByName("latest");
    latestLayer->SetAttributeFilter("flight_id <> 'C'");
    double olderInsideC = 0;
    while (std::unique_ptr<OGRFeature> f{latestLayer->GetNextFeature()}) {
        std::unique_ptr<OGRGeometry> inside(f->GetGeometryRef()->Intersection(c->GetGeometryRef()));
        if (inside) olderInsideC += polygonParts(inside.get()).get_Area();
    }
    EXPECT_LT(olderInsideC, 1e-3);
    // Changes between consecutive flights: B to C overlap partly, with class transitions (shifted ground).
    OGRLayer* changes = ds->GetLayerByName("changes");
    EXPECT_GT(changes->GetFeatureCount(), 0);
    EXPECT_FALSE(opened->changesBetween("A", "C").empty());
}

// What a viewer reads (the workstation's team map): every layer at once, the same as the listing and the
// latest areas say, in the store's CRS.
TEST_P(StoreTest, ReadContentsHoldsEveryLayer) {
    const std::string store = freshStore("contents");
    const fs::path dir = test::scratchDir("contents_" + std::to_string(static_cast<int>(GetParam())));
    const std::map<std::string, double> latest = publishThree(store, dir);
    auto opened = MapStore::open(store);
    const StoreContents contents = opened->readContents();
    const std::vector<FlightSummary> flights = opened->listFlights();
    EXPECT_EQ(contents.epsg, test::demoMap().zone().epsg());
    ASSERT_EQ(contents.flights.size(), flights.size());
    for (std::size_t i = 0; i < flights.size(); ++i) {
        const std::string& id = flights[i].record.flightId;
        EXPECT_EQ(contents.flights[i].record.flightId, id);
        std::map<std::string, double> areas;
        int features = 0, footprints = 0;
        for (const StoredFeature& f : contents.features)
            if (f.flightId == id) {
                ++features;
                areas[f.className] += f.areaM2;
                EXPECT_FALSE(f.geometry.IsEmpty());
                EXPECT_EQ(f.colour.size(), 7u);
            }
        for (const StoredFootprint& f : contents.footprints) footprints += f.flightId == id;
        EXPECT_EQ(features, flights[i].featureCount) << id;
        EXPECT_TRUE(sameAreas(areas, flights[i].classAreasM2, 1e-9)) << id;
        // The contents' own summary (what the team map's table shows) says the same as the listing.
        EXPECT_EQ(contents.flights[i].featureCount, flights[i].featureCount) << id;
        EXPECT_TRUE(sameAreas(contents.flights[i].classAreasM2, flights[i].classAreasM2, 1e-9)) << id;
        EXPECT_EQ(footprints, 6) << id;
    }
    std::map<std::string, double> latestAreas;
    for (const LatestPart& p : contents.latest) latestAreas[p.part.className] += p.areaM2;
    EXPECT_TRUE(sameAreas(latestAreas, latest, 1e-9));
    // The stored changes: each flight and the next newer one, as changesBetween computes them.
    ASSERT_FALSE(contents.changes.empty());
    double stored = 0, computed = 0;
    for (const ClassChange& c : contents.changes) {
        stored += c.areaM2;
        EXPECT_NE(c.fromClass, c.toClass);
        EXPECT_NEAR(c.geometry.get_Area(), c.areaM2, 1e-6 * std::max(1.0, c.areaM2));
    }
    for (std::size_t i = 0; i + 1 < flights.size(); ++i)
        for (const ClassChange& c :
             opened->changesBetween(flights[i].record.flightId, flights[i + 1].record.flightId))
            computed += c.areaM2;
    EXPECT_NEAR(stored, computed, 1e-6 * computed);
}

TEST_P(StoreTest, RepublishReplacesTheFlightWhole) {
    const std::string store = freshStore("republish");
    const fs::path dir = test::scratchDir("republish_" + std::to_string(static_cast<int>(GetParam())));
    const SemanticMap& demo = test::demoMap();
    const SemanticMap twice = test::shiftedMap(demo, 0, 0, 0, 2);
    auto opened = MapStore::open(store);
    opened->publishFlight(recordForMap(twice, "A", "first"), twice);
    opened->publishFlight(recordForMap(demo, "A", "second"), demo);
    const auto flights = opened->listFlights();
    ASSERT_EQ(flights.size(), 1u);
    EXPECT_EQ(flights[0].record.name, "second");
    EXPECT_EQ(flights[0].featureCount, static_cast<int>(demo.features().size()));
    EXPECT_TRUE(sameAreas(flights[0].classAreasM2, areasByName(demo), 1e-9));
    const auto latest = opened->latestClassAreasM2();
    for (const auto& [name, area] : areasByName(demo))
        EXPECT_NEAR(latest.count(name) ? latest.at(name) : 0.0, area, kLatestTolerance * area) << name;
    opened->removeFlight("A");
    EXPECT_TRUE(opened->listFlights().empty());
    EXPECT_TRUE(opened->latestClassAreasM2().empty());
    EXPECT_THROW(opened->removeFlight("A"), Error);
}

TEST_P(StoreTest, TheSameFlightFromTwoProcessesEndsAsOneWholeVersion) {
    const std::string store = freshStore("same");
    const fs::path dir = test::scratchDir("same_" + std::to_string(static_cast<int>(GetParam())));
    const SemanticMap& demo = test::demoMap();
    const SemanticMap three = test::shiftedMap(demo, 0, 0, 0, 3);
    writeMapGeoPackage(demo, dir / "one.gpkg");
    writeMapGeoPackage(three, dir / "three.gpkg");
    for (int round = 0; round < 2; ++round) {
        const pid_t p1 = test::spawnCli(
            {"publish", "--map", (dir / "one.gpkg").string(), "--to", store, "--flight-id", "X"},
            dir / "1.log");
        const pid_t p2 = test::spawnCli(
            {"publish", "--map", (dir / "three.gpkg").string(), "--to", store, "--flight-id", "X"},
            dir / "2.log");
        EXPECT_EQ(test::waitChild(p1), 0) << test::readText(dir / "1.log");
        EXPECT_EQ(test::waitChild(p2), 0) << test::readText(dir / "2.log");
        const auto flights = MapStore::open(store)->listFlights();
        ASSERT_EQ(flights.size(), 1u);
        const FlightSummary& x = flights[0];
        const bool isOne = x.featureCount == static_cast<int>(demo.features().size()) &&
                           sameAreas(x.classAreasM2, areasByName(demo), 1e-9);
        const bool isThree = x.featureCount == static_cast<int>(three.features().size()) &&
                             sameAreas(x.classAreasM2, areasByName(three), 1e-9);
        EXPECT_TRUE(isOne || isThree) << "a mix: " << x.featureCount << " features";
        EXPECT_EQ(x.record.frameCount, isOne ? 6 : 18);
    }
}

TEST_P(StoreTest, KillNineMidPublishLeavesThePreviousVersion) {
    const std::string store = freshStore("kill");
    const fs::path dir = test::scratchDir("kill_" + std::to_string(static_cast<int>(GetParam())));
    const SemanticMap& demo = test::demoMap();
    const SemanticMap big = test::shiftedMap(demo, 0, 0, 0, 40);
    writeMapGeoPackage(big, dir / "big.gpkg");
    auto opened = MapStore::open(store);
    opened->publishFlight(recordForMap(demo, "K", "small"), demo);
    // How long an undisturbed publish of the big version takes, start-up included.
    const auto start = std::chrono::steady_clock::now();
    ASSERT_EQ(
        test::runCli({"publish", "--map", (dir / "big.gpkg").string(), "--to", store, "--flight-id", "K"},
                     dir / "timing.log"),
        0)
        << test::readText(dir / "timing.log");
    const double fullMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const std::string timing = test::readText(dir / "timing.log");
    const auto at = timing.rfind(" in ");
    ASSERT_NE(at, std::string::npos) << timing;
    const double publishMs = std::atof(timing.c_str() + at + 4);
    ASSERT_GT(publishMs, 0) << timing;
    opened->publishFlight(recordForMap(demo, "K", "small"), demo);
    std::mt19937 random(21);
    double startupMs = fullMs - publishMs;
    int killedBeforeCommit = 0, killedInTransaction = 0;
    for (int attempt = 0; attempt < 8; ++attempt) {
        const pid_t child = test::spawnCli(
            {"publish", "--map", (dir / "big.gpkg").string(), "--to", store, "--flight-id", "K"},
            dir / "kill.log");
        // Inside the publish (the child's own figure; before it, start-up and reading the map): most kills
        // land in the transaction.
        const double delayMs =
            startupMs + std::uniform_real_distribution<double>(0.0, 0.6)(random) * publishMs;
        std::this_thread::sleep_for(std::chrono::microseconds(static_cast<long>(delayMs * 1000)));
        ::kill(child, SIGKILL);
        const int status = test::waitChild(child);
        // A GeoPackage writer killed inside its transaction leaves SQLite's hot journal (rolled back by the
        // next open): proof that the kill hit the write itself, not the start-up.
        if (GetParam() == StoreKind::GeoPackage && fs::exists(store + "-journal")) ++killedInTransaction;
        const auto flights = MapStore::open(store)->listFlights();
        ASSERT_EQ(flights.size(), 1u);
        const FlightSummary& k = flights[0];
        const bool small = k.record.name == "small" &&
                           k.featureCount == static_cast<int>(demo.features().size()) &&
                           sameAreas(k.classAreasM2, areasByName(demo), 1e-9);
        const bool whole = k.record.name == "K" &&
                           k.featureCount == static_cast<int>(big.features().size()) &&
                           sameAreas(k.classAreasM2, areasByName(big), 1e-9);
        EXPECT_TRUE(small || whole) << "attempt " << attempt << ": " << k.featureCount << " features";
        EXPECT_TRUE(sameAreas(MapStore::open(store)->latestClassAreasM2(),
                              small ? areasByName(demo) : areasByName(big), kLatestTolerance));
        std::printf("attempt %d: delay %.0f ms, status %d, %s\n", attempt, delayMs, status,
                    small ? "previous" : "new");
        // Killed after its commit (closing, printing) the new version stands, whole: also fine.
        if (status == -SIGKILL && small) ++killedBeforeCommit;
        if (status == 0) startupMs *= 0.7;  // a warm start-up is shorter than the measured one
        if (!small) opened->publishFlight(recordForMap(demo, "K", "small"), demo);
    }
    if (GetParam() == StoreKind::GeoPackage) EXPECT_GE(killedInTransaction, 1);
    std::printf("%d kills left the previous version, %d inside the transaction (hot journal)\n",
                killedBeforeCommit, killedInTransaction);
    EXPECT_GE(killedBeforeCommit, 2) << "the publish ended before the kill too often (" << publishMs << " of "
                                     << fullMs << " ms)";
}

INSTANTIATE_TEST_SUITE_P(BackEnds, StoreTest, ::testing::Values(StoreKind::GeoPackage, StoreKind::PostGis),
                         [](const ::testing::TestParamInfo<StoreKind>& info) {
                             return info.param == StoreKind::GeoPackage ? std::string("GeoPackage")
                                                                        : std::string("PostGis");
                         });

// The Done-when: the same latest areas per class from PostGIS and from one GeoPackage.
TEST(StoreAcrossBackEnds, PostGisAndGeoPackageGiveTheSameLatestAreas) {
    const auto pg = test::freshPostGisStore("spm_both");
    if (!pg) GTEST_SKIP() << "no PostgreSQL server (run through `ctest -R store.postgis`)";
    const std::string gpkg = (test::scratchDir("both_gpkg") / "team.gpkg").string();
    const auto fromGpkg = publishThree(gpkg, test::scratchDir("both_g"));
    const auto fromPg = publishThree(*pg, test::scratchDir("both_p"));
    ASSERT_FALSE(fromGpkg.empty());
    EXPECT_TRUE(sameAreas(fromGpkg, fromPg, 1e-3));
    for (const auto& [name, area] : fromGpkg)
        std::printf("latest %-12s gpkg %10.3f postgis %10.3f m^2\n", name.c_str(), area, fromPg.at(name));
}

TEST(StoreBadInput, BadStoresAreClearErrors) {
    const fs::path dir = test::scratchDir("bad");
    auto message = [](const std::string& store) {
        try {
            MapStore::open(store)->listFlights();
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message("/nonexistent/folder/team.gpkg").find("the folder /nonexistent/folder does not exist"),
              std::string::npos);
    { std::ofstream(dir / "notes.gpkg") << "not a database\n"; }
    EXPECT_NE(message((dir / "notes.gpkg").string()).find("not a GeoPackage"), std::string::npos);
    writeMapGeoPackage(test::demoMap(), dir / "flight.gpkg");
    EXPECT_NE(message((dir / "flight.gpkg").string()).find("a single flight's map, not a map store"),
              std::string::npos);
    EXPECT_NE(message((dir / "missing.gpkg").string()).find("no such map store"), std::string::npos);
    // One UTM zone per store: a flight of another zone is refused, the store unchanged.
    const std::string store = (dir / "team.gpkg").string();
    const SemanticMap& demo = test::demoMap();
    MapStore::open(store)->publishFlight(recordForMap(demo, "A", "A"), demo);
    const SemanticMap elsewhere =
        SemanticMap::restore(UtmZone{33, true}, demo.classes(), demo.footprints(), [&] {
            std::vector<MapFeature> features;
            for (const auto& [id, f] : demo.features()) features.push_back(f);
            return features;
        }());
    try {
        MapStore::open(store)->publishFlight(recordForMap(elsewhere, "B", "B"), elsewhere);
        ADD_FAILURE() << "a flight of another UTM zone was published";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("the store's map CRS is EPSG:32614, the flight's EPSG:32633"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(MapStore::open(store)->listFlights().size(), 1u);
    // A server that is not there: named, the password hidden.
    const std::string refused = message("PG:host=127.0.0.1 port=1 dbname=x user=u password=s3cretpw");
    EXPECT_NE(refused.find("password=***"), std::string::npos) << refused;
    EXPECT_EQ(refused.find("s3cretpw"), std::string::npos) << refused;
    EXPECT_NE(refused.find("PQconnectdb failed"), std::string::npos) << refused;
}

}  // namespace
}  // namespace spectramap
