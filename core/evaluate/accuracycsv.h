#pragma once
// Accuracy figures as CSV, shared by `spectramap-cli evaluate --csv` and the workstation's Accuracy dialog.
// Undefined ratios (NaN) are empty fields; numbers keep full precision.
#include <string>
#include <utility>
#include <vector>

#include "evaluate/confusionmatrix.h"
#include "evaluate/thresholdsweep.h"

namespace spectramap {

std::string csvNumber(double value);
std::string csvText(const std::string& text);  // quoted where it holds a comma, quote or newline

// One row per truth class: class,value,producers_accuracy,users_accuracy,f1,iou,truth_pixels, then its
// confusion-matrix row ("predicted NAME" columns, then "predicted unknown").
std::string confusionReportCsv(const ConfusionMatrix& matrix);
// threshold,overall_accuracy,kappa,unknown_fraction
std::string thresholdSweepCsv(const std::vector<SweepRow>& rows);
// metric,value: overall_accuracy, kappa, mean_iou, unknown_fraction, evaluated_pixels, unknown_pixels, then
// `extra` (already formatted values, e.g. the classifier and threshold).
std::string accuracySummaryCsv(const ConfusionMatrix& matrix,
                               const std::vector<std::pair<std::string, std::string>>& extra = {});

}  // namespace spectramap
