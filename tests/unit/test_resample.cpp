// Resampling reference spectra onto band centres: linear interpolation, Gaussian spectral response functions,
// and the rules for out-of-range bands, bad values and invalid sources.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "errors.h"
#include "spectral/resample.h"
#include "util/error.h"

using namespace spectramap;

using spectramap::test::contains;
using spectramap::test::errorOf;

namespace {

std::vector<double> range(double first, double last, double step) {
    std::vector<double> values;
    for (int i = 0; first + i * step <= last + 1e-9; ++i) values.push_back(first + i * step);
    return values;
}

ReferenceSpectrum spectrumOf(std::vector<double> wavelengthsNm, std::vector<double> values,
                             std::string unit = "reflectance") {
    ReferenceSpectrum sp;
    sp.wavelengthsNm = std::move(wavelengthsNm);
    sp.values = std::move(values);
    sp.valueUnit = std::move(unit);
    return sp;
}

double line(double wavelengthNm) {
    return 0.05 + 0.0007 * wavelengthNm;
}

}  // namespace

TEST(Resample, LinearInterpolationReproducesALine) {
    const auto wl = range(400, 900, 10);
    std::vector<double> values;
    for (double w : wl) values.push_back(line(w));
    const std::vector<double> targets{403.7, 410.0, 555.55, 899.9, 650.0};
    const ResampledSpectrum r = resampleSpectrum(spectrumOf(wl, values), targets);
    ASSERT_EQ(r.values.size(), targets.size());
    for (std::size_t b = 0; b < targets.size(); ++b) EXPECT_NEAR(r.values[b], line(targets[b]), 1e-12) << b;
    EXPECT_TRUE(r.outOfRangeBands.empty());
    EXPECT_TRUE(r.noDataBands.empty());
}

TEST(Resample, LinearInterpolationBetweenTwoSamples) {
    // Halfway between 0.2 and 0.6 is 0.4, a quarter of the way is 0.3: the plain definition.
    const ResampledSpectrum r = resampleSpectrum(spectrumOf({500, 520}, {0.2, 0.6}), {510, 505});
    EXPECT_DOUBLE_EQ(r.values[0], 0.4);
    EXPECT_DOUBLE_EQ(r.values[1], 0.3);
}

TEST(Resample, GaussianOfAConstantIsTheConstant) {
    // Uneven source sampling too: the trapezoid weights must normalise whatever the spacing.
    std::mt19937 random(7);
    std::uniform_real_distribution<double> step(0.3, 3.0);
    std::vector<double> wl{350};
    while (wl.back() < 1100) wl.push_back(wl.back() + step(random));
    const std::vector<double> values(wl.size(), 0.37);
    const auto targets = range(420, 1000, 17);
    const std::vector<double> fwhm(targets.size(), 10.0);
    const ResampledSpectrum r = resampleSpectrum(spectrumOf(wl, values), targets, fwhm);
    for (std::size_t b = 0; b < targets.size(); ++b) EXPECT_NEAR(r.values[b], 0.37, 1e-13) << targets[b];
}

TEST(Resample, GaussianOfALineOnASymmetricGridIsTheLineAtTheCentre) {
    const auto wl = range(400, 900, 1);
    std::vector<double> values;
    for (double w : wl) values.push_back(line(w));
    const ResampledSpectrum r = resampleSpectrum(spectrumOf(wl, values), {500, 650.5}, {12, 20});
    EXPECT_NEAR(r.values[0], line(500), 1e-12);
    EXPECT_NEAR(r.values[1], line(650.5), 1e-12);
}

TEST(Resample, GaussianOfANarrowPeakBroadensAsTheory) {
    // A Gaussian peak (sigma 2 nm, height 1) seen through a Gaussian band of FWHM 10 nm: the result is a
    // Gaussian of sigma sqrt(2^2 + s^2), so at the centre it is 2 / sqrt(4 + s^2) and at half the FWHM
    // further it drops to exp(-0.5 * 5^2 / (4 + s^2)) of that. Linear interpolation would have returned 1 at
    // the centre.
    const double sigmaPeak = 2.0;
    const double sigmaBand = 10.0 / 2.354820045030949;
    const auto wl = range(500, 700, 0.5);
    std::vector<double> values;
    for (double w : wl) values.push_back(std::exp(-0.5 * std::pow((w - 600) / sigmaPeak, 2)));
    const ResampledSpectrum r = resampleSpectrum(spectrumOf(wl, values), {600, 605, 640}, {10, 10, 10});
    const double total = std::hypot(sigmaPeak, sigmaBand);
    const double centre = sigmaPeak / total;
    EXPECT_NEAR(r.values[0], centre, 1e-6);
    EXPECT_NEAR(r.values[1], centre * std::exp(-0.5 * 25 / (total * total)), 1e-6);
    EXPECT_NEAR(r.values[2], 0.0, 1e-6);
    EXPECT_LT(r.values[0], 0.5);
}

TEST(Resample, NarrowBandsAreInterpolatedLinearly) {
    // FWHM 0.5 nm on a 10 nm grid would fall between the samples: the band is interpolated instead.
    const ResampledSpectrum r = resampleSpectrum(spectrumOf({500, 510, 520}, {0.1, 0.9, 0.1}), {505}, {0.5});
    EXPECT_DOUBLE_EQ(r.values[0], 0.5);
}

TEST(Resample, BandsOutsideTheSourceRangeAreNaNAndReported) {
    const auto wl = range(400, 700, 10);
    const std::vector<double> values(wl.size(), 0.25);
    // Half a source step (5 nm) of tolerance at each end: 395 and 704 are in, 394 and 706 out.
    const std::vector<double> targets{380, 394, 395, 400, 550, 704, 706, 900};
    for (const bool gaussian : {false, true}) {
        const std::vector<double> fwhm =
            gaussian ? std::vector<double>(targets.size(), 12.0) : std::vector<double>{};
        const ResampledSpectrum r = resampleSpectrum(spectrumOf(wl, values), targets, fwhm);
        EXPECT_EQ(r.outOfRangeBands, (std::vector<int>{0, 1, 6, 7})) << gaussian;
        for (int b : {0, 1, 6, 7}) EXPECT_TRUE(std::isnan(r.values[static_cast<std::size_t>(b)])) << b;
        for (int b : {2, 3, 4, 5}) EXPECT_NEAR(r.values[static_cast<std::size_t>(b)], 0.25, 1e-13) << b;
        EXPECT_TRUE(r.noDataBands.empty());
    }
}

TEST(Resample, SourceWavelengthsThatAreNotNumbersAreRejected) {
    EXPECT_TRUE(contains(errorOf([] {
                             resampleSpectrum(spectrumOf({400, NAN, 420}, {1, 2, 3}), {405});
                         }),
                         "wavelength 2 is not a number"));
    EXPECT_TRUE(contains(errorOf([] {
                             resampleSpectrum(spectrumOf({400, 400}, {1, 2}), {405});
                         }),
                         "at least two samples"));
    EXPECT_TRUE(contains(errorOf([] { resampleSpectrum(spectrumOf({400, 410}, {1}), {405}); }), "values"));
    EXPECT_TRUE(contains(errorOf([] { resampleSpectrum(spectrumOf({}, {}), {405}); }), "no wavelengths"));
    EXPECT_TRUE(contains(errorOf([] {
                             resampleSpectrum(spectrumOf({400, 410}, {1, 2}), {405}, {1, 2});
                         }),
                         "FWHM"));
}

TEST(Resample, BadSourceValuesAreSkipped) {
    auto wl = range(400, 500, 1);
    std::vector<double> values;
    for (double w : wl) values.push_back(line(w));
    values[50] = NAN;  // 450 nm
    // Linear interpolation bridges the bad sample from its valid neighbours; the Gaussian of a line stays the
    // line.
    const ResampledSpectrum linear = resampleSpectrum(spectrumOf(wl, values), {450, 449.5});
    EXPECT_NEAR(linear.values[0], line(450), 1e-12);
    EXPECT_NEAR(linear.values[1], line(449.5), 1e-12);
    const ResampledSpectrum gaussian =
        resampleSpectrum(spectrumOf(wl, std::vector<double>(wl.size(), 0.5)), {450}, {8});
    EXPECT_NEAR(gaussian.values[0], 0.5, 1e-13);

    // A band whose response falls mostly on bad values, or past the last valid sample, has no data.
    std::vector<double> mostlyBad(wl.size(), NAN);
    for (std::size_t i = 0; i < 20; ++i) mostlyBad[i] = 0.3;  // valid only at 400-419 nm
    const ResampledSpectrum r = resampleSpectrum(spectrumOf(wl, mostlyBad), {410, 450, 460}, {5, 5, 0});
    EXPECT_NEAR(r.values[0], 0.3, 1e-13);
    EXPECT_TRUE(std::isnan(r.values[1]));
    EXPECT_TRUE(std::isnan(r.values[2]));
    EXPECT_EQ(r.noDataBands, (std::vector<int>{1, 2}));
    EXPECT_TRUE(r.outOfRangeBands.empty());
}

TEST(Resample, SpectrumOnTheTargetBandsIsCopiedUnchanged) {
    // A pixel picked from the cube must not be smoothed again by the cube's own response functions.
    const std::vector<double> wl{400, 410, 420, 430};
    const std::vector<double> spiky{0.1, 0.9, 0.1, 0.9};
    const ResampledSpectrum r = resampleSpectrum(spectrumOf(wl, spiky), wl, {15, 15, 15, 15});
    EXPECT_EQ(r.values, spiky);
}

TEST(Resample, LibraryMeansAndReports) {
    SpectralLibrary library;
    SpectralClass soil;
    soil.name = "soil";
    soil.spectra.push_back(spectrumOf({400, 500, 600, 700}, {0.1, 0.2, 0.3, 0.4}));
    soil.spectra.push_back(spectrumOf({500, 600, 700, 800}, {0.4, 0.5, 0.6, 0.7}));
    library.addClass(soil);
    SpectralClass empty;
    empty.name = "not yet picked";
    library.addClass(empty);

    const std::vector<double> targets{400, 600, 800, 1000};
    const ResampledLibrary r = resampleLibrary(library, targets);
    ASSERT_EQ(r.classes.size(), 2u);
    const ResampledClass& c = r.classes[0];
    EXPECT_EQ(c.name, "soil");
    EXPECT_EQ(c.id, library.classes()[0].id);
    EXPECT_EQ(c.valueUnit, "reflectance");
    ASSERT_EQ(c.spectra.size(), 2u);
    EXPECT_DOUBLE_EQ(c.mean[0], 0.1);              // only the first spectrum reaches 400 nm
    EXPECT_DOUBLE_EQ(c.mean[1], (0.3 + 0.5) / 2);  // both
    EXPECT_DOUBLE_EQ(c.mean[2], 0.7);              // only the second reaches 800 nm
    EXPECT_TRUE(std::isnan(c.mean[3]));            // neither
    EXPECT_EQ(c.outOfRangeBands, (std::vector<int>{0, 2, 3}));
    EXPECT_EQ(c.noDataBands, (std::vector<int>{3}));
    EXPECT_TRUE(r.classes[1].spectra.empty());
    EXPECT_TRUE(std::all_of(r.classes[1].mean.begin(), r.classes[1].mean.end(),
                            [](double v) { return std::isnan(v); }));
    EXPECT_EQ(r.wavelengthsNm, targets);
}

TEST(Resample, LibraryErrorsNameTheClass) {
    SpectralLibrary mixed;
    SpectralClass cls;
    cls.name = "roof";
    cls.spectra.push_back(spectrumOf({400, 500}, {0.1, 0.2}, "reflectance"));
    cls.spectra.push_back(spectrumOf({400, 500}, {1000, 2000}, "DN"));
    mixed.addClass(cls);
    EXPECT_TRUE(contains(errorOf([&] { resampleLibrary(mixed, {450}); }), "\"roof\" mixes value units"));

    SpectralLibrary broken;
    SpectralClass bad;
    bad.name = "tarmac";
    bad.spectra.push_back(spectrumOf({400, 500}, {0.1, 0.2}));
    bad.spectra.push_back(spectrumOf({500, NAN}, {0.1, 0.2}));
    broken.addClass(bad);
    const std::string message = errorOf([&] { resampleLibrary(broken, {450}); });
    EXPECT_TRUE(contains(message, "class \"tarmac\", spectrum 2")) << message;
    EXPECT_TRUE(contains(message, "not a number")) << message;
}

namespace {
// Band centres like EnMAP's: VNIR 420-1000 nm, then SWIR 900-2440 nm (the two overlap at 900-1000 nm).
std::vector<double> overlappingBands() {
    std::vector<double> bands = range(420, 1000, 10);
    const std::vector<double> swir = range(900, 2440, 10);
    bands.insert(bands.end(), swir.begin(), swir.end());
    return bands;
}
}  // namespace

// Target bands in the cube's order, VNIR then SWIR: each band gets what it would get on its own.
TEST(Resample, TargetBandsNeedNotBeSorted) {
    const std::vector<double> wl = range(350, 2500, 1);
    std::vector<double> values;
    for (double w : wl) values.push_back(line(w));
    const std::vector<double> bands = overlappingBands();
    const std::vector<double> fwhm(bands.size(), 9.0);
    const ResampledSpectrum r = resampleSpectrum(spectrumOf(wl, values), bands, fwhm);
    ASSERT_EQ(r.values.size(), bands.size());
    EXPECT_TRUE(r.outOfRangeBands.empty());
    EXPECT_TRUE(r.noDataBands.empty());
    for (std::size_t b = 0; b < bands.size(); ++b) {
        EXPECT_NEAR(r.values[b], line(bands[b]), 1e-9) << bands[b];
        const ResampledSpectrum alone = resampleSpectrum(spectrumOf(wl, values), {bands[b]}, {9.0});
        EXPECT_DOUBLE_EQ(r.values[b], alone.values[0]) << bands[b];
    }
    // The same wavelength in both spectrometers gets the same value.
    const auto vnir950 = std::find(bands.begin(), bands.end(), 950.0) - bands.begin();
    const auto swir950 = std::find(bands.begin() + vnir950 + 1, bands.end(), 950.0) - bands.begin();
    ASSERT_LT(swir950, static_cast<std::ptrdiff_t>(bands.size()));
    EXPECT_DOUBLE_EQ(r.values[static_cast<std::size_t>(vnir950)],
                     r.values[static_cast<std::size_t>(swir950)]);
}

// A spectrum picked on such a cube (its wavelengths in band order, not monotonic) goes onto other bands as
// the spectrum in wavelength order would, the two spectrometers' samples at one wavelength averaged; put
// back on its own bands it is copied unchanged.
TEST(Resample, SourceFromOverlappingSpectrometersIsPutInWavelengthOrder) {
    const std::vector<double> bands = overlappingBands();
    std::vector<double> values;
    for (std::size_t b = 0; b < bands.size(); ++b)
        values.push_back(line(bands[b]) + (b < 59 ? 0.01 : 0.0));  // the VNIR reads 0.01 higher
    const ResampledSpectrum same = resampleSpectrum(spectrumOf(bands, values), bands);
    EXPECT_EQ(same.values, values);

    const std::vector<double> targets{425, 905, 950, 995, 1500};
    const ResampledSpectrum r = resampleSpectrum(spectrumOf(bands, values), targets);
    ASSERT_EQ(r.values.size(), targets.size());
    EXPECT_TRUE(r.outOfRangeBands.empty());
    EXPECT_NEAR(r.values[0], line(425) + 0.01, 1e-12);   // VNIR only
    EXPECT_NEAR(r.values[2], line(950) + 0.005, 1e-12);  // both: their mean
    EXPECT_NEAR(r.values[1], line(905) + 0.005, 1e-12);
    EXPECT_NEAR(r.values[3], line(995) + 0.005, 1e-12);
    EXPECT_NEAR(r.values[4], line(1500), 1e-12);  // SWIR only

    // Descending wavelengths (some files run from long to short) are the same spectrum.
    std::vector<double> down = range(400, 500, 10), downValues;
    std::reverse(down.begin(), down.end());
    for (double w : down) downValues.push_back(line(w));
    EXPECT_NEAR(resampleSpectrum(spectrumOf(down, downValues), {455}).values[0], line(455), 1e-12);
}

// A pixel of such a cube read back in wavelength order (from an .sli export, say) goes back onto the cube's
// bands unchanged, not smoothed by their response functions.
TEST(Resample, SpectrumOnTheTargetBandsInAnotherOrderIsCopiedUnchanged) {
    std::vector<double> bands = range(420, 1000, 10);
    const std::vector<double> swir = range(903, 2443, 10);
    bands.insert(bands.end(), swir.begin(), swir.end());
    std::vector<double> values;
    for (std::size_t b = 0; b < bands.size(); ++b) values.push_back(b % 2 ? 0.3 : 0.1);  // smoothing shows
    std::vector<std::size_t> order(bands.size());
    for (std::size_t b = 0; b < order.size(); ++b) order[b] = b;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return bands[a] < bands[b]; });
    std::vector<double> sortedWl, sortedValues;
    for (std::size_t b : order) {
        sortedWl.push_back(bands[b]);
        sortedValues.push_back(values[b]);
    }
    const ResampledSpectrum r =
        resampleSpectrum(spectrumOf(sortedWl, sortedValues), bands, std::vector<double>(bands.size(), 20.0));
    EXPECT_EQ(r.values, values);
}
