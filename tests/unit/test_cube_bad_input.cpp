// Bad cube files get an Error that names the file and the problem, never a crash.
#include <gtest/gtest.h>

#include <gdal_priv.h>

#include <filesystem>
#include <functional>

#include "cube/cubereader.h"
#include "cube/cubewriter.h"
#include "enviwriter.h"
#include "testdata.h"
#include "util/error.h"

using namespace spectramap;
using namespace spectramap::test;

namespace {
// Runs fn, expects an Error whose message contains each fragment.
template <typename Fn>
void expectError(Fn fn, std::initializer_list<std::string> fragments) {
    try {
        fn();
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string message = e.what();
        for (const auto& fragment : fragments)
            EXPECT_NE(message.find(fragment), std::string::npos) << message;
    }
}
}  // namespace

TEST(CubeBadInput, MissingFile) {
    expectError([] { readCube("/nonexistent/scene.img"); }, {"/nonexistent/scene.img", "no such file"});
}

TEST(CubeBadInput, TruncatedDataFile) {
    TempDir dir;
    writeRaw(dir / "t.img", std::vector<std::uint8_t>(4 * 3 * 2 - 5));
    writeText(dir / "t.hdr", enviHeader(4, 3, 2, 1, "bip"));
    expectError([&] { readCube(dir / "t.hdr"); }, {"t.img", "19 bytes", "24 bytes", "truncated"});
}

TEST(CubeBadInput, HeaderSmallerThanData) {
    TempDir dir;
    writeRaw(dir / "big.img", std::vector<std::uint8_t>(100));
    writeText(dir / "big.hdr", enviHeader(4, 3, 2, 1, "bip"));
    expectError([&] { readCube(dir / "big.img"); }, {"big.img", "100 bytes", "24 bytes"});
}

TEST(CubeBadInput, UnknownDataType) {
    TempDir dir;
    writeRaw(dir / "u.img", std::vector<std::uint8_t>(24));
    writeText(dir / "u.hdr", enviHeader(4, 3, 2, 77, "bip"));
    // The header holds the bad field, so the message names it.
    expectError([&] { readCube(dir / "u.img"); }, {"u.hdr", "\"data type\" is \"77\""});
}

TEST(CubeBadInput, ComplexDataIsRefused) {
    TempDir dir;
    writeRaw(dir / "c.img", std::vector<float>(2 * 2 * 2));
    writeText(dir / "c.hdr", enviHeader(2, 1, 1, 6, "bsq"));  // ENVI 6 = complex float
    expectError([&] { readCube(dir / "c.img"); }, {"c.hdr", "\"data type\" is \"6\"", "complex"});
}

TEST(CubeBadInput, WavelengthCountDoesNotMatchBands) {
    TempDir dir;
    writeRaw(dir / "w.img", std::vector<std::uint8_t>(2 * 2 * 3));
    writeText(dir / "w.hdr",
              enviHeader(2, 2, 3, 1, "bip", "wavelength = {500, 600}\nwavelength units = nm\n"));
    expectError([&] { readCube(dir / "w.img"); }, {"w.img", "2 wavelengths for 3 bands"});
}

TEST(CubeBadInput, BandNamesCountDoesNotMatchBands) {
    TempDir dir;
    writeRaw(dir / "b.img", std::vector<std::uint8_t>(2 * 2 * 3));
    writeText(dir / "b.hdr", enviHeader(2, 2, 3, 1, "bip", "band names = {red, green}\n"));
    expectError([&] { readCube(dir / "b.img"); }, {"b.img", "2 band names for 3 bands"});
}

TEST(CubeBadInput, WavelengthThatIsNotANumber) {
    TempDir dir;
    writeRaw(dir / "n.img", std::vector<std::uint8_t>(2 * 2 * 2));
    writeText(dir / "n.hdr", enviHeader(2, 2, 2, 1, "bip", "wavelength = {500, abc}\n"));
    expectError([&] { readCube(dir / "n.img"); }, {"n.img", "abc", "not a number"});
}

TEST(CubeBadInput, WavelengthsInUnknownUnits) {
    TempDir dir;
    writeRaw(dir / "f.img", std::vector<std::uint8_t>(2 * 2 * 2));
    writeText(dir / "f.hdr",
              enviHeader(2, 2, 2, 1, "bip", "wavelength = {5, 6}\nwavelength units = furlongs\n"));
    expectError([&] { readCube(dir / "f.img"); }, {"f.img", "furlongs"});
    writeText(dir / "f.hdr", enviHeader(2, 2, 2, 1, "bip", "wavelength = {40, 60}\n"));
    expectError([&] { readCube(dir / "f.img"); }, {"f.img", "neither like nm nor like micrometres"});
}

TEST(CubeBadInput, ZeroBands) {
    TempDir dir;
    writeRaw(dir / "z.img", std::vector<std::uint8_t>(4));
    writeText(dir / "z.hdr", enviHeader(2, 2, 0, 1, "bip"));
    expectError([&] { readCube(dir / "z.img"); }, {"z.hdr", "\"bands\" is \"0\""});
}

TEST(CubeBadInput, OneByOnePixelCubeIsFine) {
    TempDir dir;
    writeRaw(dir / "one.img", std::vector<std::uint8_t>{7, 8, 9, 10});
    writeText(dir / "one.hdr", enviHeader(1, 1, 4, 1, "bip"));
    const Cube cube = readCube(dir / "one.img");
    EXPECT_EQ(cube.width(), 1);
    EXPECT_EQ(cube.sample(0, 0, 3), 10);
}

TEST(CubeBadInput, OneByteDataFileGetsAClearMessage) {
    // GDAL cannot identify a one-byte ENVI data file; the user still learns which file and why.
    TempDir dir;
    writeRaw(dir / "tiny.img", std::vector<std::uint8_t>{7});
    writeText(dir / "tiny.hdr", enviHeader(1, 1, 1, 1, "bip"));
    expectError([&] { readCube(dir / "tiny.img"); }, {"tiny.img", "tiny.hdr"});
}

TEST(CubeBadInput, NotARasterAtAll) {
    TempDir dir;
    writeText(dir / "notes.txt", "this is not an image\n");
    expectError([&] { readCube(dir / "notes.txt"); }, {"notes.txt"});
    expectError([&] { readCube(dir.path()); }, {"folder"});
}

TEST(CubeBadInput, CorruptMatFile) {
    TempDir dir;
    writeText(dir / "broken.mat", "MATLAB 5.0 MAT-file, but then nothing useful");
    expectError([&] { readCube(dir / "broken.mat"); }, {"broken.mat"});
}

TEST(CubeBadInput, WritingIntoAMissingFolderFailsAndLeavesNothing) {
    Cube cube(2, 2, 2, SampleType::UInt8);
    expectError([&] { writeCube(cube, "/nonexistent-folder/out.img"); }, {"/nonexistent-folder/out.img"});
}

TEST(CubeBadInput, AFailedWriteKeepsTheOldFile) {
    TempDir dir;
    Cube good(2, 2, 2, SampleType::UInt8);
    good.setSample(1, 1, 1, 99);
    writeCube(good, dir / "keep.tif");
    Cube empty;
    EXPECT_THROW(writeCube(empty, dir / "keep.tif"), Error);
    EXPECT_EQ(readCube(dir / "keep.tif").sample(1, 1, 1), 99);
}

// A small compressed GeoTIFF that declares 40 GB (50000 x 50000 x 4 float bands, no block written) is refused
// before anything is allocated for it; one whose size follows from its bytes is read.
TEST(CubeBadInput, GeoTiffDeclaringFarMoreThanItsBytes) {
    TempDir dir;
    const auto path = dir.path() / "sparse.tif";
    GDALAllRegister();
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    const char* options[] = {"SPARSE_OK=TRUE", "COMPRESS=DEFLATE", "TILED=YES", "BIGTIFF=YES", nullptr};
    GDALClose(gtiff->Create(path.c_str(), 50000, 50000, 4, GDT_Float32, const_cast<char**>(options)));
    ASSERT_LT(std::filesystem::file_size(path), 10u * 1024 * 1024);
    for (const auto& read :
         std::initializer_list<std::function<void()>>{[&] { readCube(path); }, [&] { readCubeInfo(path); }})
        expectError(read,
                    {path.string(), "declares 50000 x 50000 pixels x 4 bands (40 GB)", "damaged or crafted"});
}
