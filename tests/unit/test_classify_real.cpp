// Class-mean references on the real labelled scenes reproduce the reference accuracies of
// ../shared/data/README.md (numpy, double precision) to within 0.002 overall accuracy.
#include <gtest/gtest.h>

#include "classify/libraryreferences.h"
#include "cube/cubereader.h"
#include "cube/labelraster.h"
#include "similarity/classifierfactory.h"
#include "spectral/labelmeans.h"
#include "testdata.h"

using namespace spectramap;
using namespace spectramap::test;

namespace {

struct Accuracy {
    double overall = 0;
    double kappa = 0;
};

// Labelled pixels only; a pixel left unknown counts as an error.
Accuracy accuracy(const std::vector<std::uint16_t>& predicted, const LabelRaster& truth) {
    std::map<std::pair<int, int>, int> confusion;
    std::map<int, int> truthCount, predictedCount;
    int total = 0, correct = 0;
    for (std::size_t i = 0; i < predicted.size(); ++i) {
        const int t = truth.labels[i];
        if (t == 0) continue;
        const int p = predicted[i];
        ++total;
        correct += p == t;
        ++truthCount[t];
        ++predictedCount[p];
    }
    Accuracy a;
    a.overall = static_cast<double>(correct) / total;
    double expected = 0;
    for (const auto& [label, count] : truthCount)
        expected += static_cast<double>(count) * predictedCount[label] / (static_cast<double>(total) * total);
    a.kappa = (a.overall - expected) / (1 - expected);
    return a;
}

struct SceneCase {
    std::string cube, truth;
    SimilarityMeasure measure;
    double overall, kappa;  // README reference figures, class-mean references
};

}  // namespace

class ClassMeanAccuracy : public ::testing::TestWithParam<SceneCase> {};

TEST_P(ClassMeanAccuracy, ReproducesTheReferenceFigures) {
    const SceneCase c = GetParam();
    SPECTRAMAP_REQUIRE_SHARED_FILE(c.cube);
    const Cube cube = readCube(sharedDataDir() / c.cube);
    const LabelRaster truth = readLabelRaster(sharedDataDir() / c.truth);
    const SpectralLibrary library = libraryFromLabels(cube, truth);
    const auto references = referencesForCube(library, cube);
    const auto result = makeClassifier(c.measure)->classify(cube, references, {});
    const Accuracy a = accuracy(result.labels, truth);
    EXPECT_NEAR(a.overall, c.overall, 0.002) << measureName(c.measure) << " on " << c.cube;
    EXPECT_NEAR(a.kappa, c.kappa, 0.003) << measureName(c.measure) << " on " << c.cube;
}

INSTANTIATE_TEST_SUITE_P(
    SalinasAndSamson, ClassMeanAccuracy,
    ::testing::Values(
        SceneCase{"salinas_a/salinas_a.hdr", "salinas_a/salinas_a_gt.hdr", SimilarityMeasure::Sam, 0.769,
                  0.716},
        SceneCase{"salinas_a/salinas_a.hdr", "salinas_a/salinas_a_gt.hdr", SimilarityMeasure::Sid, 0.765,
                  0.712},
        SceneCase{"salinas_a/salinas_a.hdr", "salinas_a/salinas_a_gt.hdr", SimilarityMeasure::Euclidean,
                  0.777, 0.730},
        SceneCase{"samson/samson.hdr", "samson/samson_gt.hdr", SimilarityMeasure::Sam, 0.999, 0.999},
        SceneCase{"samson/samson.hdr", "samson/samson_gt.hdr", SimilarityMeasure::Sid, 0.995, 0.992},
        SceneCase{"samson/samson.hdr", "samson/samson_gt.hdr", SimilarityMeasure::Euclidean, 0.946, 0.918}),
    [](const auto& info) {
        return (info.param.cube.rfind("salinas", 0) == 0 ? std::string("salinas_") : std::string("samson_")) +
               measureName(info.param.measure);
    });
