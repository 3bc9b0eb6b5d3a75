#pragma once
// Accuracy against the rejection threshold: one classification without rejection, then the figures for each
// threshold by setting the pixels whose best score exceeds it to unknown (no reclassification needed).
#include <cstdint>
#include <vector>

#include "classify/spectralclassifier.h"

namespace spectramap {

class Feedback;

struct SweepRow {
    double threshold = 0;  // in the classifier's natural unit
    double overallAccuracy = 0;
    double kappa = 0;
    double unknownFraction = 0;  // of the evaluated (labelled) pixels
};

// FROM, FROM + STEP, ... up to TO inclusive (a rounding tolerance keeps TO when it is on the grid). Empty
// when STEP <= 0 or TO < FROM.
std::vector<double> sweepThresholds(double from, double to, double step);

// `result`: labels already in the truth's numbering, classified with a threshold no smaller than the largest
// swept one. Polls `feedback` between thresholds (throws Canceled) and reports progress in percent.
std::vector<SweepRow> thresholdSweep(const ClassificationResult& result,
                                     const std::vector<std::uint16_t>& truth,
                                     const std::vector<double>& thresholds, int ignoreTruth = 0,
                                     Feedback* feedback = nullptr);

}  // namespace spectramap
