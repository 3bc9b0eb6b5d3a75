// Writing a library as an ENVI spectral library and reading it back with the importer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "errors.h"
#include "spectral/export/envispeclibwriter.h"
#include "spectral/import/libraryimport.h"
#include "spectral/resample.h"
#include "testdata.h"
#include "util/error.h"

using namespace spectramap;
using spectramap::test::sharedDataDir;
using spectramap::test::TempDir;
namespace fs = std::filesystem;

using spectramap::test::contains;
using spectramap::test::errorOf;

namespace {

ReferenceSpectrum spectrumOf(std::vector<double> wavelengthsNm, std::vector<double> values) {
    ReferenceSpectrum sp;
    sp.wavelengthsNm = std::move(wavelengthsNm);
    sp.values = std::move(values);
    sp.valueUnit = "reflectance";
    return sp;
}

int fileCount(const fs::path& dir) {
    int count = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++count;
    return count;
}

}  // namespace

TEST(LibraryEnviExport, SharedWavelengthsRoundTrip) {
    SpectralLibrary library;
    library.name = "test";
    SpectralClass grass;
    grass.name = "grass, wet";  // a comma would split the ENVI list
    grass.spectra.push_back(spectrumOf({450.5, 550, 650}, {0.05, 0.12, 0.04}));
    library.addClass(grass);
    SpectralClass soil;
    soil.name = "soil";
    soil.spectra.push_back(spectrumOf({450.5, 550, 650}, {0.2, 0.25, 0.3}));
    soil.spectra.push_back(spectrumOf({450.5, 550, 650}, {0.21, 0.26, NAN}));
    library.addClass(soil);

    TempDir dir;
    const fs::path sli = dir / "export.sli";
    writeEnviSpectralLibrary(library, sli);
    EXPECT_TRUE(fs::exists(dir / "export.hdr"));
    EXPECT_EQ(fileCount(dir.path()), 2);  // nothing staged is left behind
    EXPECT_EQ(fs::file_size(sli), 3u * 3u * 4u);

    const SpectralLibrary back = importLibrary(sli);
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back.classes()[0].name, "grass; wet");
    EXPECT_EQ(back.classes()[1].name, "soil");
    EXPECT_EQ(back.classes()[2].name, "soil (2)");
    const ReferenceSpectrum& sp = back.classes()[1].spectra[0];
    EXPECT_EQ(sp.wavelengthsNm, (std::vector<double>{450.5, 550, 650}));
    EXPECT_EQ(sp.provenance.scaleApplied, 1.0);  // "reflectance scale factor = 1" in the header
    EXPECT_EQ(sp.values[1], static_cast<double>(0.25f));
    EXPECT_TRUE(std::isnan(back.classes()[2].spectra[0].values[2]));
}

TEST(LibraryEnviExport, DifferentWavelengthsNeedTargetBands) {
    SpectralLibrary library;
    SpectralClass a;
    a.name = "a";
    a.spectra.push_back(spectrumOf({400, 500, 600, 700}, {0.1, 0.2, 0.3, 0.4}));
    library.addClass(a);
    SpectralClass b;
    b.name = "b";
    b.spectra.push_back(spectrumOf({500, 600, 700, 800}, {0.5, 0.6, 0.7, 0.8}));
    library.addClass(b);

    TempDir dir;
    const fs::path sli = dir / "mixed.sli";
    const std::string message = errorOf([&] { writeEnviSpectralLibrary(library, sli); });
    EXPECT_TRUE(contains(message, sli.string())) << message;
    EXPECT_TRUE(contains(message, "class \"b\" has other wavelengths")) << message;
    EXPECT_EQ(fileCount(dir.path()), 0);

    // Out of a spectrum's range (its ends plus half its end step, here 350-750 nm and 450-850 nm): NaN.
    writeEnviSpectralLibrary(library, sli, EnviLibraryExportOptions{{420, 550, 760}, {}});
    const SpectralLibrary back = importLibrary(sli);
    ASSERT_EQ(back.size(), 2u);
    const auto& av = back.findByName("a")->spectra[0].values;
    const auto& bv = back.findByName("b")->spectra[0].values;
    EXPECT_FLOAT_EQ(static_cast<float>(av[0]), 0.12f);
    EXPECT_FLOAT_EQ(static_cast<float>(av[1]), 0.25f);
    EXPECT_TRUE(std::isnan(av[2]));
    EXPECT_TRUE(std::isnan(bv[0]));
    EXPECT_FLOAT_EQ(static_cast<float>(bv[1]), 0.55f);
    EXPECT_FLOAT_EQ(static_cast<float>(bv[2]), 0.76f);
    EXPECT_EQ(back.findByName("b")->spectra[0].wavelengthsNm, (std::vector<double>{420, 550, 760}));
}

TEST(LibraryEnviExport, FailedExportLeavesThePreviousFiles) {
    SpectralLibrary library;
    SpectralClass a;
    a.name = "a";
    a.spectra.push_back(spectrumOf({400, 500}, {0.1, 0.2}));
    library.addClass(a);
    TempDir dir;
    const fs::path sli = dir / "keep.sli";
    writeEnviSpectralLibrary(library, sli);
    const auto before = fs::file_size(sli);

    SpectralClass bad;
    bad.name = "bad";
    bad.spectra.push_back(spectrumOf({400, 500, 600}, {0.1, 0.2, 0.3}));
    library.addClass(bad);
    EXPECT_TRUE(contains(errorOf([&] { writeEnviSpectralLibrary(library, sli); }), "other wavelengths"));
    EXPECT_EQ(fs::file_size(sli), before);
    EXPECT_EQ(fileCount(dir.path()), 2);
    EXPECT_TRUE(contains(errorOf([&] { writeEnviSpectralLibrary(SpectralLibrary{}, dir / "empty.sli"); }),
                         "no spectra"));
    EXPECT_TRUE(
        contains(errorOf([&] { writeEnviSpectralLibrary(library, dir / "noextension"); }), "extension"));
}

TEST(LibraryEnviExport, BerlinThroughExportAndImport) {
    SPECTRAMAP_REQUIRE_SHARED_FILE("envi_speclib/library_berlin.sli");
    const SpectralLibrary berlin = importLibrary(sharedDataDir() / "envi_speclib/library_berlin.sli");
    TempDir dir;
    writeEnviSpectralLibrary(berlin, dir / "berlin.sli");
    const SpectralLibrary back = importLibrary(dir / "berlin.sli");
    ASSERT_EQ(back.size(), berlin.size());
    for (std::size_t c = 0; c < berlin.size(); ++c) {
        const auto& original = berlin.classes()[c];
        const auto& copy = back.classes()[c];
        EXPECT_EQ(copy.name, original.name);
        EXPECT_EQ(copy.spectra[0].wavelengthsNm, original.spectra[0].wavelengthsNm);
        EXPECT_EQ(copy.spectra[0].fwhmNm, original.spectra[0].fwhmNm);
        for (std::size_t i = 0; i < original.spectra[0].values.size(); ++i)
            EXPECT_EQ(copy.spectra[0].values[i],
                      static_cast<double>(static_cast<float>(original.spectra[0].values[i])));
    }
}

// Spectra on a cube whose spectrometers overlap (VNIR 420-1000 nm, then SWIR 903-2443 nm, as EnMAP): the file
// keeps the bands in the cube's order (ENVI has one wavelength list, in file order), it reads back in
// wavelength order with every sample, and goes back onto the cube's bands unchanged.
TEST(LibraryEnviExport, OverlappingSpectrometersRoundTrip) {
    std::vector<double> bands;
    for (double w = 420; w <= 1000; w += 10) bands.push_back(w);
    for (double w = 903; w <= 2443; w += 10) bands.push_back(w);
    std::vector<double> values;
    for (std::size_t b = 0; b < bands.size(); ++b)
        values.push_back(0.1 + 0.0001 * bands[b] + (b < 59 ? 0.01 : 0));
    SpectralLibrary library;
    SpectralClass roof;
    roof.name = "roof";
    roof.spectra.push_back(spectrumOf(bands, values));
    library.addClass(roof);

    TempDir dir;
    const fs::path sli = dir / "enmap.sli";
    writeEnviSpectralLibrary(library, sli);
    std::ifstream header(dir / "enmap.hdr");
    std::string text((std::istreambuf_iterator<char>(header)), std::istreambuf_iterator<char>());
    std::erase_if(text, [](char ch) { return ch == ' ' || ch == '\n'; });  // the list wraps its lines
    EXPECT_TRUE(contains(text, "wavelength={420,430,")) << text;
    EXPECT_TRUE(contains(text, "990,1000,903,913")) << text;  // the file's order: VNIR, then SWIR

    const SpectralLibrary back = importLibrary(sli);
    ASSERT_EQ(back.size(), 1u);
    const ReferenceSpectrum& read = back.classes()[0].spectra[0];
    ASSERT_EQ(read.wavelengthsNm.size(), bands.size());
    EXPECT_TRUE(std::is_sorted(read.wavelengthsNm.begin(), read.wavelengthsNm.end()));
    for (std::size_t b = 0; b < bands.size(); ++b) {
        const auto at = std::find(read.wavelengthsNm.begin(), read.wavelengthsNm.end(), bands[b]);
        ASSERT_NE(at, read.wavelengthsNm.end()) << bands[b];
        EXPECT_FLOAT_EQ(
            static_cast<float>(read.values[static_cast<std::size_t>(at - read.wavelengthsNm.begin())]),
            static_cast<float>(values[b]))
            << bands[b];
    }
    const ResampledSpectrum onCube = resampleSpectrum(read, bands, std::vector<double>(bands.size(), 8.0));
    for (std::size_t b = 0; b < bands.size(); ++b)
        EXPECT_FLOAT_EQ(static_cast<float>(onCube.values[b]), static_cast<float>(values[b])) << bands[b];

    // A library in wavelength order exported onto those bands: the file has them in the cube's order too.
    SpectralLibrary sorted;
    SpectralClass soil;
    soil.name = "soil";
    soil.spectra.push_back(spectrumOf({400, 2500}, {0.2, 0.4}));
    sorted.addClass(soil);
    writeEnviSpectralLibrary(sorted, dir / "onbands.sli", EnviLibraryExportOptions{bands, {}});
    const SpectralLibrary soilLibrary = importLibrary(dir / "onbands.sli");
    const ReferenceSpectrum& soilBack = soilLibrary.classes()[0].spectra[0];
    ASSERT_EQ(soilBack.values.size(), bands.size());
    for (std::size_t k = 0; k < soilBack.values.size(); ++k)
        EXPECT_NEAR(soilBack.values[k], 0.2 + 0.2 * (soilBack.wavelengthsNm[k] - 400) / 2100, 1e-6);
}
