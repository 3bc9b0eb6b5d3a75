#include "mapaccuracyjob.h"

#include <QCoreApplication>

#include "cube/labelraster.h"

namespace spectramap::gui {

namespace {
// lupdate files a free tr() call in this namespace under the context "spectramap::gui" (it cannot see this
// helper), so the strings are looked up there too: otherwise their translations would never be found.
QString tr(const char* text) {
    return QCoreApplication::translate("spectramap::gui", text);
}
}  // namespace

MapAccuracyOutcome runMapAccuracy(const SemanticMap& map, const QString& truthPath) {
    MapAccuracyOutcome outcome;
    if (map.footprints().empty()) {
        outcome.error = tr("There is no map: process a flight first (Map > Process Flight).");
        return outcome;
    }
    if (truthPath.isEmpty()) {
        outcome.error = tr("Choose a georeferenced truth raster.");
        return outcome;
    }
    LabelRaster truth;
    try {
        truth = readLabelRaster(truthPath.toStdString());
    } catch (const std::exception& e) {
        outcome.error = tr("Cannot read the truth raster %1: %2").arg(truthPath, QString::fromUtf8(e.what()));
        return outcome;
    }
    try {
        outcome.evaluation = evaluateMap(map, truth);
    } catch (const std::exception& e) {
        outcome.error = tr("Cannot compare the map with %1: %2").arg(truthPath, QString::fromUtf8(e.what()));
    }
    return outcome;
}

}  // namespace spectramap::gui
