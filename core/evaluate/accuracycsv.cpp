#include "evaluate/accuracycsv.h"

#include <cmath>
#include <sstream>

namespace spectramap {

std::string csvNumber(double value) {
    if (std::isnan(value)) return "";
    std::ostringstream s;
    s.precision(17);
    s << value;
    return s.str();
}

std::string csvText(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string out = "\"";
    for (char ch : text) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return out + "\"";
}

std::string confusionReportCsv(const ConfusionMatrix& m) {
    std::string out = "class,value,producers_accuracy,users_accuracy,f1,iou,truth_pixels";
    for (const EvaluationClass& c : m.classes()) out += "," + csvText("predicted " + c.name);
    out += ",predicted unknown\n";
    for (std::size_t r = 0; r < m.classes().size(); ++r) {
        const ClassAccuracy a = m.classAccuracy(r);
        out += csvText(a.name) + "," + std::to_string(a.value) + "," + csvNumber(a.producersAccuracy) + "," +
               csvNumber(a.usersAccuracy) + "," + csvNumber(a.f1) + "," + csvNumber(a.iou) + "," +
               std::to_string(a.truthPixels);
        for (std::size_t c = 0; c < m.columns(); ++c) out += "," + std::to_string(m.count(r, c));
        out += "\n";
    }
    return out;
}

std::string thresholdSweepCsv(const std::vector<SweepRow>& rows) {
    std::string out = "threshold,overall_accuracy,kappa,unknown_fraction\n";
    for (const SweepRow& row : rows)
        out += csvNumber(row.threshold) + "," + csvNumber(row.overallAccuracy) + "," + csvNumber(row.kappa) +
               "," + csvNumber(row.unknownFraction) + "\n";
    return out;
}

std::string accuracySummaryCsv(const ConfusionMatrix& m,
                               const std::vector<std::pair<std::string, std::string>>& extra) {
    std::string out = "metric,value\n";
    out += "overall_accuracy," + csvNumber(m.overallAccuracy()) + "\n";
    out += "kappa," + csvNumber(m.kappa()) + "\n";
    out += "mean_iou," + csvNumber(m.meanIou()) + "\n";
    out += "unknown_fraction," + csvNumber(m.unknownFraction()) + "\n";
    out += "evaluated_pixels," + std::to_string(m.total()) + "\n";
    out += "unknown_pixels," + std::to_string(m.unknown()) + "\n";
    for (const auto& [key, value] : extra) out += csvText(key) + "," + csvText(value) + "\n";
    return out;
}

}  // namespace spectramap
