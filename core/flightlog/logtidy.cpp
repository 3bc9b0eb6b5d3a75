#include "flightlog/logtidy.h"

#include <algorithm>
#include <string>
#include <vector>

#include "util/error.h"

namespace spectramap {

namespace {

// Stable, so of two samples at one time the one logged first is kept.
template <typename Sample>
void sortAndDedupe(std::vector<Sample>& samples, const char* what, std::vector<std::string>& warnings) {
    const auto earlier = [](const Sample& a, const Sample& b) { return a.timeUtcUs < b.timeUtcUs; };
    if (!std::is_sorted(samples.begin(), samples.end(), earlier))  // logs are in time order but for a few
        std::stable_sort(samples.begin(), samples.end(), earlier);
    const auto end = std::unique(samples.begin(), samples.end(),
                                 [](const Sample& a, const Sample& b) { return a.timeUtcUs == b.timeUtcUs; });
    const auto dropped = std::distance(end, samples.end());
    samples.erase(end, samples.end());
    if (dropped > 0)
        warnings.push_back(std::to_string(dropped) + " " + what +
                           " sample(s) at a time already logged were dropped (the first one kept)");
}

}  // namespace

void throwTruncatedLog(const std::filesystem::path& path, std::size_t fileBytes, std::size_t at,
                       const std::string& what) {
    throwFileError(path, "truncated at byte " + std::to_string(fileBytes) + " (" + what + " at byte " +
                             std::to_string(at) + " runs past the end)");
}

std::string truncatedLogWarning(std::size_t fileBytes, std::size_t at, const std::string& what) {
    return "cut short at byte " + std::to_string(fileBytes) + ": " + what + " at byte " + std::to_string(at) +
           " runs past the end and was dropped; everything before it was read";
}

void endInsideMessage(const std::filesystem::path& path, std::size_t fileBytes, std::size_t at,
                      const std::string& what, bool dataRead, std::vector<std::string>& warnings) {
    if (!dataRead) throwTruncatedLog(path, fileBytes, at, what);
    warnings.push_back(truncatedLogWarning(fileBytes, at, what));
}

BootToUtc::BootToUtc(std::vector<std::int64_t> offsetsUs) {
    const auto middle = offsetsUs.begin() + static_cast<std::ptrdiff_t>(offsetsUs.size() / 2);
    std::nth_element(offsetsUs.begin(), middle, offsetsUs.end());
    offsetUs_ = *middle;
}

std::optional<std::int64_t> BootToUtc::utcUs(std::optional<std::int64_t> bootUs) {
    if (!bootUs || !plausibleTimeUs(*bootUs)) {
        ++impossible_;
        return std::nullopt;
    }
    return *bootUs + offsetUs_;
}

void fillHeightAboveTakeoff(std::vector<LogPositionSample>& positions, std::vector<HeightSample> heights,
                            std::int64_t maxGapUs) {
    if (heights.empty()) return;
    const auto earlier = [](const HeightSample& a, const HeightSample& b) {
        return a.timeUtcUs < b.timeUtcUs;
    };
    std::stable_sort(heights.begin(), heights.end(), earlier);
    for (LogPositionSample& p : positions) {
        if (p.heightAboveTakeoffM) continue;
        auto it = std::lower_bound(heights.begin(), heights.end(), HeightSample{p.timeUtcUs, 0}, earlier);
        if (it == heights.end() ||
            (it != heights.begin() && p.timeUtcUs - std::prev(it)->timeUtcUs < it->timeUtcUs - p.timeUtcUs))
            it = std::prev(it);
        if (std::abs(it->timeUtcUs - p.timeUtcUs) <= maxGapUs) p.heightAboveTakeoffM = it->heightM;
    }
}

void warnImpossibleTimes(FlightLog& log, std::size_t count) {
    if (count > 0)
        log.warnings.push_back(
            std::to_string(count) +
            " sample(s) with an impossible time (negative or after the year 2286) dropped");
}

void tidyFlightLog(FlightLog& log, const std::filesystem::path& path) {
    sortAndDedupe(log.positions, "position", log.warnings);
    sortAndDedupe(log.attitudes, "attitude", log.warnings);
    sortAndDedupe(log.headings, "heading", log.warnings);
    sortAndDedupe(log.gimbal, "gimbal", log.warnings);
    if (log.positions.empty()) throwFileError(path, "holds no position at all (no GPS fix)");
}

}  // namespace spectramap
