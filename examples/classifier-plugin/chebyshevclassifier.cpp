#include "chebyshevclassifier.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "classify/referenceset.h"
#include "util/error.h"
#include "util/feedback.h"
#include "util/parallel.h"

namespace chebyshev {

using namespace spectramap;

namespace {

// The reference divided by its mean; throws Error (naming the class) when the mean is not positive.
std::vector<double> unitMean(const ClassReference& ref) {
    const double mean = std::accumulate(ref.spectrum.begin(), ref.spectrum.end(), 0.0) /
                        static_cast<double>(ref.spectrum.size());
    if (!(mean > 0)) throw Error(referenceLabel(ref) + " has no positive mean: it cannot be normalised");
    std::vector<double> out(ref.spectrum.size());
    std::transform(ref.spectrum.begin(), ref.spectrum.end(), out.begin(), [&](double v) { return v / mean; });
    return out;
}

}  // namespace

double normalisedChebyshevPercent(const std::vector<double>& pixel,
                                  const std::vector<double>& unitMeanReference) {
    const std::size_t bands = unitMeanReference.size();
    double sum = 0;
    for (std::size_t b = 0; b < bands; ++b) sum += pixel[b];
    const double mean = sum / static_cast<double>(bands);
    if (!(mean > 0) || !std::isfinite(mean)) return std::numeric_limits<double>::quiet_NaN();
    double worst = 0;
    for (std::size_t b = 0; b < bands; ++b)
        worst = std::max(worst, std::abs(pixel[b] / mean - unitMeanReference[b]));
    return 100.0 * worst;
}

ClassificationResult ChebyshevClassifier::classify(const Cube& cube,
                                                   const std::vector<ClassReference>& references,
                                                   const ClassifierSettings& settings,
                                                   Feedback* feedback) const {
    // The host's checks first (band count, ids, finite values), in class-id order as the contract asks.
    const std::vector<ClassReference> sorted = sortedValidatedReferences(cube, references);
    std::vector<std::vector<double>> normalised;
    for (const ClassReference& ref : sorted) normalised.push_back(unitMean(ref));

    ClassificationResult result;
    result.width = cube.width();
    result.height = cube.height();
    const std::size_t pixels = static_cast<std::size_t>(cube.width()) * cube.height();
    const std::size_t classes = sorted.size();
    result.labels.assign(pixels, 0);
    result.bestScore.assign(pixels, std::numeric_limits<float>::quiet_NaN());
    if (settings.keepClassScores)
        result.classScores.assign(classes * pixels, std::numeric_limits<float>::quiet_NaN());
    for (const ClassReference& ref : sorted) result.classIds.push_back(ref.classId);

    // Rows in chunks on all cores; written for clarity, not speed (one spectrum copy per pixel).
    parallelForChunks(cube.height(), 8, settings.threads, [&](int y0, int y1, int /*worker*/) {
        for (int y = y0; y < y1; ++y) {
            throwIfCanceled(feedback);
            for (int x = 0; x < cube.width(); ++x) {
                const std::vector<double> spectrum = cube.spectrumAsDouble(x, y);
                const std::size_t i = static_cast<std::size_t>(y) * cube.width() + x;
                double best = std::numeric_limits<double>::infinity();
                std::size_t bestClass = classes;
                for (std::size_t k = 0; k < classes; ++k) {
                    const double score = normalisedChebyshevPercent(spectrum, normalised[k]);
                    if (settings.keepClassScores)
                        result.classScores[k * pixels + i] = static_cast<float>(score);
                    if (score < best) {
                        best = score;
                        bestClass = k;
                    }
                }
                if (bestClass == classes) continue;  // no valid spectrum: unknown, NaN score
                result.bestScore[i] = static_cast<float>(best);
                const double threshold = sorted[bestClass].threshold.value_or(settings.threshold);
                if (best <= threshold)
                    result.labels[i] = static_cast<std::uint16_t>(sorted[bestClass].classId);
            }
        }
    });
    return result;
}

}  // namespace chebyshev
