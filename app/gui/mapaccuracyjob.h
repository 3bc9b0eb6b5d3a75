#pragma once
// The map accuracy's work, synchronous and thread-safe (the panel runs it on a BackgroundJob): read the
// georeferenced truth and compare the stitched map with it (evaluateMap, as `spectramap-cli evaluate-map`).
#include <QString>

#include <memory>

#include "map/mapevaluation.h"
#include "map/semanticmap.h"

namespace spectramap::gui {

struct MapAccuracyOutcome {
    QString error;  // non-empty when the run failed
    MapEvaluation evaluation;
    bool ok() const { return error.isEmpty(); }
};

MapAccuracyOutcome runMapAccuracy(const SemanticMap& map, const QString& truthPath);

}  // namespace spectramap::gui
