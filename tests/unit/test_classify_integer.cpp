// The integer kernel for uint8 cubes (u8 x int16 dot products, similarity/kernels/intdotkernel_impl.inc)
// against the float kernel and the double-precision reference, on the real scenes quantised to 8 bits and on
// the generated frames. Its labels may differ from the reference only where two classes tie within the
// quantisation error: each reference row k is replaced by q_k / s_k, round(r_k s_k) / s_k, which moves SAM's
// and SCM's angle to any pixel by at most the angle between r_k and q_k, and Euclidean's distance by at most
// |r_k - q_k / s_k| (triangle inequalities). The test checks every differing pixel against that bound and
// bounds how often labels differ.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "classify/libraryreferences.h"
#include "cube/cubereader.h"
#include "cube/labelraster.h"
#include "demo/demoflight.h"
#include "demo/texturedscene.h"
#include "referenceclassifier.h"
#include "similarity/similarityclassifier.h"
#include "spectral/labelmeans.h"
#include "testdata.h"

using namespace spectramap;
using namespace spectramap::test;
using kernels::KernelIsa;

namespace {

// A copy of `cube` as uint8: v * 255 / max, rounded, negatives to 0 (how an 8-bit camera would see it).
Cube quantisedToBytes(const Cube& cube) {
    double largest = 0;
    for (int y = 0; y < cube.height(); ++y)
        for (int x = 0; x < cube.width(); ++x)
            for (double v : cube.spectrumAsDouble(x, y))
                if (std::isfinite(v)) largest = std::max(largest, v);
    Cube bytes(cube.height(), cube.width(), cube.bands(), SampleType::UInt8);
    for (int y = 0; y < cube.height(); ++y)
        for (int x = 0; x < cube.width(); ++x) {
            const std::vector<double> s = cube.spectrumAsDouble(x, y);
            for (int b = 0; b < cube.bands(); ++b)
                bytes.setSample(x, y, b, std::isfinite(s[b]) ? std::max(0.0, s[b]) * 255.0 / largest : 0.0);
        }
    return bytes;
}

// The row the integer path dots with, as in quantiseRows (similarityclassifier.cpp), rebuilt here from the
// definition: largest |value| scaled to about intRowLimit(bands) (by an integer factor where that is >= 1)
// and rounded, then scaled back.
std::vector<double> quantisedRow(const std::vector<double>& row, int bands) {
    double largest = 0;
    for (double v : row) largest = std::max(largest, std::abs(v));
    const double fit = kernels::intRowLimit(bands) / largest;
    const double scale = largest > 0 ? (fit >= 1 ? std::floor(fit) : fit) : 1.0;
    std::vector<double> q(row.size());
    for (std::size_t b = 0; b < row.size(); ++b) q[b] = std::round(row[b] * scale) / scale;
    return q;
}

double angleBetween(const std::vector<double>& a, const std::vector<double>& b) {
    double ab = 0, aa = 0, bb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        ab += a[i] * b[i];
        aa += a[i] * a[i];
        bb += b[i] * b[i];
    }
    return std::acos(std::clamp(ab / std::sqrt(aa * bb), -1.0, 1.0));
}

std::vector<double> centred(std::vector<double> v) {
    double mean = 0;
    for (double x : v) mean += x / static_cast<double>(v.size());
    for (double& x : v) x -= mean;
    return v;
}

// How far quantising class k's reference can move its score for any pixel (see the file comment).
double quantisationBound(SimilarityMeasure measure, const std::vector<double>& reference) {
    const int bands = static_cast<int>(reference.size());
    switch (measure) {
        case SimilarityMeasure::Sam:
            return angleBetween(reference, quantisedRow(reference, bands));
        case SimilarityMeasure::Scm: {
            const std::vector<double> c = centred(reference);
            return angleBetween(c, centred(quantisedRow(c, bands)));
        }
        case SimilarityMeasure::Euclidean: {
            const std::vector<double> q = quantisedRow(reference, bands);
            double sq = 0;
            for (std::size_t b = 0; b < q.size(); ++b) sq += (q[b] - reference[b]) * (q[b] - reference[b]);
            return std::sqrt(sq);
        }
        case SimilarityMeasure::Sid:
            break;
    }
    return 0;
}

struct Disagreement {
    int intVsFloat = 0, intVsReference = 0, floatVsReference = 0;
    int pixels = 0;
};

// Classifies `cube` three ways; every pixel where the integer path's label differs from the reference must
// be a tie within the quantisation bounds of the two classes involved (plus the epilogue's 2e-8 rad acos).
Disagreement compare(SimilarityMeasure measure, const Cube& cube, const std::vector<ClassReference>& refs,
                     KernelIsa isa) {
    ClassifierSettings settings;
    settings.threshold = 1e30;  // every pixel gets its nearest class: the labels compare the kernels only
    settings.keepClassScores = true;
    const ClassificationResult reference = classifyReference(measure, cube, refs, settings);
    const ClassificationResult integer =
        SimilarityClassifier(measure, isa, true).classify(cube, refs, settings);
    const ClassificationResult floating =
        SimilarityClassifier(measure, isa, false).classify(cube, refs, settings);
    std::map<int, double> bound;  // by class id
    for (const ClassReference& r : refs) bound[r.classId] = quantisationBound(measure, r.spectrum);
    const std::size_t pixels = cube.pixelCount();
    Disagreement d;
    d.pixels = static_cast<int>(pixels);
    for (std::size_t i = 0; i < pixels; ++i) {
        d.intVsFloat += integer.labels[i] != floating.labels[i];
        d.floatVsReference += floating.labels[i] != reference.labels[i];
        if (integer.labels[i] == reference.labels[i]) continue;
        ++d.intVsReference;
        const int a = integer.labels[i], b = reference.labels[i];
        if (a == 0 || b == 0) {
            ADD_FAILURE() << measureName(measure) << " pixel " << i << ": only one path left it unknown";
            continue;
        }
        // Reference scores of the two classes: the integer winner can be worse by at most both bounds.
        auto planeOf = [&](int id) {
            for (std::size_t k = 0; k < reference.classIds.size(); ++k)
                if (reference.classIds[k] == id) return k;
            return reference.classIds.size();
        };
        const double gap = reference.classScores[planeOf(a) * pixels + i] - reference.bestScore[i];
        EXPECT_LE(gap, bound[a] + bound[b] + 1e-6)
            << measureName(measure) << " pixel " << i << ": class " << a << " instead of " << b;
    }
    return d;
}

void report(const std::string& what, SimilarityMeasure measure, KernelIsa isa, const Disagreement& d) {
    std::printf("[ integer  ] %s %s %s: %d px; labels differ int/float %d, int/double %d, float/double %d\n",
                what.c_str(), measureName(measure).c_str(), kernels::isaName(isa).c_str(), d.pixels,
                d.intVsFloat, d.intVsReference, d.floatVsReference);
}

// One pixel per class from a fixed scatter over the frame (not all zero), like a user's clicks.
std::vector<ClassReference> scatteredPixelReferences(const Cube& cube, int classes) {
    std::vector<ClassReference> refs;
    for (int n = 0; static_cast<int>(refs.size()) < classes; ++n) {
        const std::vector<double> s = cube.spectrumAsDouble(n * 37 % cube.width(), n * 53 % cube.height());
        if (std::all_of(s.begin(), s.end(), [](double v) { return v == 0; })) continue;
        ClassReference ref;
        ref.classId = static_cast<int>(refs.size()) + 1;
        ref.name = "pixel" + std::to_string(ref.classId);
        ref.spectrum = s;
        refs.push_back(std::move(ref));
    }
    return refs;
}

const SimilarityMeasure kIntegerMeasures[] = {SimilarityMeasure::Sam, SimilarityMeasure::Scm,
                                              SimilarityMeasure::Euclidean};

}  // namespace

TEST(IntegerKernel, RealScenesAsBytesDifferOnlyAtQuantisationTies) {
    for (const char* name : {"salinas_a/salinas_a", "samson/samson"}) {
        SPECTRAMAP_REQUIRE_SHARED_FILE(std::string(name) + ".hdr");
        const Cube cube = quantisedToBytes(readCube(sharedDataDir() / (std::string(name) + ".hdr")));
        const LabelRaster truth = readLabelRaster(sharedDataDir() / (std::string(name) + "_gt.hdr"));
        const auto references = referencesForCube(libraryFromLabels(cube, truth), cube);
        for (SimilarityMeasure measure : kIntegerMeasures)
            for (KernelIsa isa : kernels::availableIsas()) {
                SCOPED_TRACE(std::string(name) + " " + measureName(measure) + " " + kernels::isaName(isa));
                const Disagreement d = compare(measure, cube, references, isa);
                report(name, measure, isa, d);
                // Class means of real scenes are seldom within 1e-5 rad of each other: at most 0.1 %.
                EXPECT_LE(d.intVsReference, d.pixels / 1000);
            }
    }
}

TEST(IntegerKernel, GeneratedFramesDifferOnlyAtQuantisationTies) {
    DemoFlightOptions demo;
    demo.widthPx = 160;
    demo.heightPx = 120;
    demo.frames = 1;
    const Cube random = renderDemoFrame(demo, 0);
    TexturedSceneOptions sceneOptions;
    sceneOptions.widthPx = 160;
    sceneOptions.heightPx = 160;
    sceneOptions.gsdM = kTexturedScenePeriodM / sceneOptions.widthPx;
    const TexturedScene textured = renderTexturedScene(sceneOptions);
    const auto texturedReferences = referencesForCube(textured.library, textured.cube);
    for (SimilarityMeasure measure : kIntegerMeasures)
        for (KernelIsa isa : kernels::availableIsas()) {
            SCOPED_TRACE(measureName(measure) + " " + kernels::isaName(isa));
            for (int classes : {2, 5, 16}) {
                // Pixels of the random scene as references: the worst case, classes close together everywhere.
                // As picked they are integers, which the integer path holds exactly; scaled by 0.731 they are
                // not (SAM and SCM are scale-invariant, so only the rounding changes for them).
                std::vector<ClassReference> refs = scatteredPixelReferences(random, classes);
                const Disagreement d = compare(measure, random, refs, isa);
                report("random " + std::to_string(classes) + " classes", measure, isa, d);
                EXPECT_EQ(d.intVsReference, 0);
                for (ClassReference& r : refs)
                    for (double& v : r.spectrum) v *= 0.731;
                const Disagreement scaled = compare(measure, random, refs, isa);
                report("random " + std::to_string(classes) + " classes x 0.731", measure, isa, scaled);
                EXPECT_LE(scaled.intVsReference, scaled.pixels / 200);
            }
            const Disagreement d = compare(measure, textured.cube, texturedReferences, isa);
            report("textured", measure, isa, d);
            EXPECT_LE(d.intVsReference, d.pixels / 1000);
        }
}

// The kernel's sums are exact: on a frame with every sample 255 and a reference at the largest quantised
// value, no 32-bit sum overflows (SAM is then exactly 0), for band counts around the int16 limit's edge.
TEST(IntegerKernel, LargestSumsDoNotOverflow) {
    for (int bands : {16, 164, 257, 258, 400}) {
        Cube cube(2, 3, bands, SampleType::UInt8);
        for (int y = 0; y < 2; ++y)
            for (int x = 0; x < 3; ++x)
                for (int b = 0; b < bands; ++b) cube.setSample(x, y, b, 255);
        ClassReference flat, ramp;
        flat.classId = 1;
        flat.name = "flat";
        flat.spectrum.assign(bands, 1.0);
        ramp.classId = 2;
        ramp.name = "ramp";
        for (int b = 0; b < bands; ++b) ramp.spectrum.push_back(1.0 + b);
        for (KernelIsa isa : kernels::availableIsas()) {
            const auto result =
                SimilarityClassifier(SimilarityMeasure::Sam, isa).classify(cube, {flat, ramp}, {});
            for (std::size_t i = 0; i < cube.pixelCount(); ++i) {
                EXPECT_EQ(result.labels[i], 1) << bands << " bands, " << kernels::isaName(isa);
                EXPECT_NEAR(result.bestScore[i], 0.0, 1e-3) << bands << " bands, " << kernels::isaName(isa);
            }
        }
    }
}
