// A calibration folded into the similarity classifiers (ClassifierSettings::inputAffine) against what it
// replaces: the cube calibrated first (applyBandAffine, float32) and classified by the plain double-precision
// reference. Raw frames as a camera records them, DN = reflectance x gain_b + dark_b + noise, with gains ten
// times apart across the bands and the affine map from a white reference (so every shift is negative: dark
// subtraction), for every measure, sample type and instruction set, and both uint8 kernels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "calibrate/radiometriccalibration.h"
#include "pipeline/frameclassifier.h"
#include "plugin/pluginregistry.h"
#include "referenceclassifier.h"
#include "similarity/similarityclassifier.h"
#include "util/error.h"

using namespace spectramap;
using kernels::KernelIsa;

namespace {

// How a sample type's camera records reflectance: DN per unit reflectance in the strongest band (the weakest
// has a tenth of it), the dark level and the noise, in DN.
struct Sensor {
    double peakGainDn, darkDn, noiseDn;
};

Sensor sensorFor(SampleType type) {
    switch (type) {
        case SampleType::UInt8:
            return {280, 12, 1.5};
        case SampleType::UInt16:
            return {3600, 200, 12};
        case SampleType::Int16:
            return {3000, 150, 10};
        case SampleType::Float32:
            return {450, 30, 1.5};
    }
    return {1, 0, 0};
}

// Smooth reflectance curves between about 0.05 and 0.6, like vegetation, soil and tarps.
std::vector<double> reflectanceCurve(std::mt19937& rng, int bands) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double level = 0.1 + 0.3 * u(rng), slope = 0.25 * u(rng), wave = 0.08 * u(rng), phase = 6 * u(rng);
    std::vector<double> r(bands);
    for (int b = 0; b < bands; ++b) {
        const double t = static_cast<double>(b) / bands;
        r[b] = std::clamp(level + slope * t + wave * std::sin(7 * t + phase), 0.05, 0.6);
    }
    return r;
}

struct CalibratedScene {
    Cube raw;
    BandAffine affine;
    std::vector<ClassReference> references;  // reflectance
    std::size_t zeroPixel = 0, ignoredPixel = 0;
};

CalibratedScene makeScene(SampleType type, int width, int height, int bands, int classes, unsigned seed) {
    std::mt19937 rng(seed);
    const Sensor sensor = sensorFor(type);
    CalibratedScene scene;
    for (int k = 0; k < classes; ++k)
        scene.references.push_back({k + 1, "material" + std::to_string(k), reflectanceCurve(rng, bands), {}});
    // Gains ten times apart, in no particular order over the bands; dark levels vary too.
    std::vector<double> gainDn(bands), darkDn(bands), whiteDn(bands);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int b = 0; b < bands; ++b) {
        gainDn[b] = sensor.peakGainDn * (b % 7 == 3 ? 0.1 : 0.1 + 0.9 * u(rng));
        darkDn[b] = sensor.darkDn * (0.6 + 0.8 * u(rng));
    }
    gainDn[bands / 2] = sensor.peakGainDn;
    // The white reference: a 95 % panel, averaged (no noise left).
    const std::vector<double> panel(bands, 0.95);
    for (int b = 0; b < bands; ++b) whiteDn[b] = 0.95 * gainDn[b] + darkDn[b];
    scene.affine = whiteReferenceCalibration(darkDn, whiteDn, panel).affineFor();

    scene.raw = Cube(height, width, bands, type);
    std::uniform_int_distribution<int> pick(0, classes - 1);
    std::uniform_real_distribution<double> illumination(0.5, 1.25);  // shade to sun
    std::normal_distribution<double> noise(0.0, sensor.noiseDn);
    std::normal_distribution<double> texture(0.0, 0.02);  // the material itself varies
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::vector<double>& r = scene.references[pick(rng)].spectrum;
            const double g = illumination(rng);
            for (int b = 0; b < bands; ++b) {
                const double rho = std::max(0.0, g * r[b] * (1 + texture(rng)));
                double dn = rho * gainDn[b] + darkDn[b] + noise(rng);
                if (type != SampleType::Float32) dn = std::round(dn);
                scene.raw.setSample(x, y, b, dn);
            }
        }
    // An all-zero raw pixel (no data), and one with the data ignore value in one band (no data either).
    scene.zeroPixel = static_cast<std::size_t>(1) * width + 2;
    for (int b = 0; b < bands; ++b) scene.raw.setSample(2, 1, b, 0);
    const double ignore = type == SampleType::Float32 ? -9999.0 : type == SampleType::UInt8 ? 255.0 : 9999.0;
    scene.raw.metadata().dataIgnoreValue = ignore;
    scene.ignoredPixel = static_cast<std::size_t>(3) * width + 5;
    scene.raw.setSample(5, 3, bands / 3, ignore);
    if (type == SampleType::Float32) scene.raw.setSample(7, 4, 1, std::numeric_limits<double>::quiet_NaN());
    return scene;
}

struct Agreement {
    std::size_t pixels = 0, labelsDiffer = 0;
    double bestScoreError = 0, classScoreError = 0;
};

// The folded result against the reference on the calibrated cube, over the pixels both give a score
// (everything but the all-zero raw pixel, which the folded path leaves as no data).
Agreement compare(const ClassificationResult& folded, const ClassificationResult& expected,
                  const CalibratedScene& scene) {
    Agreement a;
    const std::size_t n = expected.labels.size();
    EXPECT_EQ(folded.classIds, expected.classIds);
    for (std::size_t i = 0; i < n; ++i) {
        if (i == scene.zeroPixel) continue;
        if (std::isnan(expected.bestScore[i])) {
            EXPECT_TRUE(std::isnan(folded.bestScore[i])) << "pixel " << i;
            EXPECT_EQ(folded.labels[i], 0) << "pixel " << i;
            continue;
        }
        ++a.pixels;
        a.labelsDiffer += folded.labels[i] != expected.labels[i];
        a.bestScoreError =
            std::max(a.bestScoreError, std::abs(double(folded.bestScore[i]) - expected.bestScore[i]));
        for (std::size_t k = 0; k < expected.classIds.size(); ++k) {
            const double e = expected.classScores[k * n + i], f = folded.classScores[k * n + i];
            a.classScoreError = std::max(a.classScoreError, std::isnan(f) ? 1e9 : std::abs(f - e));
        }
    }
    return a;
}

// What the fold replaces: the cube calibrated first, then the plain double-precision classifier.
ClassificationResult calibratedFirst(SimilarityMeasure measure, const CalibratedScene& scene,
                                     const ClassifierSettings& settings) {
    return classifyReference(measure, applyBandAffine(scene.raw, scene.affine), scene.references, settings);
}

// The requirement: at least 99.9 % of the labels agree, every score within 1e-3.
void expectWithinRequirement(const Agreement& a, const std::string& what) {
    EXPECT_LE(a.labelsDiffer, a.pixels / 1000) << what << ": at least 99.9 % of the labels agree";
    EXPECT_LT(a.bestScoreError, 1e-3) << what;
    EXPECT_LT(a.classScoreError, 1e-3) << what;
}

}  // namespace

using CalibratedCase = std::tuple<SimilarityMeasure, SampleType, int /*bands*/>;

class FoldedCalibration : public ::testing::TestWithParam<CalibratedCase> {};

TEST_P(FoldedCalibration, AgreesWithCalibratingTheCubeFirst) {
    const auto [measure, type, bands] = GetParam();
    const CalibratedScene scene = makeScene(type, 96, 64, bands, 5, 77 + bands + static_cast<unsigned>(type));
    ClassifierSettings settings;
    settings.keepClassScores = true;
    settings.threads = 2;
    const ClassificationResult expected = calibratedFirst(measure, scene, settings);
    settings.inputAffine = scene.affine;
    for (KernelIsa isa : kernels::availableIsas())
        for (bool integer : {true, false}) {
            if (!integer && type != SampleType::UInt8) continue;  // the switch only matters for uint8
            SCOPED_TRACE(kernels::isaName(isa) + (integer ? "" : " float kernel"));
            const SimilarityClassifier classifier(measure, isa, integer);
            ASSERT_TRUE(classifier.takesInputAffine());
            const ClassificationResult folded = classifier.classify(scene.raw, scene.references, settings);
            const Agreement a = compare(folded, expected, scene);
            std::printf(
                "[ folded   ] %s %s %d bands %s%s: %zu px, labels differ %zu (%.3f %%), best score "
                "error %.2e, class scores %.2e\n",
                measureName(measure).c_str(), std::string(sampleTypeName(type)).c_str(), bands,
                kernels::isaName(isa).c_str(),
                integer && type == SampleType::UInt8 && measure != SimilarityMeasure::Sid ? " int16" : "",
                a.pixels, a.labelsDiffer, 100.0 * a.labelsDiffer / a.pixels, a.bestScoreError,
                a.classScoreError);
            expectWithinRequirement(a, measureName(measure));
            // All-zero raw samples are no data, calibrated or not.
            EXPECT_EQ(folded.labels[scene.zeroPixel], 0);
            EXPECT_TRUE(std::isnan(folded.bestScore[scene.zeroPixel]));
            EXPECT_TRUE(std::isnan(folded.bestScore[scene.ignoredPixel]));
        }
}

INSTANTIATE_TEST_SUITE_P(AllMeasuresAndTypes, FoldedCalibration,
                         ::testing::Combine(::testing::Values(SimilarityMeasure::Sam, SimilarityMeasure::Sid,
                                                              SimilarityMeasure::Scm,
                                                              SimilarityMeasure::Euclidean),
                                            ::testing::Values(SampleType::UInt8, SampleType::UInt16,
                                                              SampleType::Int16, SampleType::Float32),
                                            ::testing::Values(20, 164)),
                         [](const auto& info) {
                             return measureName(std::get<0>(info.param)) + "_" +
                                    std::string(sampleTypeName(std::get<1>(info.param))) + "_" +
                                    std::to_string(std::get<2>(info.param)) + "bands";
                         });

TEST(FoldedCalibration, UnitNormEuclideanAgrees) {
    const CalibratedScene scene = makeScene(SampleType::UInt8, 64, 48, 164, 5, 5);
    ClassifierSettings settings;
    settings.keepClassScores = true;
    settings.euclideanUnitNorm = true;
    const ClassificationResult expected = calibratedFirst(SimilarityMeasure::Euclidean, scene, settings);
    settings.inputAffine = scene.affine;
    for (bool integer : {true, false}) {
        const ClassificationResult folded =
            SimilarityClassifier(SimilarityMeasure::Euclidean, kernels::bestIsa(), integer)
                .classify(scene.raw, scene.references, settings);
        expectWithinRequirement(compare(folded, expected, scene), integer ? "int16" : "float");
    }
}

// More classes than one kernel pass holds (8 rows; 4 or 6 SID classes): the calibrated sums come from the
// first pass, SID's later passes reuse its logarithms.
TEST(FoldedCalibration, ManyClassesAgree) {
    for (SimilarityMeasure measure :
         {SimilarityMeasure::Sam, SimilarityMeasure::Scm, SimilarityMeasure::Sid}) {
        const CalibratedScene scene = makeScene(SampleType::UInt8, 128, 96, 40, 12, 9);
        ClassifierSettings settings;
        settings.keepClassScores = true;
        const ClassificationResult expected = calibratedFirst(measure, scene, settings);
        settings.inputAffine = scene.affine;
        const ClassificationResult folded =
            SimilarityClassifier(measure).classify(scene.raw, scene.references, settings);
        const Agreement a = compare(folded, expected, scene);
        std::printf("[ folded   ] %s uint8 12 classes: labels differ %zu of %zu, best score error %.2e\n",
                    measureName(measure).c_str(), a.labelsDiffer, a.pixels, a.bestScoreError);
        expectWithinRequirement(a, measureName(measure));
    }
}

TEST(FoldedCalibration, RejectsAMapOfTheWrongSizeOrNotFinite) {
    const CalibratedScene scene = makeScene(SampleType::UInt8, 8, 8, 20, 2, 3);
    ClassifierSettings settings;
    BandAffine shortMap = scene.affine;
    shortMap.scale.pop_back();
    shortMap.shift.pop_back();
    settings.inputAffine = shortMap;
    for (SimilarityMeasure measure : {SimilarityMeasure::Sam, SimilarityMeasure::Sid}) {
        EXPECT_THROW(SimilarityClassifier(measure).classify(scene.raw, scene.references, settings), Error);
        BandAffine bad = scene.affine;
        bad.shift[4] = std::numeric_limits<double>::infinity();
        settings.inputAffine = bad;
        EXPECT_THROW(SimilarityClassifier(measure).classify(scene.raw, scene.references, settings), Error);
        settings.inputAffine = shortMap;
    }
}

// The pipeline's first stage with every built-in plugin: the calibration is folded (no pass over the frame)
// and labels the frame as the pass would.
TEST(FoldedCalibration, FrameClassifierFoldsIntoEveryBuiltInPlugin) {
    const PluginRegistry registry({SPECTRAMAP_PLUGIN_BUILD_DIR});
    const CalibratedScene scene = makeScene(SampleType::UInt8, 96, 64, 164, 5, 21);
    SpectralLibrary library;
    for (const ClassReference& r : scene.references) {
        ReferenceSpectrum spectrum;
        spectrum.values = r.spectrum;
        library.addSpectrum(r.name, spectrum);
    }
    const Cube reflectance = applyBandAffine(scene.raw, scene.affine);
    for (const char* id :
         {"classifiers.sam", "classifiers.sid", "classifiers.scm", "classifiers.euclidean"}) {
        ClassifyOptions options;
        options.classifierId = id;
        const FrameClassifier classifier(registry, options);
        EXPECT_TRUE(classifier.foldsCalibration()) << id;
        const ClassificationResult folded = classifier.classify(scene.raw, library, nullptr, &scene.affine);
        const ClassificationResult passed = classifier.classify(reflectance, library);
        std::size_t differ = 0, compared = 0;
        for (std::size_t i = 0; i < folded.labels.size(); ++i) {
            if (i == scene.zeroPixel) continue;
            ++compared;
            differ += folded.labels[i] != passed.labels[i];
        }
        EXPECT_LE(differ, compared / 1000) << id;
    }
}
