#include "stagetable.h"

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

namespace spectramap::cli {

namespace {

struct StageRow {
    const char* label;
    const char* key;
    double totalMs;
    bool perRead;  // divided by frames read, not frames processed
};

std::vector<StageRow> stageRows(const StageTimes& t) {
    return {{"read cubes", "read", t.readMs, true},
            {"classification", "classification", t.classificationMs, false},
            {"contour extraction", "contour_extraction", t.contourMs, false},
            {"size filtering", "size_filtering", t.filterMs, false},
            {"polygon approximation", "polygon_approximation", t.approximationMs, false},
            {"georeferencing", "georeferencing", t.georeferencingMs, false},
            {"stitching", "stitching", t.stitchingMs, false}};
}

double perFrame(const StageRow& row, int readFrames, int frames) {
    return row.totalMs / std::max(row.perRead ? readFrames : frames, 1);
}

}  // namespace

void printStageTable(const StageTimes& times, int readFrames, int frames) {
    std::printf("%-22s %12s %12s\n", "stage", "total ms", "per frame");
    for (const StageRow& row : stageRows(times))
        std::printf("%-22s %12.1f %12.2f\n", row.label, row.totalMs, perFrame(row, readFrames, frames));
    std::printf("%-22s %12.1f %12.2f\n", "total", times.totalMs, times.totalMs / std::max(frames, 1));
}

QJsonObject stageMeansJson(const StageTimes& times, int readFrames, int frames) {
    QJsonObject json;
    for (const StageRow& row : stageRows(times)) json[row.key] = perFrame(row, readFrames, frames);
    return json;
}

}  // namespace spectramap::cli
