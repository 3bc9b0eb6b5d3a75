// The one staged writer every output goes through: names without an extension, sidecars, all-or-nothing
// runs, stale partial files of dead processes, the cleanup on a run-ending signal, outputs that are inputs.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>

#include "childprocess.h"
#include "cube/labelraster.h"
#include "errors.h"
#include "testdata.h"
#include "util/atomicfile.h"
#include "util/error.h"
#include "util/outputguard.h"
#include "util/stagingregistry.h"

using namespace spectramap;
namespace fs = std::filesystem;

namespace {

std::string readAll(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

pid_t deadPid() {
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(0);
    ::waitpid(pid, nullptr, 0);
    return pid;
}

}  // namespace

TEST(StagedOutput, NameWithoutExtensionIsWrittenUnderThatName) {
    test::TempDir dir;
    writeFileAtomically(dir / "mymap", "complete");
    EXPECT_EQ(readAll(dir / "mymap"), "complete");
    EXPECT_TRUE(test::partialFilesUnder(dir.path()).empty());
}

TEST(StagedOutput, EnviLabelsWithoutExtensionKeepDataAndHeaderTogether) {
    test::TempDir dir;
    LabelRaster raster;
    raster.width = 3;
    raster.height = 2;
    raster.labels = {0, 1, 2, 2, 1, 0};
    raster.categories = {{0, "unknown", {0, 0, 0}}, {1, "grass", {0, 160, 0}}, {2, "water", {0, 0, 255}}};
    writeLabelRaster(raster, dir / "labels");
    EXPECT_TRUE(fs::exists(dir / "labels"));
    EXPECT_TRUE(fs::exists(dir / "labels.hdr"));
    EXPECT_TRUE(test::partialFilesUnder(dir.path()).empty());
    EXPECT_EQ(readLabelRaster(dir / "labels").labels, raster.labels);
}

TEST(StagedOutput, OutputThatIsAFolderIsRefused) {
    test::TempDir dir;
    fs::create_directories(dir / "map.gpkg");
    EXPECT_TRUE(test::contains(test::errorOf([&] { writeFileAtomically(dir / "map.gpkg", "x"); }),
                               "map.gpkg: is a folder"));
}

TEST(StagedOutputs, NothingIsReplacedUntilEveryOutputIsComplete) {
    test::TempDir dir;
    writeText(dir / "a.txt", "old a");
    writeText(dir / "b.txt", "old b");
    {
        StagedOutputs run;
        writeFileAtomically(dir / "a.txt", "new a");
        EXPECT_EQ(readAll(dir / "a.txt"), "old a");  // staged, not yet in place
        writeFileAtomically(dir / "b.txt", "new b");
        run.commit();
    }
    EXPECT_EQ(readAll(dir / "a.txt"), "new a");
    EXPECT_EQ(readAll(dir / "b.txt"), "new b");
    EXPECT_TRUE(test::partialFilesUnder(dir.path()).empty());
}

TEST(StagedOutputs, ALaterFailureKeepsEveryOldOutput) {
    test::TempDir dir;
    writeText(dir / "m.gpkg", "old gpkg");
    writeText(dir / "m.geojson", "old geojson");
    try {
        StagedOutputs run;
        writeFileAtomically(dir / "m.gpkg", "new gpkg");
        StagedOutput failing(dir / "m.geojson");
        throw Error("the GeoJSON step failed");
    } catch (const Error&) {
    }
    EXPECT_EQ(readAll(dir / "m.gpkg"), "old gpkg");
    EXPECT_EQ(readAll(dir / "m.geojson"), "old geojson");
    EXPECT_TRUE(test::partialFilesUnder(dir.path()).empty());
}

TEST(StagedOutput, StalePartialFilesOfDeadProcessesGoAtTheNextRun) {
    test::TempDir dir;
    const std::string dead = std::to_string(deadPid());
    fs::create_directories(dir / (".map.gpkg.partial-" + dead + "-0"));
    writeText(dir / (".map.gpkg.partial-" + dead + "-0") / "map.gpkg", "half");
    writeText(dir / (".labels.partial-" + dead + "-3.tif"), "half");  // the older naming
    // A live process (init) may still be writing: its files stay.
    writeText(dir / ".other.partial-1-0.tif", "in progress");
    // Not ours at all.
    writeText(dir / "notes.partial-1-0.txt", "user file");
    // The first output of a (new) process in this folder sweeps it.
    const test::ChildOutcome next = test::runInChild([&](int) {
        writeFileAtomically(dir / "result.txt", "done");
        return 0;
    });
    ASSERT_EQ(next.exitCode, 0) << next.report;
    EXPECT_FALSE(fs::exists(dir / (".map.gpkg.partial-" + dead + "-0")));
    EXPECT_FALSE(fs::exists(dir / (".labels.partial-" + dead + "-3.tif")));
    EXPECT_TRUE(fs::exists(dir / ".other.partial-1-0.tif"));
    EXPECT_TRUE(fs::exists(dir / "notes.partial-1-0.txt"));
}

TEST(StagedOutput, PartialNamesAreRecognised) {
    long pid = 0;
    EXPECT_TRUE(isPartialName(".map.gpkg.partial-123-4", &pid));
    EXPECT_EQ(pid, 123);
    EXPECT_TRUE(isPartialName(".labels.partial-77-0.tif", &pid));
    EXPECT_EQ(pid, 77);
    EXPECT_FALSE(isPartialName("map.partial-1-0"));       // not hidden: a user's file
    EXPECT_FALSE(isPartialName(".map.partial-x-0"));      // no pid
    EXPECT_FALSE(isPartialName(".map.partial-12-3abc"));  // no separator after the counter
}

// A run-ending signal while outputs are staged: the process ends by that signal, its staged files are gone
// and the old outputs are as they were.
TEST(StagedOutputs, RunEndingSignalsRemoveTheStagedFilesAndKeepTheOldOutputs) {
    for (int signal : kRunEndingSignals) {
        test::TempDir dir;
        writeText(dir / "map.gpkg", "old map");
        test::Child child([&](int report) -> int {
            installStagedOutputCleanupOnSignals();
            StagedOutputs run;
            writeFileAtomically(dir / "map.gpkg", "new map");
            StagedOutput open(dir / "map.kml");  // one still being written
            open.write("<kml>");
            test::Child::report(report, "staged");
            for (;;) ::pause();
        });
        ASSERT_EQ(child.readLine(), "staged");
        EXPECT_FALSE(test::partialFilesUnder(dir.path()).empty());
        ::kill(child.pid(), signal);
        const test::ChildOutcome outcome = child.wait();
        EXPECT_EQ(outcome.signal, signal) << strsignal(signal) << " " << outcome.report;
        EXPECT_EQ(readAll(dir / "map.gpkg"), "old map") << strsignal(signal);
        EXPECT_FALSE(fs::exists(dir / "map.kml")) << strsignal(signal);
        EXPECT_TRUE(test::partialFilesUnder(dir.path()).empty()) << strsignal(signal);
    }
}

TEST(StagedOutput, FileSizeLimitIsAWriteErrorNotAKill) {
    test::TempDir dir;
    writeText(dir / "big.csv", "old");
    const test::ChildOutcome outcome = test::runInChild([&](int report) {
        installStagedOutputCleanupOnSignals();  // ignores SIGXFSZ
        const rlimit limit{1024, 1024};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        try {
            writeFileAtomically(dir / "big.csv", std::string(100000, 'x'));
        } catch (const Error& e) {
            test::Child::report(report, e.what());
            return 1;
        }
        return 0;
    });
    EXPECT_EQ(outcome.exitCode, 1) << outcome.report;
    EXPECT_TRUE(test::contains(outcome.report, "big.csv: write failed: File too large"));
    EXPECT_EQ(readAll(dir / "big.csv"), "old");
    EXPECT_TRUE(test::partialFilesUnder(dir.path()).empty());
}

TEST(RunFiles, OutputThatIsAnInputIsRefusedNamingBoth) {
    test::TempDir dir;
    writeText(dir / "flight.json", "{}");
    RunFiles files;
    files.addInput(dir / "flight.json", "the flight file");
    files.addOutput(dir / "flight.json", "--out");
    const std::string message = test::errorOf([&] { files.refuseOverlaps(); });
    EXPECT_TRUE(test::contains(message, "flight.json: the output (--out) is the input "));
    EXPECT_TRUE(test::contains(message, "(the flight file); refusing to overwrite it"));
}

TEST(RunFiles, SymbolicAndHardLinksAndDotsAreSeenThrough) {
    test::TempDir dir;
    fs::create_directories(dir / "sub");
    writeText(dir / "cube.img", "data");
    writeText(dir / "cube.hdr", "ENVI");
    fs::create_symlink(dir / "cube.img", dir / "link.img");
    fs::create_hard_link(dir / "cube.hdr", dir / "hard.hdr");
    for (const fs::path& out : {dir / "link.img", dir / "hard.hdr", dir / "sub" / ".." / "cube.img"}) {
        RunFiles files;
        files.addInput(dir / "cube.img", "--cube");
        files.addOutput(out, "--out");
        EXPECT_TRUE(test::contains(test::errorOf([&] { files.refuseOverlaps(); }), "is the input")) << out;
    }
    // An input named by its header: the data file is an input too, and an ENVI output's header counts.
    RunFiles files;
    files.addInput(dir / "cube.hdr", "--cube");
    files.addOutput(dir / "cube", "--out", true);  // writes cube and cube.hdr
    EXPECT_TRUE(test::contains(test::errorOf([&] { files.refuseOverlaps(); }), "cube.hdr"));
}

TEST(RunFiles, DistinctFilesPassAndTwoOutputsOfOneNameAreRefused) {
    test::TempDir dir;
    writeText(dir / "cube.img", "data");
    RunFiles ok;
    ok.addInput(dir / "cube.img", "--cube");
    ok.addOutput(dir / "labels.tif", "--out", true);
    ok.addOutput(dir / "scores.tif", "--scores", true);
    EXPECT_NO_THROW(ok.refuseOverlaps());
    RunFiles twice;
    twice.addOutput(dir / "m.gpkg", "--out");
    twice.addOutput(dir / "m.gpkg", "--geojson");
    EXPECT_TRUE(test::contains(test::errorOf([&] { twice.refuseOverlaps(); }),
                               "given as two outputs (--out and --geojson)"));
}
