// The band mask: which bands every measure compares over (bbl, bands without data, --exclude-nm), the
// compacted cube and calibration, and the classifiers scoring over the kept bands only.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cube/labelraster.h"
#include "evaluate/referenceevaluation.h"
#include "pipeline/frameclassifier.h"
#include "plugin/pluginregistry.h"
#include "spectral/bandmask.h"
#include "spectral/cubespectrum.h"
#include "spectral/labelmeans.h"
#include "spectral/pixelpick.h"
#include "util/error.h"

using namespace spectramap;

namespace {

constexpr double kNoData = -32768;

// 3 x 2 pixels, 5 float bands at 400, 500, ... 800 nm; band b of pixel p holds 0.1 * (b + 1) + 0.01 * p.
Cube fiveBandCube() {
    Cube cube(2, 3, 5, SampleType::Float32);
    cube.metadata().wavelengthsNm = {400, 500, 600, 700, 800};
    cube.metadata().fwhmNm = {10, 11, 12, 13, 14};
    cube.metadata().bandNames = {"a", "b", "c", "d", "e"};
    cube.metadata().dataIgnoreValue = kNoData;
    cube.metadata().sourcePath = "/data/five.img";
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            for (int b = 0; b < 5; ++b) cube.setSample(x, y, b, 0.1 * (b + 1) + 0.01 * (y * 3 + x));
    return cube;
}

void fillBand(Cube& cube, int band, double value) {
    for (int y = 0; y < cube.height(); ++y)
        for (int x = 0; x < cube.width(); ++x) cube.spectrum<float>(x, y)[band] = static_cast<float>(value);
}

std::string errorOf(const auto& call) {
    try {
        call();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

const PluginRegistry& registry() {
    static const PluginRegistry instance({SPECTRAMAP_PLUGIN_BUILD_DIR});
    return instance;
}

}  // namespace

TEST(BandMask, KeepsEveryBandOfAGoodCube) {
    const BandMask mask = bandMaskFor(fiveBandCube());
    EXPECT_TRUE(mask.allKept());
    EXPECT_EQ(mask.keptBands(), (std::vector<int>{0, 1, 2, 3, 4}));
}

TEST(BandMask, LeavesOutBblNoDataNanAndExcludedBands) {
    Cube cube = fiveBandCube();
    cube.metadata().sourceFields["bbl"] = "{1, 0, 1, 1, 1}";
    fillBand(cube, 2, kNoData);
    fillBand(cube, 3, std::numeric_limits<double>::quiet_NaN());
    const BandMask mask = bandMaskFor(cube, BandSelection{{{790, 810}}, {}});
    EXPECT_EQ(mask.use(0), BandUse::Kept);
    EXPECT_EQ(mask.use(1), BandUse::BadBandList);
    EXPECT_EQ(mask.use(2), BandUse::NoData);
    EXPECT_EQ(mask.use(3), BandUse::NoData);
    EXPECT_EQ(mask.use(4), BandUse::Excluded);
    EXPECT_EQ(mask.keptCount(), 1);
}

TEST(BandMask, ABandWithDataInOnePixelIsKept) {
    Cube cube = fiveBandCube();
    fillBand(cube, 2, kNoData);
    cube.setSample(2, 1, 2, 0.3);  // the last pixel
    EXPECT_TRUE(bandMaskFor(cube).allKept());
}

TEST(BandMask, RefusesABblOfTheWrongLength) {
    Cube cube = fiveBandCube();
    cube.metadata().sourceFields["bbl"] = "{1, 1, 1}";
    EXPECT_EQ(errorOf([&] { bandMaskFor(cube); }),
              "/data/five.img: the bad band list (bbl) has 3 entries for 5 bands");
}

TEST(BandMask, RefusesAMaskThatLeavesNoBand) {
    Cube cube = fiveBandCube();
    cube.metadata().sourceFields["bbl"] = "{0, 0, 0, 0, 0}";
    EXPECT_NE(errorOf([&] { bandMaskFor(cube); }).find("/data/five.img: every band is bad"),
              std::string::npos);
    Cube empty = fiveBandCube();
    for (int b = 0; b < 5; ++b) fillBand(empty, b, kNoData);
    EXPECT_NE(errorOf([&] { bandMaskFor(empty); }).find("every band is bad (bbl) or holds no data"),
              std::string::npos);
    EXPECT_EQ(
        errorOf([&] {
            bandMaskFor(fiveBandCube(), BandSelection{{{300, 900}}, {}});
        }),
        "/data/five.img: --exclude-nm 300-900 leaves no band of 5 to classify with (the others are bad or "
        "hold no data)");
}

TEST(BandMask, UsesOnlyTheBandNumbersListed) {
    Cube cube = fiveBandCube();
    cube.metadata().sourceFields["bbl"] = "{1, 1, 1, 0, 1}";
    // Band numbers count from 1; a listed band the bbl marks bad stays out for the bbl's reason.
    const BandMask mask = bandMaskFor(cube, BandSelection{{}, {{2, 2}, {4, 5}}});
    EXPECT_EQ(mask.use(0), BandUse::Excluded);
    EXPECT_EQ(mask.use(1), BandUse::Kept);
    EXPECT_EQ(mask.use(2), BandUse::Excluded);
    EXPECT_EQ(mask.use(3), BandUse::BadBandList);
    EXPECT_EQ(mask.use(4), BandUse::Kept);
    // With --exclude-nm too: both apply.
    EXPECT_EQ(bandMaskFor(cube, BandSelection{{{790, 810}}, {{2, 5}}}).keptBands(), (std::vector<int>{1, 2}));
}

TEST(BandMask, RefusesBandNumbersPastTheCubeAndASelectionOfNoGoodBand) {
    EXPECT_EQ(errorOf([&] {
                  bandMaskFor(fiveBandCube(), BandSelection{{}, {{1, 6}}});
              }),
              "/data/five.img: --bands 1-6 names band 6, and the cube has 5 bands");
    Cube cube = fiveBandCube();
    fillBand(cube, 1, kNoData);
    EXPECT_EQ(errorOf([&] {
                  bandMaskFor(cube, BandSelection{{{600, 800}}, {{2, 5}}});
              }),
              "/data/five.img: --exclude-nm 600-800 with --bands 2-5 leaves no band of 5 to classify with "
              "(the others are bad or hold no data)");
}

TEST(BandMask, ParsesAndWritesBandRanges) {
    const std::vector<BandRange> ranges = parseBandRanges(" 1-120, 135 ,140-218");
    EXPECT_EQ(ranges, (std::vector<BandRange>{{1, 120}, {135, 135}, {140, 218}}));
    EXPECT_EQ(bandRangesText(ranges), "1-120,135,140-218");
    for (const char* bad : {"", "0-5", "5-3", "1.5", "a", "1-", "1-120,", "-3"})
        EXPECT_NE(errorOf([&] { parseBandRanges(bad); }).find("is no band number or range"),
                  std::string::npos)
            << bad;
}

TEST(BandMask, ExcludingWavelengthsNeedsThem) {
    Cube cube = fiveBandCube();
    cube.metadata().wavelengthsNm.clear();
    EXPECT_NE(errorOf([&] {
                  bandMaskFor(cube, BandSelection{{{400, 450}}, {}});
              }).find("needs wavelengths"),
              std::string::npos);
}

TEST(BandMask, ParsesAndWritesNmRanges) {
    const std::vector<NmRange> ranges = parseNmRanges("1340-1460, 1790.5-1960");
    ASSERT_EQ(ranges.size(), 2u);
    EXPECT_EQ(ranges[1], (NmRange{1790.5, 1960}));
    EXPECT_EQ(nmRangesText(ranges), "1340-1460,1790.5-1960");
    for (const char* bad : {"", "1340", "1460-1340", "a-b", "1340-1460,", "1340-1460-1500"})
        EXPECT_NE(errorOf([&] { parseNmRanges(bad); }).find("is no wavelength range"), std::string::npos)
            << bad;
}

TEST(BandMask, CompactsTheCubeItsMetadataAndACalibration) {
    Cube cube = fiveBandCube();
    cube.metadata().sourceFields["bbl"] = "{1, 0, 1, 1, 0}";
    const BandMask mask = bandMaskFor(cube);
    const Cube kept = keepBands(cube, mask);
    ASSERT_EQ(kept.bands(), 3);
    EXPECT_EQ(kept.metadata().wavelengthsNm, (std::vector<double>{400, 600, 700}));
    EXPECT_EQ(kept.metadata().fwhmNm, (std::vector<double>{10, 12, 13}));
    EXPECT_EQ(kept.metadata().bandNames, (std::vector<std::string>{"a", "c", "d"}));
    EXPECT_EQ(kept.metadata().sourceFields.count("bbl"), 0u);  // it described the full cube
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x) {
            EXPECT_EQ(kept.sample(x, y, 0), cube.sample(x, y, 0));
            EXPECT_EQ(kept.sample(x, y, 1), cube.sample(x, y, 2));
            EXPECT_EQ(kept.sample(x, y, 2), cube.sample(x, y, 3));
        }
    const BandAffine affine{{1, 2, 3, 4, 5}, {10, 20, 30, 40, 50}};
    EXPECT_EQ(keepBands(affine, mask), (BandAffine{{1, 3, 4}, {10, 30, 40}}));
    Cube storage;
    EXPECT_EQ(&cubeOfKeptBands(cube, BandMask(std::vector<BandUse>(5, BandUse::Kept)), storage), &cube);
}

// An all-no-data band made every pixel unknown; a no-data sample in a kept band still does.
TEST(BandMask, FrameClassifierScoresOverTheKeptBandsOnly) {
    Cube cube = fiveBandCube();
    cube.metadata().fwhmNm.clear();  // the reference is then interpolated at the band centres: exact
    fillBand(cube, 1, kNoData);
    cube.setSample(1, 0, 3, kNoData);  // one pixel lacks a kept band
    SpectralLibrary library;
    SpectralClass cls;
    cls.id = 1;
    cls.name = "only";
    ReferenceSpectrum spectrum;
    spectrum.wavelengthsNm = {400, 500, 600, 700, 800};
    spectrum.values = {0.1, 0.2, 0.3, 0.4, 0.5};
    cls.spectra.push_back(spectrum);
    library.addClass(cls);
    ClassifyOptions options;
    options.classifierId = "classifiers.euclidean";
    options.threshold = 1e9;
    const ClassificationResult result = FrameClassifier(registry(), options).classify(cube, library);
    std::size_t unknown = 0;
    for (auto label : result.labels) unknown += label == 0;
    EXPECT_EQ(unknown, 1u);
    EXPECT_EQ(result.labels[1], 0);
    // Pixel 0 matches the reference exactly on the kept bands.
    EXPECT_NEAR(result.bestScore[0], 0.0, 1e-3);  // float kernels: |x|^2 - 2 x.r + |r|^2

    // A calibration is compacted with the cube: doubling band 0 only moves pixel 0 by 0.1 there.
    const BandAffine calibration{{2, 1, 1, 1, 1}, {0, 0, 0, 0, 0}};
    const ClassificationResult calibrated =
        FrameClassifier(registry(), options).classify(cube, library, nullptr, &calibration);
    EXPECT_NEAR(calibrated.bestScore[0], 0.1, 1e-3);

    // Excluding 750-850 nm leaves band 4 out too: pixel 5 differs from the reference by 0.05 on 3 bands.
    options.bandSelection.excludeNm = {{750, 850}};
    const ClassificationResult excluded = FrameClassifier(registry(), options).classify(cube, library);
    EXPECT_NEAR(excluded.bestScore[5], std::sqrt(3 * 0.05 * 0.05), 1e-3);  // 0.1 over 4 bands
}

TEST(BandMask, ClassMeanEvaluationUsesTheKeptBands) {
    Cube cube = fiveBandCube();
    fillBand(cube, 4, kNoData);
    LabelRaster truth;
    truth.width = 3;
    truth.height = 2;
    truth.labels = {1, 1, 1, 2, 2, 2};
    const ConfusionMatrix m =
        evaluateClassMeans(*registry().createClassifier("classifiers.euclidean"), cube, truth, {});
    EXPECT_EQ(m.unknown(), 0u);
    EXPECT_DOUBLE_EQ(m.overallAccuracy(), 1.0);
    ReferenceEvaluationSettings settings;
    settings.bandSelection.excludeNm = {{0, 1000}};
    EXPECT_NE(errorOf([&] {
                  evaluateClassMeans(*registry().createClassifier("classifiers.sam"), cube, truth, settings);
              }).find("leaves no band"),
              std::string::npos);
}

// Rows are copied in chunks over threads, kept bands in runs: every sample lands where the serial copy puts
// it.
TEST(BandMask, CompactsManyRowsOverThreads) {
    Cube cube(50, 7, 6, SampleType::UInt16);
    for (int y = 0; y < 50; ++y)
        for (int x = 0; x < 7; ++x)
            for (int b = 0; b < 6; ++b) cube.setSample(x, y, b, (y * 7 + x) * 6 + b);
    const BandMask mask(
        {BandUse::Excluded, BandUse::Kept, BandUse::Kept, BandUse::NoData, BandUse::Kept, BandUse::Kept});
    const Cube kept = keepBands(cube, mask, 3);
    ASSERT_EQ(kept.bands(), 4);
    const int source[] = {1, 2, 4, 5};
    for (int y = 0; y < 50; ++y)
        for (int x = 0; x < 7; ++x)
            for (int k = 0; k < 4; ++k)
                ASSERT_EQ(kept.sample(x, y, k), cube.sample(x, y, source[k])) << x << "," << y;
}

// A spectrum taken from a cube with an empty band: the band is a gap (NaN) in the pick and is dropped, with
// its wavelength, from the reference; the pixel still counts (EnMAP's empty water-vapour bands made every
// pick fail).
TEST(CubeSpectrum, APickAndAClassMeanHoldTheBandsWithData) {
    Cube cube = fiveBandCube();
    fillBand(cube, 2, kNoData);
    cube.setSample(1, 0, 4, kNoData);  // pixel 1 lacks a kept band: left out of windows and means
    const PixelPick one = pickSpectrum(cube, 0, 0);
    EXPECT_EQ(one.pixelsUsed, 1);
    EXPECT_TRUE(std::isnan(one.values[2]));
    EXPECT_NEAR(one.values[4], 0.5, 1e-6);
    const PixelPick window = pickSpectrum(cube, 1, 0, 3);
    EXPECT_EQ(window.pixelsUsed, 5) << "six pixels, one without data in a kept band";
    EXPECT_THROW(pickSpectrum(cube, 1, 0), Error);

    const ReferenceSpectrum reference = spectrumOfKeptBands(cube, one.mask, one.values);
    EXPECT_EQ(reference.wavelengthsNm, (std::vector<double>{400, 500, 700, 800}));
    EXPECT_EQ(reference.fwhmNm, (std::vector<double>{10, 11, 13, 14}));
    ASSERT_EQ(reference.values.size(), 4u);
    EXPECT_NEAR(reference.values[2], 0.4, 1e-6);
    EXPECT_EQ(reference.valueUnit, "data");

    LabelRaster labels(LabelImage(3, 2));
    for (int x = 0; x < 3; ++x) labels.at(x, 0) = 1;
    const SpectralLibrary library = libraryFromLabels(cube, labels);
    ASSERT_EQ(library.size(), 1u);
    const ReferenceSpectrum& mean = library.classes().front().spectra.front();
    EXPECT_EQ(mean.wavelengthsNm, (std::vector<double>{400, 500, 700, 800}));
    EXPECT_EQ(mean.provenance.pixelCount, 2) << "pixels 0 and 2 of the first row";
    EXPECT_NEAR(mean.values[0], 0.1 + 0.01, 1e-6);
}

// The reference made of the kept bands classifies the cube it came from: its own pixel scores best.
TEST(CubeSpectrum, AReferenceOfTheKeptBandsClassifiesTheCube) {
    Cube cube = fiveBandCube();
    fillBand(cube, 1, kNoData);
    cube.setSample(2, 1, 0, 0.9);  // the last pixel differs in the first band
    SpectralLibrary library;
    for (int p : {0, 5}) {
        const PixelPick pick = pickSpectrum(cube, p % 3, p / 3);
        library.addSpectrum(p == 0 ? "first" : "last", spectrumOfKeptBands(cube, pick.mask, pick.values), "");
    }
    ClassifyOptions options;
    options.classifierId = "classifiers.euclidean";
    const ClassificationResult result = FrameClassifier(registry(), options).classify(cube, library);
    EXPECT_EQ(result.labels[0], library.classes()[0].id);
    EXPECT_EQ(result.labels[5], library.classes()[1].id);
}
