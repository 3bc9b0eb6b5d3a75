// What a path given to the workstation is: decided by folder content, extension and, for .json and .hdr, by
// the file's content; every refusal names the path.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>

#include "source/inputkind.h"
#include "testdata.h"
#include "util/error.h"

using namespace spectramap;
using spectramap::test::TempDir;

namespace {
void write(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

std::string errorOf(const std::filesystem::path& path) {
    try {
        detectInputKind(path);
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}
}  // namespace

TEST(InputKind, FlightFolderAndFlightFile) {
    TempDir dir;
    write(dir / "flight.json", R"({"version": 1, "frames": []})");
    const DetectedInput folder = detectInputKind(dir.path());
    EXPECT_EQ(folder.kind, InputKind::Flight);
    EXPECT_EQ(folder.path, dir / "flight.json");
    write(dir / "other name.json", R"({"frames": [], "camera": {}})");
    EXPECT_EQ(detectInputKind(dir / "other name.json").kind, InputKind::Flight);
}

TEST(InputKind, LibrariesByContentAndExtension) {
    TempDir dir;
    write(dir / "lib.json", R"({"version": 1, "classes": []})");
    EXPECT_EQ(detectInputKind(dir / "lib.json").kind, InputKind::LibraryJson);
    for (const char* name : {"a.sli", "b.csv", "c.txt"}) {
        write(dir / name, "x");
        EXPECT_EQ(detectInputKind(dir / name).kind, InputKind::LibraryImport) << name;
    }
    write(dir / "speclib.hdr", "ENVI\nfile type = ENVI Spectral Library\nsamples = 4\n");
    EXPECT_EQ(detectInputKind(dir / "speclib.hdr").kind, InputKind::LibraryImport);
}

TEST(InputKind, CubesByHeaderAndExtension) {
    TempDir dir;
    write(dir / "frame.hdr", "ENVI\nfile type = ENVI Standard\nsamples = 4\nlines = 4\nbands = 2\n");
    EXPECT_EQ(detectInputKind(dir / "frame.hdr").kind, InputKind::Cube);
    for (const char* name : {"frame.img", "scene.tif", "indian_pines.mat"}) {
        write(dir / name, "x");
        EXPECT_EQ(detectInputKind(dir / name).kind, InputKind::Cube) << name;
    }
}

TEST(InputKind, RefusalsNameThePath) {
    TempDir dir;
    EXPECT_NE(errorOf(dir.path()).find("flight.json"), std::string::npos);
    EXPECT_NE(errorOf(dir.path()).find(dir.path().string()), std::string::npos);
    EXPECT_NE(errorOf(dir / "missing.hdr").find("missing.hdr"), std::string::npos);
    write(dir / "neither.json", R"({"name": "x"})");
    EXPECT_NE(errorOf(dir / "neither.json").find("neither a Spectramap flight"), std::string::npos);
    write(dir / "broken.json", R"({"frames": [)");
    EXPECT_NE(errorOf(dir / "broken.json").find("not valid JSON"), std::string::npos);
    ASSERT_EQ(::mkfifo((dir / "pipe.hdr").c_str(), 0600), 0);
    EXPECT_NE(errorOf(dir / "pipe.hdr").find("not a regular file"), std::string::npos);
}
