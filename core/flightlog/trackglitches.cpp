#include "flightlog/trackglitches.h"

#include <GeographicLib/Geodesic.hpp>

#include <cmath>
#include <cstdio>

#include "util/utctime.h"

namespace spectramap {

namespace {

double secondsBetween(const LogPositionSample& a, const LogPositionSample& b) {
    return static_cast<double>(b.timeUtcUs - a.timeUtcUs) * 1e-6;
}

bool reachable(const LogPositionSample& from, const LogPositionSample& to, double maxSpeedMps) {
    const double dtS = secondsBetween(from, to);
    return dtS > 0 && horizontalDistanceM(from, to) <= maxSpeedMps * dtS;
}

std::string speedText(const LogPositionSample& from, const LogPositionSample& to) {
    const double distanceM = horizontalDistanceM(from, to), dtS = secondsBetween(from, to);
    return formatTrackNumber("%.0f m in ", distanceM) + formatTrackNumber("%.2g s = ", dtS) +
           formatTrackNumber("%.0f m/s", distanceM / dtS);
}

std::string fixesText(int count) {
    return std::to_string(count) + (count == 1 ? " fix" : " fixes");
}

}  // namespace

double horizontalDistanceM(const LogPositionSample& a, const LogPositionSample& b) {
    double distanceM = 0;
    GeographicLib::Geodesic::WGS84().Inverse(a.latitudeDeg, a.longitudeDeg, b.latitudeDeg, b.longitudeDeg,
                                             distanceM);
    return distanceM;
}

std::string formatTrackNumber(const char* format, double value) {
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

std::string formatTrackTime(std::int64_t timeUtcUs) {
    // Floor to the millisecond (integer division truncates towards zero, wrong before 1970).
    const std::int64_t ms = timeUtcUs >= 0 ? timeUtcUs / 1000 : -((-timeUtcUs + 999) / 1000);
    return formatUtcTime(ms);
}

GlitchFilterResult dropGpsGlitches(const std::vector<LogPositionSample>& fixes,
                                   const GlitchFilterOptions& options) {
    GlitchFilterResult result;
    if (fixes.empty()) return result;
    const auto maxGlitchUs = static_cast<std::int64_t>(std::llround(options.maxGlitchS * 1e6));
    result.kept.push_back(fixes.front());
    std::size_t i = 1;
    while (i < fixes.size()) {
        const LogPositionSample& last = result.kept.back();
        const LogPositionSample& fix = fixes[i];
        if (fix.timeUtcUs <= last.timeUtcUs) {
            result.warnings.push_back("GPS fix at " + formatTrackTime(fix.timeUtcUs) +
                                      " does not follow the previous fix in time: dropped");
            ++result.droppedFixes;
            ++i;
            continue;
        }
        if (reachable(last, fix, options.maxSpeedMps)) {
            result.kept.push_back(fix);
            ++i;
            continue;
        }
        // Impossible from the last good fix: look for the return to the track.
        std::size_t back = i + 1;
        while (back < fixes.size() && fixes[back].timeUtcUs - fix.timeUtcUs <= maxGlitchUs &&
               !reachable(last, fixes[back], options.maxSpeedMps))
            ++back;
        const bool returned = back < fixes.size() && fixes[back].timeUtcUs - fix.timeUtcUs <= maxGlitchUs;
        if (returned) {
            const int count = static_cast<int>(back - i);
            std::string when = formatTrackTime(fix.timeUtcUs);
            if (count > 1) when += " .. " + formatTrackTime(fixes[back - 1].timeUtcUs);
            result.warnings.push_back("GPS glitch: " + fixesText(count) + " at " + when + " dropped, " +
                                      speedText(last, fix));
            result.droppedFixes += count;
            i = back;
        } else if (result.kept.size() == 1) {
            // The jump stays: the log's first fix was the outlier.
            result.warnings.push_back("GPS glitch: the first fix at " + formatTrackTime(last.timeUtcUs) +
                                      " dropped, " + speedText(last, fix) + " to the fixes after it");
            ++result.droppedFixes;
            result.kept.back() = fix;
            ++i;
        } else {
            result.warnings.push_back("GPS jump at " + formatTrackTime(fix.timeUtcUs) + ", " +
                                      speedText(last, fix) + ", does not return within " +
                                      std::to_string(static_cast<int>(options.maxGlitchS)) +
                                      " s: kept; check the log");
            result.kept.push_back(fix);
            ++i;
        }
    }
    return result;
}

}  // namespace spectramap
