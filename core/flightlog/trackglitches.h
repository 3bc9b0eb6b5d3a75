#pragma once
// GPS glitches: fixes that imply a horizontal speed no drone flies (a multipath jump, a receiver reset) are
// dropped before the track interpolates through them, each run with a named warning.
//
// The common case is one outlier between two good fixes: the fix after it is reachable again from the last
// good fix, so the outlier alone goes. A jump that never returns (within maxGlitchS) is kept with a warning,
// unless the fix before the jump is the log's first one: then that first fix was the outlier.
#include <cstdint>
#include <string>
#include <vector>

#include "flightlog/flightlog.h"

namespace spectramap {

struct GlitchFilterOptions {
    // 60 m/s (216 km/h) is above what multicopters (~25 m/s) and survey fixed wings (~35 m/s) fly, even with
    // a tail wind, and far below what a glitch implies (hundreds of metres between 0.2 s fixes).
    double maxSpeedMps = 60.0;
    // How long a glitch may last before the jump counts as real (the track moved, the log resumed elsewhere).
    double maxGlitchS = 5.0;
};

struct GlitchFilterResult {
    std::vector<LogPositionSample> kept;  // ascending time, glitches removed
    std::vector<std::string> warnings;    // one per dropped run, per kept jump, per repeated time stamp
    int droppedFixes = 0;
};

// Horizontal distance in metres between two fixes (WGS 84 geodesic).
double horizontalDistanceM(const LogPositionSample& a, const LogPositionSample& b);

GlitchFilterResult dropGpsGlitches(const std::vector<LogPositionSample>& fixes,
                                   const GlitchFilterOptions& options = {});

// "2026-12-18T05:05:03.200Z" for a UTC time in microseconds (the warnings' and reasons' form).
std::string formatTrackTime(std::int64_t timeUtcUs);
// One number in a warning or reason, printf-style ("%.3g").
std::string formatTrackNumber(const char* format, double value);

}  // namespace spectramap
