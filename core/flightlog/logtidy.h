#pragma once
// What every reader does last: samples in ascending time, one sample per time (the first kept), and a log
// with no position refused. Warnings name what was dropped.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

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
// A controller's boot clock put on UTC: the median of the fixes' UTC - boot offsets (robust to a late
// message).
class BootToUtc {
  public:
    explicit BootToUtc(std::vector<std::int64_t> offsetsUs);  // not empty
    std::int64_t offsetUs() const { return offsetUs_; }
    // The UTC time of a boot time; nullopt (and counted) when the boot time is absent or impossible.
    std::optional<std::int64_t> utcUs(std::optional<std::int64_t> bootUs);
    std::size_t impossibleTimes() const { return impossible_; }

  private:
    std::int64_t offsetUs_ = 0;
    std::size_t impossible_ = 0;
};

// A height above take-off sampled on its own (PX4 local position, ArduPilot barometer), in UTC microseconds.
struct HeightSample {
    std::int64_t timeUtcUs = 0;
    double heightM = 0;
};
// Gives each position without a height the nearest height sample in time, when one is within maxGapUs.
void fillHeightAboveTakeoff(std::vector<LogPositionSample>& positions, std::vector<HeightSample> heights,
                            std::int64_t maxGapUs = 1000000);

// "N sample(s) with an impossible time (...) dropped" when count > 0.
void warnImpossibleTimes(FlightLog& log, std::size_t count);

// The readers' error for a message running past the end: Error("<path>: truncated at byte <fileBytes> (<what>
// at byte <at> runs past the end)").
[[noreturn]] void throwTruncatedLog(const std::filesystem::path& path, std::size_t fileBytes, std::size_t at,
                                    const std::string& what);
// A log whose last message is cut by the end of the file after data was read (a power loss, a full card, a
// copy stopped early: common in the field) keeps what came before; this is the warning that says so.
std::string truncatedLogWarning(std::size_t fileBytes, std::size_t at, const std::string& what);
// The end of the file inside a message, for either binary reader: throwTruncatedLog before any data was read
// (the definitions are incomplete), else the warning added to warnings.
void endInsideMessage(const std::filesystem::path& path, std::size_t fileBytes, std::size_t at,
                      const std::string& what, bool dataRead, std::vector<std::string>& warnings);

// Sorts every series by time and drops repeated times (a warning counts them); Error naming path when there
// is no position at all.
void tidyFlightLog(FlightLog& log, const std::filesystem::path& path);

}  // namespace spectramap
