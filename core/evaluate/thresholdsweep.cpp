#include "evaluate/thresholdsweep.h"

#include <cmath>

#include "evaluate/confusionmatrix.h"
#include "evaluate/referenceevaluation.h"
#include "util/feedback.h"

namespace spectramap {

std::vector<double> sweepThresholds(double from, double to, double step) {
    std::vector<double> thresholds;
    if (!(step > 0) || !(to >= from)) return thresholds;
    const auto steps = static_cast<long long>(std::floor((to - from) / step + 1e-9));
    thresholds.reserve(static_cast<std::size_t>(steps) + 1);
    for (long long k = 0; k <= steps; ++k) thresholds.push_back(from + static_cast<double>(k) * step);
    return thresholds;
}

std::vector<SweepRow> thresholdSweep(const ClassificationResult& result,
                                     const std::vector<std::uint16_t>& truth,
                                     const std::vector<double>& thresholds, int ignoreTruth,
                                     Feedback* feedback) {
    std::vector<SweepRow> rows;
    rows.reserve(thresholds.size());
    for (std::size_t k = 0; k < thresholds.size(); ++k) {
        if (feedback && feedback->isCanceled()) throw Canceled{};
        // The class names do not change OA, kappa or the unknown fraction.
        const ConfusionMatrix m(labelsAtThreshold(result, thresholds[k]), truth, {}, ignoreTruth);
        rows.push_back({thresholds[k], m.overallAccuracy(), m.kappa(), m.unknownFraction()});
        if (feedback) feedback->setProgress(100.0 * static_cast<double>(k + 1) / thresholds.size());
    }
    return rows;
}

}  // namespace spectramap
