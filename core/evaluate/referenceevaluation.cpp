#include "evaluate/referenceevaluation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "classify/libraryreferences.h"
#include "evaluate/classmatching.h"
#include "spectral/labelmeans.h"
#include "util/error.h"

namespace spectramap {

namespace {

// The same test libraryFromLabels applies: finite, not the no-data value, not all zero.
bool validSpectrum(const std::vector<double>& s, const Cube& cube) {
    const auto& ignore = cube.metadata().dataIgnoreValue;
    bool nonZero = false;
    for (double v : s) {
        if (!std::isfinite(v) || (ignore && v == *ignore)) return false;
        nonZero |= v != 0;
    }
    return nonZero;
}

ClassificationResult classifyAgainst(const SpectralClassifier& classifier, const Cube& cube,
                                     const SpectralLibrary& library, const ClassMatching& matching,
                                     const ReferenceEvaluationSettings& settings) {
    ClassifierSettings classifierSettings;
    classifierSettings.threshold = settings.threshold;
    ClassificationResult result =
        classifier.classify(cube, referencesForCube(library, cube), classifierSettings);
    result.labels = toTruthNumbering(result.labels, matching);
    return result;
}

}  // namespace

ClassificationResult classifyWithClassMeans(const SpectralClassifier& classifier, const Cube& fullCube,
                                            const LabelRaster& truth,
                                            const ReferenceEvaluationSettings& settings) {
    Cube storage;
    const Cube& cube = cubeOfKeptBands(fullCube, bandMaskFor(fullCube, settings.bandSelection), storage);
    const SpectralLibrary library = libraryFromLabels(cube, truth, {}, settings.ignoreTruth);
    return classifyAgainst(classifier, cube, library, matchTruthItself(truth, settings.ignoreTruth),
                           settings);
}

ConfusionMatrix evaluateClassMeans(const SpectralClassifier& classifier, const Cube& cube,
                                   const LabelRaster& truth, const ReferenceEvaluationSettings& settings) {
    const ClassMatching matching = matchTruthItself(truth, settings.ignoreTruth);
    const ClassificationResult result = classifyWithClassMeans(classifier, cube, truth, settings);
    return ConfusionMatrix(result.labels, truth.labels, matching.classes, settings.ignoreTruth);
}

std::vector<std::uint16_t> labelsAtThreshold(const ClassificationResult& result, double threshold) {
    std::vector<std::uint16_t> labels = result.labels;
    for (std::size_t i = 0; i < labels.size(); ++i)
        if (!(result.bestScore[i] <= threshold)) labels[i] = 0;  // NaN scores stay unknown too
    return labels;
}

Spread spreadOf(std::vector<double> values) {
    Spread s;
    if (values.empty()) return s;
    std::sort(values.begin(), values.end());
    const auto quantile = [&](double q) {
        const double position = q * static_cast<double>(values.size() - 1);
        const auto below = static_cast<std::size_t>(std::floor(position));
        const std::size_t above = std::min(below + 1, values.size() - 1);
        return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
    };
    s.min = values.front();
    s.q1 = quantile(0.25);
    s.median = quantile(0.5);
    s.q3 = quantile(0.75);
    s.max = values.back();
    return s;
}

OnePixelEvaluation evaluateOnePixel(const SpectralClassifier& classifier, const Cube& fullCube,
                                    const LabelRaster& truth, const ReferenceEvaluationSettings& settings) {
    if (settings.draws < 1) throw Error("the number of draws must be at least 1");
    Cube storage;
    const Cube& cube = cubeOfKeptBands(fullCube, bandMaskFor(fullCube, settings.bandSelection), storage);
    if (truth.width != cube.width() || truth.height != cube.height())
        throw Error("the truth raster is " + std::to_string(truth.width) + " x " +
                    std::to_string(truth.height) + " pixels but the cube is " + std::to_string(cube.width()) +
                    " x " + std::to_string(cube.height()));

    // The candidate pixels of every class, in raster order so a seed always draws the same pixels.
    std::map<int, std::vector<std::pair<int, int>>> candidates;
    for (int y = 0; y < cube.height(); ++y)
        for (int x = 0; x < cube.width(); ++x) {
            const int label = truth.at(x, y);
            if (label == 0 || label == settings.ignoreTruth) continue;
            if (validSpectrum(cube.spectrumAsDouble(x, y), cube)) candidates[label].push_back({x, y});
        }
    if (candidates.empty()) throw Error("no labelled pixel with a valid spectrum");

    std::mt19937 rng(settings.seed);
    OnePixelEvaluation evaluation;
    std::vector<double> accuracies, kappas;
    for (int draw = 0; draw < settings.draws; ++draw) {
        SpectralLibrary library;
        for (const auto& [label, pixels] : candidates) {
            std::uniform_int_distribution<std::size_t> pick(0, pixels.size() - 1);
            const auto [x, y] = pixels[pick(rng)];
            SpectralClass cls;
            cls.id = label;
            const LabelCategory* category = truth.category(label);
            cls.name =
                category && !category->name.empty() ? category->name : "class " + std::to_string(label);
            ReferenceSpectrum spectrum;
            spectrum.wavelengthsNm = cube.metadata().wavelengthsNm;
            spectrum.values = cube.spectrumAsDouble(x, y);
            spectrum.provenance.kind = Provenance::Kind::PickedPixel;
            spectrum.provenance.x = x;
            spectrum.provenance.y = y;
            cls.spectra.push_back(std::move(spectrum));
            library.addClass(std::move(cls));
        }
        const ClassMatching matching = matchTruthItself(truth, settings.ignoreTruth);
        const ClassificationResult result = classifyAgainst(classifier, cube, library, matching, settings);
        evaluation.draws.emplace_back(result.labels, truth.labels, matching.classes, settings.ignoreTruth);
        accuracies.push_back(evaluation.draws.back().overallAccuracy());
        kappas.push_back(evaluation.draws.back().kappa());
    }
    evaluation.overallAccuracy = spreadOf(accuracies);
    evaluation.kappa = spreadOf(kappas);
    std::vector<std::size_t> order(accuracies.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return accuracies[a] < accuracies[b]; });
    evaluation.medianDraw = order[(order.size() - 1) / 2];
    return evaluation;
}

}  // namespace spectramap
