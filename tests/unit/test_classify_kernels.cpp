// The optimised classifier (every instruction set this CPU runs) against the plain double-precision
// reference.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "referenceclassifier.h"
#include "similarity/similarityclassifier.h"
#include "util/error.h"

using namespace spectramap;
using kernels::KernelIsa;

namespace {

// Spectra as smooth random curves (like real ones) plus noise, so classes are distinguishable but close.
std::vector<double> smoothSpectrum(std::mt19937& rng, int bands, double scale) {
    std::uniform_real_distribution<double> u(0.2, 1.0);
    const double a = u(rng), b = u(rng), c = u(rng), phase = u(rng) * 6;
    std::vector<double> s(bands);
    for (int i = 0; i < bands; ++i) {
        const double t = static_cast<double>(i) / bands;
        s[i] = scale * (0.3 + 0.3 * a * t + 0.2 * b * std::sin(6 * t + phase) + 0.15 * c * t * t);
    }
    return s;
}

double typeScale(SampleType type) {
    switch (type) {
        case SampleType::UInt8:
            return 200;
        case SampleType::UInt16:
            return 3000;
        case SampleType::Int16:
            return 2000;
        case SampleType::Float32:
            return 0.6;
    }
    return 1;
}

struct Scene {
    Cube cube;
    std::vector<ClassReference> references;
};

Scene randomScene(SampleType type, int width, int height, int bands, int classes, unsigned seed) {
    std::mt19937 rng(seed);
    const double scale = typeScale(type);
    Scene scene;
    for (int k = 0; k < classes; ++k) {
        ClassReference ref;
        ref.classId = 3 * k + 2;  // ids need not be consecutive
        ref.name = "class" + std::to_string(k);
        ref.spectrum = smoothSpectrum(rng, bands, scale);
        scene.references.push_back(ref);
    }
    scene.cube = Cube(height, width, bands, type);
    std::uniform_int_distribution<int> pick(0, classes - 1);
    std::uniform_real_distribution<double> gain(0.6, 1.3);
    std::normal_distribution<double> noise(0.0, 0.03 * scale);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const auto& r = scene.references[pick(rng)].spectrum;
            const double g = gain(rng);
            for (int b = 0; b < bands; ++b) scene.cube.setSample(x, y, b, g * r[b] + noise(rng));
        }
    // Signed types get some negative samples (SID clips them, SCM and Euclidean use them).
    if (type == SampleType::Int16 || type == SampleType::Float32)
        for (int x = 0; x < width; ++x) scene.cube.setSample(x, 0, bands / 2, -0.05 * scale);
    // Pixels that must stay unknown: all zero.
    for (int b = 0; b < bands; ++b) scene.cube.setSample(1, 1, b, 0);
    return scene;
}

// Gap between the best and second-best reference score of a pixel: where it is tiny, float rounding may
// legitimately pick the other class.
double referenceMargin(SimilarityMeasure measure, const Cube& cube, const std::vector<ClassReference>& refs,
                       int x, int y, bool unitNorm) {
    const auto spectrum = cube.spectrumAsDouble(x, y);
    std::vector<double> scores;
    for (const auto& r : refs) scores.push_back(referenceScore(measure, spectrum, r.spectrum, unitNorm));
    std::sort(scores.begin(), scores.end());
    return scores.size() > 1 ? scores[1] - scores[0] : std::numeric_limits<double>::infinity();
}

double scoreTolerance(SimilarityMeasure measure, double referenceScoreValue, SampleType type) {
    switch (measure) {
        case SimilarityMeasure::Sam:
        case SimilarityMeasure::Scm:
            return 2e-4;  // radians; acos amplifies float error near 0
        case SimilarityMeasure::Sid:
            return 2e-4 + 1e-4 * referenceScoreValue;
        case SimilarityMeasure::Euclidean:
            return 1e-3 * typeScale(type) + 1e-4 * referenceScoreValue;
    }
    return 0;
}

}  // namespace

using KernelCase = std::tuple<SimilarityMeasure, SampleType, int /*classes*/, int /*bands*/>;

class KernelMatchesReference : public ::testing::TestWithParam<KernelCase> {};

TEST_P(KernelMatchesReference, LabelsAndScoresAgreeOnEveryInstructionSet) {
    const auto [measure, type, classes, bands] = GetParam();
    const Scene scene = randomScene(type, 37, 23, bands, classes, 1234 + classes * 7 + bands);
    ClassifierSettings settings;
    settings.keepClassScores = true;
    settings.threads = 2;
    const ClassificationResult expected = classifyReference(measure, scene.cube, scene.references, settings);
    for (KernelIsa isa : kernels::availableIsas()) {
        SCOPED_TRACE("isa " + kernels::isaName(isa));
        const ClassificationResult actual =
            SimilarityClassifier(measure, isa).classify(scene.cube, scene.references, settings);
        ASSERT_EQ(actual.labels.size(), expected.labels.size());
        EXPECT_EQ(actual.classIds, expected.classIds);
        int nearTies = 0;
        for (int y = 0; y < scene.cube.height(); ++y)
            for (int x = 0; x < scene.cube.width(); ++x) {
                const std::size_t i = static_cast<std::size_t>(y) * scene.cube.width() + x;
                if (actual.labels[i] != expected.labels[i]) {
                    const double margin = referenceMargin(measure, scene.cube, scene.references, x, y, false);
                    EXPECT_LT(margin, scoreTolerance(measure, expected.bestScore[i], type))
                        << "pixel " << x << "," << y << " label " << actual.labels[i] << " vs "
                        << expected.labels[i];
                    ++nearTies;
                }
                if (std::isnan(expected.bestScore[i])) {
                    EXPECT_TRUE(std::isnan(actual.bestScore[i])) << x << "," << y;
                    continue;
                }
                EXPECT_NEAR(actual.bestScore[i], expected.bestScore[i],
                            scoreTolerance(measure, expected.bestScore[i], type))
                    << x << "," << y;
                for (std::size_t k = 0; k < actual.classIds.size(); ++k) {
                    const std::size_t plane = k * actual.labels.size() + i;
                    EXPECT_NEAR(actual.classScores[plane], expected.classScores[plane],
                                scoreTolerance(measure, expected.classScores[plane], type));
                }
            }
        EXPECT_LE(nearTies, 2);
        EXPECT_EQ(actual.labels[1 * scene.cube.width() + 1], 0) << "an all-zero pixel is unknown";
        EXPECT_TRUE(std::isnan(actual.bestScore[1 * scene.cube.width() + 1]));
    }
}

INSTANTIATE_TEST_SUITE_P(AllMeasuresTypesAndSizes, KernelMatchesReference,
                         ::testing::Combine(::testing::Values(SimilarityMeasure::Sam, SimilarityMeasure::Sid,
                                                              SimilarityMeasure::Scm,
                                                              SimilarityMeasure::Euclidean),
                                            ::testing::Values(SampleType::UInt8, SampleType::UInt16,
                                                              SampleType::Int16, SampleType::Float32),
                                            ::testing::Values(1, 2, 5, 16), ::testing::Values(7, 20, 164)),
                         [](const auto& info) {
                             return measureName(std::get<0>(info.param)) + "_" +
                                    std::string(sampleTypeName(std::get<1>(info.param))) + "_" +
                                    std::to_string(std::get<2>(info.param)) + "classes_" +
                                    std::to_string(std::get<3>(info.param)) + "bands";
                         });

TEST(Classifier, EuclideanUnitNormMatchesReference) {
    const Scene scene = randomScene(SampleType::UInt8, 20, 10, 30, 4, 99);
    ClassifierSettings settings;
    settings.euclideanUnitNorm = true;
    const auto expected =
        classifyReference(SimilarityMeasure::Euclidean, scene.cube, scene.references, settings);
    const auto actual =
        SimilarityClassifier(SimilarityMeasure::Euclidean).classify(scene.cube, scene.references, settings);
    EXPECT_EQ(actual.labels, expected.labels);
    for (std::size_t i = 0; i < actual.bestScore.size(); ++i) {
        if (!std::isnan(expected.bestScore[i])) {
            EXPECT_NEAR(actual.bestScore[i], expected.bestScore[i], 1e-4);
        }
    }
}

TEST(Classifier, ThresholdRejectsToUnknownAndPerClassOverridesApply) {
    Cube cube(1, 3, 3, SampleType::Float32);
    // Pixel 0 equals class A; pixel 1 is 0.2 rad from A; pixel 2 is 0.2 rad from B.
    const double t = 0.2;
    const std::vector<std::vector<double>> px{
        {1, 0, 0}, {std::cos(t), std::sin(t), 0}, {0, std::cos(t), std::sin(t)}};
    for (int x = 0; x < 3; ++x)
        for (int b = 0; b < 3; ++b) cube.setSample(x, 0, b, px[x][b]);
    std::vector<ClassReference> refs{{1, "A", {1, 0, 0}, {}}, {2, "B", {0, 1, 0}, {}}};
    ClassifierSettings settings;
    settings.threshold = 0.1;
    auto result = SimilarityClassifier(SimilarityMeasure::Sam).classify(cube, refs, settings);
    EXPECT_EQ(result.labels, (std::vector<std::uint16_t>{1, 0, 0}));
    EXPECT_NEAR(result.bestScore[1], t, 1e-6);
    refs[1].threshold = 0.3;  // B is allowed to be further away
    result = SimilarityClassifier(SimilarityMeasure::Sam).classify(cube, refs, settings);
    EXPECT_EQ(result.labels, (std::vector<std::uint16_t>{1, 0, 2}));
}

TEST(Classifier, TiesGoToTheLowerClassId) {
    Cube cube(1, 1, 2, SampleType::UInt8);
    cube.setSample(0, 0, 0, 10);
    cube.setSample(0, 0, 1, 10);
    // Both references are 45 degrees away, listed with the higher id first.
    const std::vector<ClassReference> refs{{9, "high", {0, 5}, {}}, {4, "low", {5, 0}, {}}};
    for (auto measure : {SimilarityMeasure::Sam, SimilarityMeasure::Euclidean, SimilarityMeasure::Sid}) {
        const auto result = SimilarityClassifier(measure).classify(cube, refs, {});
        EXPECT_EQ(result.labels[0], 4) << measureName(measure);
    }
}

TEST(Classifier, NanAndIgnoreValuePixelsAreUnknownNeverNan) {
    Cube cube(1, 3, 4, SampleType::Float32);
    for (int x = 0; x < 3; ++x)
        for (int b = 0; b < 4; ++b) cube.setSample(x, 0, b, 0.5 + 0.1 * b);
    cube.setSample(0, 0, 2, std::numeric_limits<double>::quiet_NaN());
    cube.setSample(1, 0, 1, -9999);
    cube.metadata().dataIgnoreValue = -9999;
    const std::vector<ClassReference> refs{{1, "a", {0.5, 0.6, 0.7, 0.8}, {}}};
    for (auto measure : {SimilarityMeasure::Sam, SimilarityMeasure::Sid, SimilarityMeasure::Scm,
                         SimilarityMeasure::Euclidean}) {
        const auto result = SimilarityClassifier(measure).classify(cube, refs, {});
        EXPECT_EQ(result.labels, (std::vector<std::uint16_t>{0, 0, 1})) << measureName(measure);
        EXPECT_TRUE(std::isnan(result.bestScore[0]));
        EXPECT_NEAR(result.bestScore[2], 0.0, 1e-3) << measureName(measure);
    }
}

TEST(Classifier, BadReferencesAreClearErrors) {
    Cube cube(2, 2, 3, SampleType::UInt8);
    SimilarityClassifier sam(SimilarityMeasure::Sam);
    EXPECT_THROW(sam.classify(cube, {}, {}), Error);
    EXPECT_THROW(sam.classify(cube, {{1, "short", {1, 2}, {}}}, {}), Error);
    EXPECT_THROW(sam.classify(cube, {{1, "zero", {0, 0, 0}, {}}}, {}), Error);
    EXPECT_THROW(sam.classify(cube, {{1, "a", {1, 2, 3}, {}}, {1, "b", {3, 2, 1}, {}}}, {}), Error);
    EXPECT_THROW(
        SimilarityClassifier(SimilarityMeasure::Scm).classify(cube, {{1, "flat", {2, 2, 2}, {}}}, {}), Error);
    try {
        sam.classify(cube, {{1, "short", {1, 2}, {}}}, {});
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("\"short\""), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("3 bands"), std::string::npos) << e.what();
    }
}
