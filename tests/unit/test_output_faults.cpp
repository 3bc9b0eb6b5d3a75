// Fault injection for every output format: a disk that fills up (a file size limit, and a full tmpfs where
// a mount namespace can be made) and kill -9 at random points during the write. In each case the file that
// was there before stays byte for byte, the writer reports the failure (never success), and no partial file
// is left once the next run has written in the folder.
#include <gtest/gtest.h>

#include <sched.h>
#include <sys/mount.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>

#include <cpl_conv.h>

#include "childprocess.h"
#include "cube/cube.h"
#include "cube/cubewriter.h"
#include "cube/labelraster.h"
#include "evaluate/accuracycsv.h"
#include "export/mapexport.h"
#include "export/ontologyexport.h"
#include "map/semanticmap.h"
#include "spectral/export/envispeclibwriter.h"
#include "spectral/libraryjson.h"
#include "testdata.h"
#include "util/atomicfile.h"
#include "util/error.h"
#include "util/stagingregistry.h"

using namespace spectramap;
namespace fs = std::filesystem;

namespace {

constexpr double kE0 = 750000, kN0 = 3390000;
const std::string kOldContent = "a good file from an earlier run\n";

OGRPolygon square(double x, double y, double size) {
    OGRPolygon p;
    auto* r = new OGRLinearRing();
    r->addPoint(kE0 + x, kN0 + y);
    r->addPoint(kE0 + x + size, kN0 + y);
    r->addPoint(kE0 + x + size, kN0 + y + size);
    r->addPoint(kE0 + x, kN0 + y + size);
    r->addPoint(kE0 + x, kN0 + y);
    p.addRingDirectly(r);
    return p;
}

// 60 separate squares in one frame: every format's file is well over the 1 KiB limit.
const SemanticMap& bigMap() {
    static const SemanticMap map = [] {
        SemanticMap m(UtmZone{14, true}, {{1, "grass", "things/vegetation/grass", {0, 160, 0}},
                                          {2, "water", "things/water", {0, 0, 255}}});
        MapFootprint f;
        f.frameId = 0;
        f.timeUtcMs = 1713457800000;
        f.gsdM = 0.05;
        f.centre = {kE0 + 20, kN0 + 20};
        f.outline = {{kE0, kN0 + 40}, {kE0 + 40, kN0 + 40}, {kE0 + 40, kN0}, {kE0, kN0}};
        std::vector<FramePolygon> polygons;
        for (int i = 0; i < 60; ++i)
            polygons.push_back({1 + i % 2, square(1 + (i % 8) * 4.5, 1 + (i / 8) * 4.5, 3), 0.1 + i * 0.001});
        m.addFrame(f, polygons);
        return m;
    }();
    return map;
}

SpectralLibrary bigLibrary() {
    SpectralLibrary library;
    library.name = "faults";
    for (int c = 0; c < 12; ++c) {
        SpectralClass cls;
        cls.name = "class " + std::to_string(c);
        cls.colour = {static_cast<std::uint8_t>(20 * c), 100, 50};
        ReferenceSpectrum s;
        for (int b = 0; b < 40; ++b) {
            s.wavelengthsNm.push_back(400 + 10 * b);
            s.values.push_back(0.01 * c + 0.001 * b);
        }
        s.valueUnit = "reflectance";
        cls.spectra.push_back(s);
        library.addClass(cls);
    }
    return library;
}

LabelRaster noisyLabels() {
    LabelRaster raster;
    raster.width = raster.height = 200;
    std::mt19937 random(7);
    for (int i = 0; i < raster.width * raster.height; ++i) raster.labels.push_back(random() % 12);
    raster.categories = {{0, "unknown", {0, 0, 0}}, {1, "grass", {0, 160, 0}}};
    return raster;
}

Cube smallCube() {
    Cube cube(32, 32, 16, SampleType::Float32);
    float* v = cube.samples<float>();
    for (std::size_t i = 0; i < std::size_t(32) * 32 * 16; ++i) v[i] = 0.001f * static_cast<float>(i % 997);
    return cube;
}

std::string sweepCsv() {
    std::vector<SweepRow> rows;
    for (int i = 0; i < 200; ++i) rows.push_back({0.01 * i, 0.5 + 0.001 * i, 0.4, 0.1});
    return thresholdSweepCsv(rows);
}

// An output format: the file checked (relative to the test folder) and how a run writes it there.
struct Format {
    std::string name;
    std::string file;
    std::function<void(const fs::path& dir)> write;
};

std::vector<Format> formats() {
    return {
        {"GeoPackage", "map.gpkg", [](const fs::path& d) { writeMapGeoPackage(bigMap(), d / "map.gpkg"); }},
        {"Shapefile", "shp/features.shp", [](const fs::path& d) { writeMapShapefile(bigMap(), d / "shp"); }},
        {"GeoJSON", "map.geojson", [](const fs::path& d) { writeMapGeoJson(bigMap(), d / "map.geojson"); }},
        {"KML", "map.kml", [](const fs::path& d) { writeMapKml(bigMap(), d / "map.kml"); }},
        {"GeoTIFF mosaic", "mosaic.tif",
         [](const fs::path& d) { writeClassMosaic(bigMap(), d / "mosaic.tif", 0.05); }},
        {"GeoTIFF labels", "labels.tif",
         [](const fs::path& d) { writeLabelRaster(noisyLabels(), d / "labels.tif"); }},
        {"ENVI labels", "labels", [](const fs::path& d) { writeLabelRaster(noisyLabels(), d / "labels"); }},
        {"ENVI cube", "cube.img", [](const fs::path& d) { writeCubeEnvi(smallCube(), d / "cube.img"); }},
        {"Turtle", "map.ttl", [](const fs::path& d) { writeMapTurtle(bigMap(), d / "map.ttl"); }},
        {"CSV", "sweep.csv", [](const fs::path& d) { writeFileAtomically(d / "sweep.csv", sweepCsv()); }},
        {"library JSON", "library.json",
         [](const fs::path& d) { saveLibraryJson(bigLibrary(), d / "library.json"); }},
        {"ENVI spectral library", "library.sli",
         [](const fs::path& d) { writeEnviSpectralLibrary(bigLibrary(), d / "library.sli"); }},
    };
}

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void prepareOld(const fs::path& dir, const Format& format) {
    fs::create_directories((dir / format.file).parent_path());
    std::ofstream(dir / format.file, std::ios::binary) << kOldContent;
}

// Child exit codes of a write under a fault.
enum FaultResult : int {
    kReported = 0,         // the writer threw an Error naming the file and the cause
    kClaimedSuccess = 10,  // it returned as if the file were written
    kOldChanged = 11,
    kPartialLeft = 12,
    kUnclearMessage = 13,
    kNoNamespace = 77,
};

int checkFaultedWrite(const fs::path& dir, const Format& format, const std::string& cause, int report) {
    std::string message;
    try {
        format.write(dir);
    } catch (const Error& e) {
        message = e.what();
    }
    test::Child::report(report, message);
    if (message.empty()) return kClaimedSuccess;
    if (readAll(dir / format.file) != kOldContent) return kOldChanged;
    if (!test::partialFilesUnder(dir).empty()) return kPartialLeft;
    const std::string stem = fs::path(format.file).stem().string();
    if (message.find(stem) == std::string::npos || message.find(cause) == std::string::npos)
        return kUnclearMessage;
    return kReported;
}

void deterministicGdal() {
    // GeoPackage stamps its tables with the time; a fixed one makes two writes byte-equal.
    CPLSetConfigOption("OGR_CURRENT_DATE", "2024-04-18T16:30:00Z");
}

}  // namespace

TEST(OutputFaults, FileSizeLimitFailsEveryFormatAndKeepsTheOldFile) {
    deterministicGdal();
    for (const Format& format : formats()) {
        test::TempDir dir;
        prepareOld(dir.path(), format);
        const test::ChildOutcome outcome = test::runInChild([&](int report) {
            installStagedOutputCleanupOnSignals();  // SIGXFSZ ignored: the limit is an EFBIG write error
            const rlimit limit{1024, 1024};
            ::setrlimit(RLIMIT_FSIZE, &limit);
            return checkFaultedWrite(dir.path(), format, "File too large", report);
        });
        EXPECT_EQ(outcome.exitCode, kReported) << format.name << ": " << outcome.report;
        std::printf("%s, file size limit: %s", format.name.c_str(), outcome.report.c_str());
        EXPECT_EQ(readAll(dir / format.file), kOldContent) << format.name;
        EXPECT_TRUE(test::partialFilesUnder(dir.path()).empty()) << format.name;
    }
}

TEST(OutputFaults, FullTmpfsFailsEveryFormatAndKeepsTheOldFile) {
    deterministicGdal();
    for (const Format& format : formats()) {
        test::TempDir dir;
        const test::ChildOutcome outcome = test::runInChild([&](int report) {
            // A private mount namespace: the tmpfs is seen by this child only and goes with it.
            if (::unshare(CLONE_NEWNS) != 0 ||
                ::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0 ||
                ::mount("tmpfs", dir.path().c_str(), "tmpfs", 0, "size=256k") != 0)
                return int(kNoNamespace);
            prepareOld(dir.path(), format);
            {
                // Fill the disk to the last byte.
                std::ofstream filler(dir / "filler", std::ios::binary);
                const std::string block(4096, 'f');
                while (filler.write(block.data(), block.size())) {
                }
            }
            std::ofstream(dir / "filler-tail", std::ios::binary) << std::string(4096, 't');
            return checkFaultedWrite(dir.path(), format, "No space left", report);
        });
        if (outcome.exitCode == kNoNamespace)
            GTEST_SKIP() << "no mount namespace here (the file size test covers it)";
        EXPECT_EQ(outcome.exitCode, kReported) << format.name << ": " << outcome.report;
        std::printf("%s, full tmpfs: %s", format.name.c_str(), outcome.report.c_str());
    }
}

TEST(OutputFaults, KillDuringTheWriteKeepsTheOldFileAndTheNextRunLeavesNoPartialFile) {
    deterministicGdal();
    std::mt19937 random(20241217);
    for (const Format& format : formats()) {
        // The complete new file and how long writing it takes.
        test::TempDir reference;
        fs::create_directories((reference / format.file).parent_path());
        const auto start = std::chrono::steady_clock::now();
        const test::ChildOutcome full = test::runInChild([&](int) {
            format.write(reference.path());
            return 0;
        });
        const auto writeUs =
            std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start)
                .count();
        ASSERT_EQ(full.exitCode, 0) << format.name << ": " << full.report;
        const std::string complete = readAll(reference / format.file);
        ASSERT_NE(complete, kOldContent);

        test::TempDir dir;
        prepareOld(dir.path(), format);
        for (int iteration = 0; iteration < 6; ++iteration) {
            const int delayUs =
                std::uniform_int_distribution<int>(0, static_cast<int>(writeUs * 1.2))(random);
            {
                test::Child child([&](int) {
                    format.write(dir.path());
                    return 0;
                });
                ::usleep(delayUs);
                ::kill(child.pid(), SIGKILL);
                child.wait();
            }
            const std::string now = readAll(dir / format.file);
            EXPECT_TRUE(now == kOldContent || now == complete)
                << format.name << ", killed after " << delayUs
                << " us: the file is neither the old nor the new one";
            if (now == complete) prepareOld(dir.path(), format);  // the kill came after the rename
        }
        // The next run, a new process, writes and sweeps what the killed ones left.
        const test::ChildOutcome next = test::runInChild([&](int) {
            format.write(dir.path());
            return 0;
        });
        ASSERT_EQ(next.exitCode, 0) << format.name << ": " << next.report;
        EXPECT_EQ(readAll(dir / format.file), complete) << format.name;
        EXPECT_TRUE(test::partialFilesUnder(dir.path()).empty())
            << format.name << ": " << ::testing::PrintToString(test::partialFilesUnder(dir.path()));
    }
}
