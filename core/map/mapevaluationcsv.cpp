#include "map/mapevaluationcsv.h"

#include "evaluate/accuracycsv.h"

namespace spectramap {

std::string mapEvaluationCsv(const MapEvaluation& e,
                             const std::vector<std::pair<std::string, std::string>>& extra) {
    std::string out = "metric,value\n";
    out += "accuracy," + csvNumber(e.accuracy) + "\n";
    out += "evaluated_area_m2," + csvNumber(e.evaluatedAreaM2) + "\n";
    out += "edge_error_mean_m," + csvNumber(e.edgeErrorMeanM) + "\n";
    out += "edge_error_median_m," + csvNumber(e.edgeErrorMedianM) + "\n";
    out += "edge_error_p90_m," + csvNumber(e.edgeErrorP90M) + "\n";
    out += "cell_m," + csvNumber(e.cellM) + "\n";
    for (const auto& [key, value] : extra) out += csvText(key) + "," + csvText(value) + "\n";
    out += "\nclass,value,iou,truth_area_m2,map_area_m2\n";
    for (const ClassAgreement& c : e.classes)
        out += csvText(c.name) + "," + std::to_string(c.truthValue) + "," + csvNumber(c.iou) + "," +
               csvNumber(c.truthAreaM2) + "," + csvNumber(c.mapAreaM2) + "\n";
    return out;
}

}  // namespace spectramap
