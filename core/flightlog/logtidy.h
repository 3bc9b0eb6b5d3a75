#pragma once
// What every reader does last: samples in ascending time, one sample per time (the first kept), and a log
// with no position refused. Warnings name what was dropped.
#include <filesystem>

#include "flightlog/flightlog.h"

namespace spectramap {

// Sorts every series by time and drops repeated times (a warning counts them); Error naming path when there
// is no position at all.
void tidyFlightLog(FlightLog& log, const std::filesystem::path& path);

}  // namespace spectramap
