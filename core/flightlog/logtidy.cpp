#include "flightlog/logtidy.h"

#include <GeographicLib/Geodesic.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// The speed between two fixes over the WGS84 ellipsoid (infinite for two places at one time).
double speedMps(const LogPositionSample& a, const LogPositionSample& b) {
    double distanceM = 0;
    GeographicLib::Geodesic::WGS84().Inverse(a.latitudeDeg, a.longitudeDeg, b.latitudeDeg, b.longitudeDeg,
                                             distanceM);
    const double seconds = std::abs(double(b.timeUtcUs - a.timeUtcUs)) / 1e6;
    return seconds > 0 ? distanceM / seconds : (distanceM > 0 ? HUGE_VAL : 0);
}

bool plausible(const LogPositionSample& a, const LogPositionSample& b) {
    return speedMps(a, b) <= kMaxPlausibleSpeedMps;
}

// A fix far from the fixes before and after it, which agree with each other: the receiver jumped (multipath).
void dropGlitches(FlightLog& log) {
    const std::vector<LogPositionSample>& p = log.positions;
    if (p.size() < 3) return;
    std::vector<LogPositionSample> kept;
    std::size_t dropped = 0;
    std::string first;
    for (std::size_t i = 0; i < p.size(); ++i) {
        bool glitch = false;
        if (i == 0)  // the first fix, away from the second and third, which agree
            glitch = !plausible(p[0], p[1]) && !plausible(p[0], p[2]) && plausible(p[1], p[2]);
        else if (i + 1 < p.size())
            glitch = !kept.empty() && !plausible(kept.back(), p[i]) && !plausible(p[i], p[i + 1]) &&
                     plausible(kept.back(), p[i + 1]);
        else  // the last fix, away from the two kept before it, which agree
            glitch = kept.size() >= 2 && !plausible(kept.back(), p[i]) &&
                     plausible(kept[kept.size() - 2], kept.back());
        if (!glitch) {
            kept.push_back(p[i]);
            continue;
        }
        if (dropped++ == 0) {
            char text[160];
            std::snprintf(text, sizeof text, "%.0f m/s from the fix %s, at %.7f, %.7f",
                          speedMps(i == 0 ? p[1] : kept.back(), p[i]), i == 0 ? "after" : "before",
                          p[i].latitudeDeg, p[i].longitudeDeg);
            first = text;
        }
    }
    if (dropped == 0) return;
    log.positions = std::move(kept);
    log.warnings.push_back(std::to_string(dropped) +
                           " GPS glitch(es) dropped: position(s) reached at an impossible speed (over " +
                           std::to_string(int(kMaxPlausibleSpeedMps)) +
                           " m/s) and left again; the first: " + first);
}

}  // namespace

void throwTruncatedLog(const std::filesystem::path& path, std::size_t fileBytes, std::size_t at,
                       const std::string& what) {
    throwFileError(path, "truncated at byte " + std::to_string(fileBytes) + " (" + what + " at byte " +
                             std::to_string(at) + " runs past the end)");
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
    dropGlitches(log);
    if (log.positions.empty()) throwFileError(path, "holds no position at all (no GPS fix)");
}

}  // namespace spectramap
