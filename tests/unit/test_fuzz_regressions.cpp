// Inputs the fuzz targets (tests/fuzz) found or that guard what they check: each must end in an Error that
// names the file and the problem, never a crash, an allocation of what a broken header claims, or UB.
#include <gtest/gtest.h>

#include "cube/cubereader.h"
#include "enviwriter.h"
#include "errors.h"
#include "spectral/import/envispeclib.h"
#include "testdata.h"
#include "util/error.h"

using namespace spectramap;
using namespace spectramap::test;

TEST(FuzzRegressions, EnviLibraryWithHugeLineCountIsRefusedBeforeAllocating) {
    TempDir dir;
    writeText(
        dir / "l.hdr",
        "ENVI\nsamples = 3\nlines = 900000000000000\nbands = 1\ndata type = 4\nwavelength = {400,500,600}\n");
    writeText(dir / "l.sli", std::string(24, '\0'));
    const std::string message = errorOf([&] { readEnviSpectralLibrary(dir / "l.sli"); });
    EXPECT_TRUE(contains(message, "l.sli: is too short"));
    EXPECT_TRUE(contains(message, "900000000000000 spectra x 3 channels"));
}

TEST(FuzzRegressions, EnviLibraryCountBeyondAnyIntegerIsNotConverted) {
    TempDir dir;
    writeText(dir / "l.hdr", "ENVI\nsamples = 1e300\nlines = 1\nbands = 1\ndata type = 4\n");
    writeText(dir / "l.sli", std::string(4, '\0'));
    EXPECT_TRUE(contains(errorOf([&] { readEnviSpectralLibrary(dir / "l.sli"); }),
                         "\"samples = 1e300\" is not a non-negative integer"));
}

TEST(FuzzRegressions, EnviLibraryWithNoSpectra) {
    TempDir dir;
    writeText(dir / "l.hdr",
              "ENVI\nsamples = 2\nlines = 0\nbands = 1\ndata type = 4\nwavelength = {400,500}\n");
    writeText(dir / "l.sli", "");
    EXPECT_TRUE(contains(errorOf([&] { readEnviSpectralLibrary(dir / "l.sli"); }), "no spectra (lines = 0)"));
}

TEST(FuzzRegressions, CubeHeaderOffsetMustBeANonNegativeInteger) {
    TempDir dir;
    writeRaw(dir / "c.img", std::vector<float>(4));
    for (const std::string offset : {"-8", "1e30", "2.5"}) {
        std::string header = enviHeader(2, 2, 1, 4, "bip");
        header.replace(header.find("header offset = 0"), 17, "header offset = " + offset);
        writeText(dir / "c.hdr", header);
        // Checked in the header before GDAL reads it (GDAL used to refuse only the negative one itself).
        const std::string message = errorOf([&] { readCube(dir / "c.hdr"); });
        EXPECT_TRUE(contains(message, "c.hdr: ")) << offset;
        EXPECT_TRUE(contains(
            message, "header field \"header offset\" is \"" + offset + "\"; allowed: a whole number"));
    }
}
