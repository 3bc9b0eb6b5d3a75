// spectramap-cli evaluate-map --map MAP.gpkg --truth TRUTH.tif [--json]
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

#include "clicommand.h"
#include "cliparser.h"
#include "cube/labelraster.h"
#include "map/mapevaluation.h"
#include "truthoption.h"

namespace spectramap::cli {

int runEvaluateMap(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Compare a semantic map with a ground-truth class raster inside the frame footprints: per-class IoU "
        "and "
        "areas, accuracy, and the position error of feature edges.");
    parser.addOption({"map", "The map (GeoPackage written by process).", "file"});
    parser.addOption(
        {"truth",
         "Ground-truth label raster in the map CRS (whole numbers stored as floats are read; NaN "
         "and the no-data value count as unlabelled).",
         "file"});
    addTruthNamesOption(parser);
    parser.addOption({"json", "Print the comparison as JSON."});
    int exitCode = 0;
    if (!parseOrExplain(parser, arguments, exitCode)) return exitCode;
    for (const char* name : {"map", "truth"})
        if (!requireOption(parser, name, exitCode)) return exitCode;
    const LabelRaster truth = readTruthOption(parser);
    const MapEvaluation e = evaluateMap(pathOption(parser, "map"), truth);
    if (parser.isSet("json")) {
        QJsonObject root;
        QJsonArray classes;
        for (const ClassAgreement& c : e.classes)
            classes.append(QJsonObject{{"name", QString::fromStdString(c.name)},
                                       {"value", c.truthValue},
                                       {"iou", c.iou},
                                       {"truth_area_m2", c.truthAreaM2},
                                       {"map_area_m2", c.mapAreaM2}});
        root["classes"] = classes;
        root["evaluated_area_m2"] = e.evaluatedAreaM2;
        root["accuracy"] = e.accuracy;
        root["edge_error_m"] =
            QJsonObject{{"mean", e.edgeErrorMeanM}, {"median", e.edgeErrorMedianM}, {"p90", e.edgeErrorP90M}};
        root["cell_m"] = e.cellM;
        std::printf("%s", QJsonDocument(root).toJson(QJsonDocument::Indented).constData());
        return kExitOk;
    }
    std::printf("%-20s %8s %14s %14s\n", "class", "IoU", "truth m^2", "map m^2");
    for (const ClassAgreement& c : e.classes)
        std::printf("%-20s %8.3f %14.1f %14.1f\n", c.name.c_str(), c.iou, c.truthAreaM2, c.mapAreaM2);
    std::printf("accuracy %.3f over %.1f m^2; edge error mean %.3f m, median %.3f m, p90 %.3f m\n",
                e.accuracy, e.evaluatedAreaM2, e.edgeErrorMeanM, e.edgeErrorMedianM, e.edgeErrorP90M);
    return kExitOk;
}

}  // namespace spectramap::cli
