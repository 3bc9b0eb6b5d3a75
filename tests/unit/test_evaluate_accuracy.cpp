// Accuracy assessment: a hand-computed confusion matrix, the edge cases, class-name matching, and the
// reference figures of ../shared/data/README.md reproduced on Salinas-A and Samson.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "cube/cubereader.h"
#include "cube/labelraster.h"
#include "evaluate/classmatching.h"
#include "evaluate/confusionmatrix.h"
#include "evaluate/referenceevaluation.h"
#include "plugin/pluginregistry.h"
#include "testdata.h"
#include "util/error.h"

using namespace spectramap;
using namespace spectramap::test;

namespace {

// Label images from (truth, predicted, pixel count) triples.
struct Pairs {
    std::vector<std::uint16_t> truth, predicted;
    Pairs(std::initializer_list<std::tuple<int, int, int>> cells) {
        for (const auto& [t, p, n] : cells)
            for (int i = 0; i < n; ++i) {
                truth.push_back(static_cast<std::uint16_t>(t));
                predicted.push_back(static_cast<std::uint16_t>(p));
            }
    }
};

}  // namespace

// truth \ predicted   1  2  3  unknown | row total
//   1                 4  1  0  1       | 6
//   2                 0  3  1  0       | 4
//   3                 1  0  2  1       | 4
//   column total      5  4  3  (2)     | N = 14
// plus 5 unlabelled pixels (truth 0) and 3 with the ignored truth value 9, which must not count.
//
// OA = (4 + 3 + 2) / 14 = 9/14 = 0.642857
// p_e = (6*5 + 4*4 + 4*3) / 14^2 = 58/196; kappa = (126/196 - 58/196) / (138/196) = 68/138 = 0.492754
// PA (recall)   : 4/6 = 0.666667, 3/4 = 0.75, 2/4 = 0.5
// UA (precision): 4/5 = 0.8,      3/4 = 0.75, 2/3 = 0.666667
// F1 = 2 TP / (row + column): 8/11 = 0.727273, 6/8 = 0.75, 4/7 = 0.571429
// IoU = TP / (row + column - TP): 4/7 = 0.571429, 3/5 = 0.6, 2/5 = 0.4; mean IoU = (4/7 + 1) / 3 = 11/21
// unknown: 2 pixels, 2/14 of the evaluated ones.
TEST(ConfusionMatrixHand, MatchesTheHandComputedFigures) {
    const Pairs d{{1, 1, 4}, {1, 2, 1}, {1, 0, 1}, {2, 2, 3}, {2, 3, 1}, {3, 1, 1},
                  {3, 3, 2}, {3, 0, 1}, {0, 1, 2}, {0, 0, 3}, {9, 2, 2}, {9, 0, 1}};
    const ConfusionMatrix m(d.predicted, d.truth, {{1, "a"}, {2, "b"}, {3, "c"}}, 9);
    ASSERT_EQ(m.classes().size(), 3u);
    EXPECT_EQ(m.columns(), 4u);
    EXPECT_EQ(m.total(), 14u);
    EXPECT_EQ(m.correct(), 9u);
    EXPECT_EQ(m.count(0, 1), 1u);
    EXPECT_EQ(m.count(2, 0), 1u);
    EXPECT_EQ(m.unknownCount(0), 1u);
    EXPECT_EQ(m.unknownCount(2), 1u);
    EXPECT_EQ(m.unknown(), 2u);
    EXPECT_DOUBLE_EQ(m.unknownFraction(), 2.0 / 14);
    EXPECT_DOUBLE_EQ(m.overallAccuracy(), 9.0 / 14);
    EXPECT_DOUBLE_EQ(m.kappa(), 68.0 / 138);
    const auto c = m.perClass();
    EXPECT_EQ(c[0].name, "a");
    EXPECT_EQ(c[0].truthPixels, 6u);
    EXPECT_EQ(c[0].predictedPixels, 5u);
    EXPECT_DOUBLE_EQ(c[0].producersAccuracy, 4.0 / 6);
    EXPECT_DOUBLE_EQ(c[1].producersAccuracy, 3.0 / 4);
    EXPECT_DOUBLE_EQ(c[2].producersAccuracy, 2.0 / 4);
    EXPECT_DOUBLE_EQ(c[0].usersAccuracy, 4.0 / 5);
    EXPECT_DOUBLE_EQ(c[1].usersAccuracy, 3.0 / 4);
    EXPECT_DOUBLE_EQ(c[2].usersAccuracy, 2.0 / 3);
    EXPECT_DOUBLE_EQ(c[0].f1, 8.0 / 11);
    EXPECT_DOUBLE_EQ(c[1].f1, 6.0 / 8);
    EXPECT_DOUBLE_EQ(c[2].f1, 4.0 / 7);
    EXPECT_DOUBLE_EQ(c[0].iou, 4.0 / 7);
    EXPECT_DOUBLE_EQ(c[1].iou, 3.0 / 5);
    EXPECT_DOUBLE_EQ(c[2].iou, 2.0 / 5);
    EXPECT_DOUBLE_EQ(m.meanIou(), 11.0 / 21);
}

// truth {1,1,2,2}, all predicted 1: class 2 never predicted, so its UA is 0/0 = NaN; PA, F1 and IoU are 0.
TEST(ConfusionMatrixEdges, ClassNeverPredictedHasUndefinedUsersAccuracy) {
    const Pairs d{{1, 1, 2}, {2, 1, 2}};
    const ConfusionMatrix m(d.predicted, d.truth);
    const auto c = m.perClass();
    ASSERT_EQ(c.size(), 2u);
    EXPECT_EQ(c[1].name, "class 2");
    EXPECT_TRUE(std::isnan(c[1].usersAccuracy));
    EXPECT_DOUBLE_EQ(c[1].producersAccuracy, 0.0);
    EXPECT_DOUBLE_EQ(c[1].f1, 0.0);
    EXPECT_DOUBLE_EQ(c[1].iou, 0.0);
    EXPECT_DOUBLE_EQ(c[0].usersAccuracy, 0.5);
    EXPECT_DOUBLE_EQ(c[0].producersAccuracy, 1.0);
    EXPECT_DOUBLE_EQ(m.overallAccuracy(), 0.5);
    EXPECT_DOUBLE_EQ(m.kappa(), 0.0);  // p_e = (2*4 + 2*0) / 16 = 0.5 = p_o
}

// Everything left unknown: no pixel is dropped, all are errors. p_e = 0 (no predicted column), kappa = 0.
TEST(ConfusionMatrixEdges, AllUnknownCountsAsErrors) {
    const Pairs d{{1, 0, 1}, {2, 0, 2}, {0, 0, 4}};
    const ConfusionMatrix m(d.predicted, d.truth);
    EXPECT_EQ(m.total(), 3u);
    EXPECT_EQ(m.unknown(), 3u);
    EXPECT_DOUBLE_EQ(m.unknownFraction(), 1.0);
    EXPECT_DOUBLE_EQ(m.overallAccuracy(), 0.0);
    EXPECT_DOUBLE_EQ(m.kappa(), 0.0);
    for (const auto& c : m.perClass()) {
        EXPECT_DOUBLE_EQ(c.producersAccuracy, 0.0);
        EXPECT_TRUE(std::isnan(c.usersAccuracy));
        EXPECT_DOUBLE_EQ(c.iou, 0.0);
    }
    EXPECT_DOUBLE_EQ(m.meanIou(), 0.0);
}

// A predicted class the truth does not have gets a row of zeros: PA undefined, UA and IoU 0.
TEST(ConfusionMatrixEdges, PredictedClassAbsentFromTruth) {
    const Pairs d{{1, 1, 1}, {1, 5, 1}};
    const ConfusionMatrix m(d.predicted, d.truth);
    ASSERT_EQ(m.classes().size(), 2u);
    const ClassAccuracy c5 = m.classAccuracy(1);
    EXPECT_EQ(c5.value, 5);
    EXPECT_TRUE(std::isnan(c5.producersAccuracy));
    EXPECT_DOUBLE_EQ(c5.usersAccuracy, 0.0);
    EXPECT_DOUBLE_EQ(c5.iou, 0.0);
    EXPECT_DOUBLE_EQ(m.meanIou(), 0.25);  // (1/2 + 0) / 2
}

TEST(ConfusionMatrixEdges, SizeMismatchThrows) {
    EXPECT_THROW(ConfusionMatrix({1, 2}, {1, 2, 3}), Error);
}

TEST(EvaluateClassMatching, MatchesNamesCaseInsensitiveAndTrimmed) {
    const std::vector<LabelCategory> truth{{0, "Unclassified", {}}, {3, "Water", {}}, {7, " rock ", {}}};
    const ClassMatching m = matchClasses({{1, "ROCK"}, {2, "water"}}, truth);
    EXPECT_EQ(m.matchedBy, MatchedBy::Name);
    EXPECT_EQ(m.truthValueOf.at(1), 7);
    EXPECT_EQ(m.truthValueOf.at(2), 3);
    ASSERT_EQ(m.classes.size(), 2u);
    EXPECT_EQ(toTruthNumbering({0, 1, 2, 2}, m), (std::vector<std::uint16_t>{0, 7, 3, 3}));
    EXPECT_THROW(toTruthNumbering({4}, m), Error);
}

TEST(EvaluateClassMatching, ReportsTruthClassesWithoutAClassifierClass) {
    const ClassMatching m = matchClasses({{1, "Rock"}}, {{1, "Tree", {}}, {2, "Rock", {}}});
    ASSERT_EQ(m.unmatchedTruth.size(), 1u);
    EXPECT_EQ(m.unmatchedTruth[0], "Tree");
}

TEST(EvaluateClassMatching, RefusesToGuessIdsWhenOnlyTheClassifierHasNames) {
    // The case: a library clicked in another order than the truth's ids, the truth without names.
    LabelRaster truth;
    truth.width = 3;
    truth.height = 1;
    truth.labels = {1, 2, 2};
    SpectralLibrary library;
    for (const char* name : {"grass", "crop"}) {
        SpectralClass c;
        c.name = name;
        library.addClass(c);
    }
    try {
        matchClasses(library, truth);
        FAIL() << "expected TruthNamesMissing";
    } catch (const TruthNamesMissing& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("no class names"), std::string::npos) << message;
        EXPECT_NE(message.find("Classifier classes: \"grass\", \"crop\""), std::string::npos) << message;
        EXPECT_NE(message.find("truth classes: \"class 1\", \"class 2\""), std::string::npos) << message;
    }
    // Names on the truth only are no better.
    EXPECT_THROW(matchClasses({{1, ""}, {2, ""}}, {{1, "Rock", {}}}), Error);
}

TEST(EvaluateClassMatching, TakesIdsOnlyWhenNeitherSideHasNamesAndSaysSo) {
    const ClassMatching m = matchClasses({{1, ""}, {2, ""}}, {});
    EXPECT_EQ(m.matchedBy, MatchedBy::Id);
    EXPECT_EQ(m.truthValueOf.at(2), 2);
    EXPECT_EQ(toTruthNumbering({2, 9}, m), (std::vector<std::uint16_t>{2, 9}));
    EXPECT_NE(matchedByText(m.matchedBy).find("by id"), std::string::npos);
}

TEST(EvaluateClassMatching, MatchesByHandWithTheTruthsNumbering) {
    LabelRaster truth;
    truth.width = 4;
    truth.height = 1;
    truth.labels = {1, 2, 3, 0};
    const std::vector<EvaluationClass> library{{1, "grass"}, {2, "crop"}};
    // Truth 1 is crop, 2 is grass, 3 is in no library class.
    const ClassMatching m = matchClassesByHand(library, truth, {{1, 2}, {2, 1}, {3, 0}});
    EXPECT_EQ(m.matchedBy, MatchedBy::Hand);
    EXPECT_EQ(toTruthNumbering({1, 2, 0}, m), (std::vector<std::uint16_t>{2, 1, 0}));
    ASSERT_EQ(m.classes.size(), 3u);
    EXPECT_EQ(m.classes[0].name, "class 1");  // the truth's rows, never the library's names
    EXPECT_EQ(m.unmatchedTruth, (std::vector<std::string>{"class 3"}));
    // One class for two truth values, a library class left out, or a value the truth lacks: refused.
    EXPECT_THROW(matchClassesByHand(library, truth, {{1, 1}, {2, 1}}), Error);
    EXPECT_THROW(matchClassesByHand(library, truth, {{1, 1}}), Error);
    EXPECT_THROW(matchClassesByHand(library, truth, {{1, 1}, {2, 2}, {7, 0}}), Error);
    EXPECT_THROW(matchClassesByHand(library, truth, {{1, 1}, {2, 5}}), Error);
}

TEST(EvaluateClassMatching, ReferencesFromTheTruthKeepItsNamesWherePartlyNamed) {
    LabelRaster truth;
    truth.width = 3;
    truth.height = 1;
    truth.labels = {1, 2, 5};
    truth.categories = {{1, "Water", {}}, {2, "Soil", {}}};
    const ClassMatching m = matchTruthItself(truth);
    EXPECT_EQ(m.matchedBy, MatchedBy::TruthItself);
    ASSERT_EQ(m.classes.size(), 3u);
    EXPECT_EQ(m.classes[0].name, "Water");
    EXPECT_EQ(m.classes[2].name, "class 5");
    EXPECT_EQ(toTruthNumbering({5, 1}, m), (std::vector<std::uint16_t>{5, 1}));
}

TEST(EvaluateClassMatching, UnmatchedNamesListBothSides) {
    try {
        matchClasses({{1, "Rock"}, {2, "Grass"}}, {{1, "Rock", {}}, {2, "Tree", {}}});
        FAIL() << "expected an Error";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("\"Grass\" not among the truth classes"), std::string::npos) << message;
        EXPECT_NE(message.find("Classifier classes: \"Rock\", \"Grass\""), std::string::npos) << message;
        EXPECT_NE(message.find("truth classes: \"Rock\", \"Tree\""), std::string::npos) << message;
    }
}

TEST(EvaluateSpread, QuartilesInterpolateLikeNumpy) {
    const Spread s = spreadOf({4, 1, 3, 2, 5});
    EXPECT_DOUBLE_EQ(s.min, 1);
    EXPECT_DOUBLE_EQ(s.q1, 2);
    EXPECT_DOUBLE_EQ(s.median, 3);
    EXPECT_DOUBLE_EQ(s.q3, 4);
    EXPECT_DOUBLE_EQ(s.max, 5);
    EXPECT_DOUBLE_EQ(spreadOf({1, 2, 3, 4}).median, 2.5);
}

namespace {

struct SceneCase {
    std::string cube, truth;
    std::string measure;                    // the classifier plugin's short name: "sam" for classifiers.sam
    double overall, kappa;                  // class-mean references
    double onePixelOverall, onePixelKappa;  // median of 25 one-pixel draws
};

const SceneCase kSalinasSam{
    "salinas_a/salinas_a.hdr", "salinas_a/salinas_a_gt.hdr", "sam", 0.769, 0.716, 0.763, 0.706};

// The classifiers as every command gets them: from their plugins in the build tree.
const PluginRegistry& registry() {
    static const PluginRegistry instance({SPECTRAMAP_PLUGIN_BUILD_DIR});
    return instance;
}
std::unique_ptr<SpectralClassifier> classifierNamed(const std::string& shortName) {
    return registry().createClassifier("classifiers." + shortName);
}

std::string caseName(const ::testing::TestParamInfo<SceneCase>& info) {
    return info.param.cube.substr(0, info.param.cube.find('/')) + "_" + info.param.measure;
}

}  // namespace

class ClassMeanReferences : public ::testing::TestWithParam<SceneCase> {};

// README reference figures (numpy, double precision); SCM is ours (acos of Pearson r), measured here.
TEST_P(ClassMeanReferences, ReproducesTheReferenceFigures) {
    const SceneCase c = GetParam();
    SPECTRAMAP_REQUIRE_SHARED_FILE(c.cube);
    const Cube cube = readCube(sharedDataDir() / c.cube);
    const LabelRaster truth = readLabelRaster(sharedDataDir() / c.truth);
    ReferenceEvaluationSettings settings;
    const ConfusionMatrix m = evaluateClassMeans(*classifierNamed(c.measure), cube, truth, settings);
    EXPECT_NEAR(m.overallAccuracy(), c.overall, 0.002) << c.measure << " on " << c.cube;
    EXPECT_NEAR(m.kappa(), c.kappa, 0.003) << c.measure << " on " << c.cube;
    EXPECT_EQ(m.unknown(), 0u);  // no threshold: nothing rejected
}

INSTANTIATE_TEST_SUITE_P(
    AccuracySalinasSamson, ClassMeanReferences,
    ::testing::Values(
        kSalinasSam,
        SceneCase{"salinas_a/salinas_a.hdr", "salinas_a/salinas_a_gt.hdr", "sid", 0.765, 0.712, 0.763, 0.708},
        SceneCase{"salinas_a/salinas_a.hdr", "salinas_a/salinas_a_gt.hdr", "euclidean", 0.777, 0.730, 0.824,
                  0.785},
        SceneCase{"salinas_a/salinas_a.hdr", "salinas_a/salinas_a_gt.hdr", "scm", 0.729, 0.670, NAN, NAN},
        SceneCase{"samson/samson.hdr", "samson/samson_gt.hdr", "sam", 0.999, 0.999, 0.998, 0.996},
        SceneCase{"samson/samson.hdr", "samson/samson_gt.hdr", "sid", 0.995, 0.992, 0.981, 0.971},
        SceneCase{"samson/samson.hdr", "samson/samson_gt.hdr", "euclidean", 0.946, 0.918, 0.829, 0.744},
        SceneCase{"samson/samson.hdr", "samson/samson_gt.hdr", "scm", 1.000, 1.000, NAN, NAN}),
    caseName);

// The EnMAP Potsdam tiles as shipped: float32 GeoTIFFs whose six water-vapour bands are no data in every
// pixel (left out by the band mask, so the README's 218 bands), float32 labels without names. SCM has no
// README figure: ours (acos of Pearson r), measured here.
SceneCase enmapCase(const std::string& tile, const std::string& measure, double overall, double kappa) {
    return {"enmap_potsdam/images/enmap_potsdam_tile_" + tile + ".tif",
            "enmap_potsdam/labels/enmap_potsdam_tile_" + tile + ".tif",
            measure,
            overall,
            kappa,
            NAN,
            NAN};
}
std::string enmapCaseName(const ::testing::TestParamInfo<SceneCase>& info) {
    const std::string& cube = info.param.cube;
    const auto tile = cube.find("tile_");
    return cube.substr(tile, cube.rfind('.') - tile) + "_" + info.param.measure;
}

INSTANTIATE_TEST_SUITE_P(
    AccuracyEnmapPotsdam, ClassMeanReferences,
    ::testing::Values(
        enmapCase("160_128", "sam", 0.869, 0.263), enmapCase("160_128", "sid", 0.869, 0.232),
        enmapCase("160_128", "euclidean", 0.862, 0.251), enmapCase("160_128", "scm", 0.877, 0.277),
        enmapCase("160_160", "sam", 0.819, 0.519), enmapCase("160_160", "sid", 0.819, 0.519),
        enmapCase("160_160", "euclidean", 0.831, 0.554), enmapCase("160_160", "scm", 0.825, 0.537),
        enmapCase("160_64", "sam", 0.513, 0.215), enmapCase("160_64", "sid", 0.520, 0.226),
        enmapCase("160_64", "euclidean", 0.567, 0.302), enmapCase("160_64", "scm", 0.533, 0.256)),
    enmapCaseName);

class OnePixelReferences : public ::testing::TestWithParam<SceneCase> {};

// The README's one-pixel medians come from numpy's random draws; ours are std::mt19937 (seed 1) draws of
// other pixels, so the medians of 25 draws agree only statistically: asserted within 0.03 OA / 0.04 kappa.
TEST_P(OnePixelReferences, MedianOfTwentyFiveDrawsIsNearTheReference) {
    const SceneCase c = GetParam();
    SPECTRAMAP_REQUIRE_SHARED_FILE(c.cube);
    if (std::isnan(c.onePixelOverall)) GTEST_SKIP() << "no reference figure for " << c.measure;
    const Cube cube = readCube(sharedDataDir() / c.cube);
    const LabelRaster truth = readLabelRaster(sharedDataDir() / c.truth);
    ReferenceEvaluationSettings settings;
    settings.draws = 25;
    settings.seed = 1;
    const auto classifier = classifierNamed(c.measure);
    const OnePixelEvaluation e = evaluateOnePixel(*classifier, cube, truth, settings);
    ASSERT_EQ(e.draws.size(), 25u);
    std::printf("%s on %s: one-pixel median OA %.4f kappa %.4f (min %.4f, max %.4f)\n", c.measure.c_str(),
                c.cube.c_str(), e.overallAccuracy.median, e.kappa.median, e.overallAccuracy.min,
                e.overallAccuracy.max);
    EXPECT_NEAR(e.overallAccuracy.median, c.onePixelOverall, 0.03);
    EXPECT_NEAR(e.kappa.median, c.onePixelKappa, 0.04);
    EXPECT_LE(e.overallAccuracy.min, e.overallAccuracy.median);
    EXPECT_LE(e.overallAccuracy.median, e.overallAccuracy.max);
    // Seeded: the same seed draws the same pixels.
    settings.draws = 2;
    EXPECT_DOUBLE_EQ(evaluateOnePixel(*classifier, cube, truth, settings).draws[1].overallAccuracy(),
                     e.draws[1].overallAccuracy());
}

INSTANTIATE_TEST_SUITE_P(
    AccuracySalinasSamson, OnePixelReferences,
    ::testing::Values(
        kSalinasSam,
        SceneCase{"salinas_a/salinas_a.hdr", "salinas_a/salinas_a_gt.hdr", "sid", 0.765, 0.712, 0.763, 0.708},
        SceneCase{"salinas_a/salinas_a.hdr", "salinas_a/salinas_a_gt.hdr", "euclidean", 0.777, 0.730, 0.824,
                  0.785},
        SceneCase{"samson/samson.hdr", "samson/samson_gt.hdr", "sam", 0.999, 0.999, 0.998, 0.996},
        SceneCase{"samson/samson.hdr", "samson/samson_gt.hdr", "sid", 0.995, 0.992, 0.981, 0.971},
        SceneCase{"samson/samson.hdr", "samson/samson_gt.hdr", "euclidean", 0.946, 0.918, 0.829, 0.744}),
    caseName);

// The sweep thresholds one unthresholded classification afterwards; that must agree with classifying at each
// threshold, and the unknown fraction can only fall as the threshold grows.
TEST(AccuracySweep, PostHocThresholdMatchesClassifyingAtThatThreshold) {
    SPECTRAMAP_REQUIRE_SHARED_FILE("salinas_a/salinas_a.hdr");
    const Cube cube = readCube(sharedDataDir() / "salinas_a/salinas_a.hdr");
    const LabelRaster truth = readLabelRaster(sharedDataDir() / "salinas_a/salinas_a_gt.hdr");
    ReferenceEvaluationSettings settings;
    const auto sam = classifierNamed("sam");
    const ClassificationResult all = classifyWithClassMeans(*sam, cube, truth, settings);
    double previousUnknown = 2;
    for (double degrees : {1.0, 3.0, 5.0, 8.0}) {
        settings.threshold = degrees * M_PI / 180;
        const ConfusionMatrix direct = evaluateClassMeans(*sam, cube, truth, settings);
        const ConfusionMatrix swept(labelsAtThreshold(all, settings.threshold), truth.labels, {});
        EXPECT_EQ(swept.correct(), direct.correct()) << degrees << " deg";
        EXPECT_EQ(swept.unknown(), direct.unknown()) << degrees << " deg";
        EXPECT_LE(swept.unknownFraction(), previousUnknown);
        previousUnknown = swept.unknownFraction();
    }
}
