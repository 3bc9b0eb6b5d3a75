#pragma once
// What the pipeline reports per frame and per run: the stage times (the paper's Table I), one frame's
// outcome and the run's counters.
#include <cstdint>
#include <string>

#include "map/semanticmap.h"

namespace spectramap {

// Wall-clock milliseconds per stage, summed over frames.
struct StageTimes {
    double readMs = 0;
    double classificationMs = 0;
    double contourMs = 0;  // region extraction (contours with their hierarchy)
    double filterMs = 0;
    double approximationMs = 0;
    double georeferencingMs = 0;
    double stitchingMs = 0;
    double totalMs = 0;
};

struct FrameOutcome {
    int frameId = 0;  // -1 for a frame the source could not read and did not name
    bool ok = false;
    std::string error;  // when not ok: "frame <id> (<where it came from>): <the problem>"
    int regions = 0;
    int polygons = 0;  // class polygons handed to the map (unknown pixels excluded)
    // The camera over the ground under it, as georeferenced: the pose's heightAglM on flat ground, over a
    // DEM its altitudeM minus the terrain (a gap to the flight's heightAglM hints at a vertical datum apart).
    double heightAglM = 0;
    AddFrameStats stitch;
};

// A run's counters (a live camera's or a replayed flight's).
struct LiveStats {
    std::int64_t received = 0;      // frames the source delivered, or failed to read
    std::int64_t processed = 0;     // frames stitched into the map
    std::int64_t dropped = 0;       // frames dropped unprocessed (queue overflow, or queued at a stop)
    std::int64_t failed = 0;        // frames that could not be read or processed (errors)
    std::int64_t lostAtSource = 0;  // frames the source itself lost (camera or session gaps)
    double latencyMsMedian = 0;     // arrival (next() returned) to stitched, over processed frames
    double latencyMsP95 = 0;        // nearest-rank 95th percentile
    double rateHz = 0;              // processed frames per second from the first arrival to the last stitch
    double elapsedMs = 0;           // from start to the end of the run
};

}  // namespace spectramap
