#pragma once
// What every reader does last: samples in ascending time, one sample per time (the first kept), and a log
// with no position refused. Warnings name what was dropped.
#include <cstdint>
#include <filesystem>
#include <string>

#include "flightlog/flightlog.h"

namespace spectramap {

// Log clocks and UTC times (microseconds) are trusted only in [0, 1e16), up to the year 2286: a corrupt time
// would overflow the boot-to-UTC arithmetic. Readers drop samples outside and count them.
inline constexpr std::int64_t kMaxLogTimeUs = 10'000'000'000'000'000;
inline bool plausibleTimeUs(std::int64_t timeUs) {
    return timeUs >= 0 && timeUs < kMaxLogTimeUs;
}
inline bool plausibleTimeUs(double timeUs) {
    return timeUs >= 0 && timeUs < static_cast<double>(kMaxLogTimeUs);
}
// "N sample(s) with an impossible time (...) dropped" when count > 0.
void warnImpossibleTimes(FlightLog& log, std::size_t count);

// Sorts every series by time and drops repeated times (a warning counts them); Error naming path when there
// is no position at all.
void tidyFlightLog(FlightLog& log, const std::filesystem::path& path);

}  // namespace spectramap
