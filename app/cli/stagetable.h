#pragma once
// The per-stage time table `process` and `live` print, as text and as JSON (milliseconds).
#include <QJsonObject>

#include "pipeline/frameoutcome.h"

namespace spectramap::cli {

// readFrames: frames the read time is over (every frame received); frames: frames processed.
void printStageTable(const StageTimes& times, int readFrames, int frames);
// {"read": ..., "classification": ..., ...}: mean milliseconds per frame, on the same counts.
QJsonObject stageMeansJson(const StageTimes& times, int readFrames, int frames);

}  // namespace spectramap::cli
