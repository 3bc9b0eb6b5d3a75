#include "flightlog/flighttrack.h"

#include <algorithm>
#include <cmath>

#include "flightlog/angles.h"
#include "util/error.h"

namespace spectramap {

namespace {

std::string secondsText(double seconds) {
    return formatTrackNumber("%.3g s", seconds);
}

double secondsBetween(std::int64_t aUs, std::int64_t bUs) {
    return static_cast<double>(bUs - aUs) * 1e-6;
}

AttitudeQuaternion normalised(double w, double x, double y, double z) {
    const double n = std::sqrt(w * w + x * x + y * y + z * z);
    return {w / n, x / n, y / n, z / n};
}

// Shortest-path slerp of unit quaternions (q and -q are one rotation: take the nearer).
AttitudeQuaternion slerp(AttitudeQuaternion a, AttitudeQuaternion b, double f) {
    double dot = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    if (dot < 0) {
        b = {-b.w, -b.x, -b.y, -b.z};
        dot = -dot;
    }
    double wa = 1 - f, wb = f;
    if (dot < 0.9995) {  // else nearly equal: linear, then normalised, avoids 0/0
        const double theta = std::acos(std::min(1.0, dot));
        wa = std::sin((1 - f) * theta) / std::sin(theta);
        wb = std::sin(f * theta) / std::sin(theta);
    }
    return normalised(wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z);
}

// Yaw of a body -> NED quaternion (ZYX Euler), clockwise from north, [0, 360).
double yawDeg(const AttitudeQuaternion& q) {
    return wrap360Deg(std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z)) *
                      kTrackRadToDeg);
}

UtmPoint lerp(const UtmPoint& a, const UtmPoint& b, double f) {
    return {a.eastingM + f * (b.eastingM - a.eastingM), a.northingM + f * (b.northingM - a.northingM)};
}

// Samples out of time order would break the binary search: sorted, with a warning.
template <typename Sample>
void sortByTime(std::vector<Sample>& samples, const char* what, std::vector<std::string>& warnings) {
    auto earlier = [](const Sample& a, const Sample& b) { return a.timeUtcUs < b.timeUtcUs; };
    if (std::is_sorted(samples.begin(), samples.end(), earlier)) return;
    std::stable_sort(samples.begin(), samples.end(), earlier);
    warnings.push_back(std::string(what) + " samples out of time order: sorted");
}

}  // namespace

const char* headingSourceName(HeadingSource source) {
    switch (source) {
        case HeadingSource::Attitude:
            return "attitude";
        case HeadingSource::LoggedHeading:
            return "logged heading";
        case HeadingSource::CourseOverGround:
            return "course over ground";
        case HeadingSource::Gimbal:
            return "gimbal yaw";
    }
    return "?";
}

FlightTrack::FlightTrack(const FlightLog& log, const TrackOptions& options)
    : options_(options), headings_(log.headings), gimbal_(log.gimbal), warnings_(log.warnings) {
    const std::string name = log.path.empty() ? std::string("flight log") : log.path;
    if (log.positions.empty()) throw Error(name + ": the log has no position fixes");
    // A reader passes on what the file holds; a fix without finite coordinates would poison the
    // interpolation (and the glitch filter's distances), so it goes here, by name.
    std::vector<LogPositionSample> valid;
    valid.reserve(log.positions.size());
    auto dropNonFinite = [](std::optional<double>& value) {
        if (value && !std::isfinite(*value)) value.reset();
    };
    for (LogPositionSample p : log.positions) {
        if (!(std::isfinite(p.altitudeMslM) && p.latitudeDeg >= -80 && p.latitudeDeg <= 84 &&
              p.longitudeDeg >= -180 && p.longitudeDeg <= 180))
            continue;
        // The optional fields go alone: the fix is still good.
        dropNonFinite(p.heightAboveTakeoffM);
        dropNonFinite(p.courseDeg);
        dropNonFinite(p.groundSpeedMps);
        valid.push_back(p);
    }
    if (valid.empty()) throw Error(name + ": the log has no position fix with valid coordinates");
    if (valid.size() < log.positions.size())
        warnings_.push_back(std::to_string(log.positions.size() - valid.size()) +
                            " position fixes without valid coordinates (latitude -80..84, longitude "
                            "-180..180, a finite altitude) dropped");
    GlitchFilterResult filtered = dropGpsGlitches(valid, options.glitches);
    positions_ = std::move(filtered.kept);
    warnings_.insert(warnings_.end(), filtered.warnings.begin(), filtered.warnings.end());
    zone_ = UtmZone::forPoint(positions_.front().latitudeDeg, positions_.front().longitudeDeg);
    grid_.reserve(positions_.size());
    for (const LogPositionSample& p : positions_)
        grid_.push_back(zone_.forward(p.latitudeDeg, p.longitudeDeg));

    int badAttitudes = 0;
    for (const LogAttitudeSample& a : log.attitudes) {
        const double n = std::sqrt(a.qw * a.qw + a.qx * a.qx + a.qy * a.qy + a.qz * a.qz);
        if (!std::isfinite(n) || n < 1e-6) {
            ++badAttitudes;
            continue;
        }
        attitudes_.push_back({a.timeUtcUs, a.qw / n, a.qx / n, a.qy / n, a.qz / n});
    }
    const auto badHeadings =
        std::erase_if(headings_, [](const LogHeadingSample& h) { return !std::isfinite(h.headingDeg); });
    const auto badGimbal = std::erase_if(gimbal_, [](const LogGimbalSample& g) {
        return !std::isfinite(g.pitchDeg) || !std::isfinite(g.rollDeg) ||
               (g.yawDeg && !std::isfinite(*g.yawDeg));
    });
    if (badHeadings > 0)
        warnings_.push_back(std::to_string(badHeadings) + " heading samples that are not numbers dropped");
    if (badGimbal > 0)
        warnings_.push_back(std::to_string(badGimbal) + " gimbal samples that are not numbers dropped");
    sortByTime(attitudes_, "attitude", warnings_);
    sortByTime(headings_, "heading", warnings_);
    sortByTime(gimbal_, "gimbal", warnings_);
    if (badAttitudes > 0)
        warnings_.push_back(std::to_string(badAttitudes) +
                            " attitude samples without a valid quaternion dropped");

    // Course over ground per fix: the logged course where there is one, else the velocity over the window.
    courseDeg_.resize(positions_.size());
    speedMps_.resize(positions_.size());
    lastGoodCourse_.resize(positions_.size());
    long lastGood = -1;
    for (std::size_t i = 0; i < positions_.size(); ++i) {
        const LogPositionSample& p = positions_[i];
        if (p.courseDeg && p.groundSpeedMps) {
            courseDeg_[i] = wrap360Deg(*p.courseDeg);
            speedMps_[i] = *p.groundSpeedMps;
        } else {
            const UtmPoint v = velocityAt(p.timeUtcUs);
            double gammaDeg = 0;
            zone_.forward(p.latitudeDeg, p.longitudeDeg, &gammaDeg);
            courseDeg_[i] = wrap360Deg(std::atan2(v.eastingM, v.northingM) * kTrackRadToDeg + gammaDeg);
            speedMps_[i] = std::hypot(v.eastingM, v.northingM);
        }
        if (speedMps_[i] >= options_.minCourseSpeedMps) {
            lastGood = static_cast<long>(i);
            if (firstGoodCourse_ < 0) firstGoodCourse_ = lastGood;
        }
        lastGoodCourse_[i] = lastGood;
    }
    if (attitudes_.empty() && headings_.empty())
        warnings_.push_back("no yaw in the log: heading from course over ground; wind crab is not corrected");
    else if (attitudes_.empty() && gimbal_.empty())
        warnings_.push_back("no attitude in the log: the drone is taken as level (pitch and roll 0)");
}

template <typename Sample>
std::optional<FlightTrack::Bracket> FlightTrack::bracket(const std::vector<Sample>& samples,
                                                         std::int64_t timeUtcUs, double maxGapS,
                                                         const std::string& what, std::string* reason) {
    const std::int64_t first = samples.front().timeUtcUs, last = samples.back().timeUtcUs;
    if (timeUtcUs < first) {
        if (reason)
            *reason = "before the log: " + secondsText(secondsBetween(timeUtcUs, first)) +
                      " before its first " + what + " at " + formatTrackTime(first);
        return std::nullopt;
    }
    if (timeUtcUs > last) {
        if (reason)
            *reason = std::string("after the log: ") + secondsText(secondsBetween(last, timeUtcUs)) +
                      " after its last " + what + " at " + formatTrackTime(last);
        return std::nullopt;
    }
    const auto after = std::upper_bound(samples.begin(), samples.end(), timeUtcUs,
                                        [](std::int64_t t, const Sample& s) { return t < s.timeUtcUs; });
    const std::size_t index = static_cast<std::size_t>(after - samples.begin()) - 1;
    if (index + 1 >= samples.size() || samples[index].timeUtcUs == timeUtcUs) return Bracket{index, 0.0};
    const double gapS = secondsBetween(samples[index].timeUtcUs, samples[index + 1].timeUtcUs);
    if (gapS > maxGapS) {
        if (reason)
            *reason = std::string("in a gap of ") + secondsText(gapS) + " between " + what +
                      (what.back() == 'x' ? "es" : "s") + " at " + formatTrackTime(samples[index].timeUtcUs) +
                      " and " + formatTrackTime(samples[index + 1].timeUtcUs) + " (limit " +
                      secondsText(maxGapS) + ")";
        return std::nullopt;
    }
    return Bracket{index, secondsBetween(samples[index].timeUtcUs, timeUtcUs) / gapS};
}

std::optional<UtmPoint> FlightTrack::positionAt(std::int64_t timeUtcUs) const {
    const auto b = bracket(positions_, timeUtcUs, options_.maxPositionGapS, "fix", nullptr);
    if (!b) return std::nullopt;
    if (b->fraction == 0) return grid_[b->index];
    return lerp(grid_[b->index], grid_[b->index + 1], b->fraction);
}

UtmPoint FlightTrack::velocityAt(std::int64_t timeUtcUs) const {
    // Interpolated across gaps on purpose: a course needs only a direction.
    auto pointAt = [this](std::int64_t t) {
        const auto after =
            std::upper_bound(positions_.begin(), positions_.end(), t,
                             [](std::int64_t v, const LogPositionSample& s) { return v < s.timeUtcUs; });
        if (after == positions_.begin()) return grid_.front();
        if (after == positions_.end()) return grid_.back();
        const std::size_t i = static_cast<std::size_t>(after - positions_.begin()) - 1;
        return lerp(grid_[i], grid_[i + 1],
                    secondsBetween(positions_[i].timeUtcUs, t) /
                        secondsBetween(positions_[i].timeUtcUs, positions_[i + 1].timeUtcUs));
    };
    const auto halfUs = static_cast<std::int64_t>(std::llround(options_.courseWindowS * 0.5e6));
    const std::int64_t t0 = std::max(firstUtcUs(), timeUtcUs - halfUs);
    const std::int64_t t1 = std::min(lastUtcUs(), timeUtcUs + halfUs);
    if (t1 <= t0) return {0, 0};
    const UtmPoint a = pointAt(t0), b = pointAt(t1);
    const double dtS = secondsBetween(t0, t1);
    return {(b.eastingM - a.eastingM) / dtS, (b.northingM - a.northingM) / dtS};
}

bool FlightTrack::courseAt(std::int64_t timeUtcUs, std::size_t index, TrackState& state,
                           std::string& reason) const {
    state.headingSource = HeadingSource::CourseOverGround;
    const LogPositionSample& p = positions_[index];
    double speedMps = 0, courseDeg = 0;
    if (p.courseDeg && p.groundSpeedMps) {
        const std::size_t next = std::min(index + 1, positions_.size() - 1);
        const LogPositionSample& q = positions_[next];
        const double f =
            next == index ? 0.0
                          : secondsBetween(p.timeUtcUs, timeUtcUs) / secondsBetween(p.timeUtcUs, q.timeUtcUs);
        const bool bothLogged = q.courseDeg && q.groundSpeedMps;
        speedMps =
            bothLogged ? *p.groundSpeedMps + f * (*q.groundSpeedMps - *p.groundSpeedMps) : *p.groundSpeedMps;
        courseDeg =
            bothLogged ? interpolateHeadingDeg(*p.courseDeg, *q.courseDeg, f) : wrap360Deg(*p.courseDeg);
    } else {
        const UtmPoint v = velocityAt(timeUtcUs);
        double gammaDeg = 0;
        zone_.forward(state.latitudeDeg, state.longitudeDeg, &gammaDeg);
        speedMps = std::hypot(v.eastingM, v.northingM);
        courseDeg = wrap360Deg(std::atan2(v.eastingM, v.northingM) * kTrackRadToDeg + gammaDeg);
    }
    const std::string speed = formatTrackNumber("%.2f m/s", speedMps);
    if (speedMps >= options_.minCourseSpeedMps) {
        state.headingDeg = courseDeg;
        return true;
    }
    const long good = lastGoodCourse_[index];
    if (good >= 0) {
        state.headingDeg = courseDeg_[static_cast<std::size_t>(good)];
        state.headingNote = std::string("hovering (") + speed + "): course over ground kept from " +
                            formatTrackTime(positions_[static_cast<std::size_t>(good)].timeUtcUs);
        return true;
    }
    if (options_.firstCourseBeforeMovement && firstGoodCourse_ >= 0) {
        state.headingDeg = courseDeg_[static_cast<std::size_t>(firstGoodCourse_)];
        state.headingNote = std::string("before the first movement (") + speed +
                            "): the first course over ground, at " +
                            formatTrackTime(positions_[static_cast<std::size_t>(firstGoodCourse_)].timeUtcUs);
        return true;
    }
    const std::string threshold = formatTrackNumber("%.2g m/s", options_.minCourseSpeedMps);
    reason = std::string("no heading: no yaw in the log and the drone has not yet moved (") + speed +
             "; a course over ground needs " + threshold + ")";
    return false;
}

TrackLookup FlightTrack::lookup(std::int64_t timeUtcUs) const {
    TrackLookup result;
    const auto pb = bracket(positions_, timeUtcUs, options_.maxPositionGapS, "fix", &result.reason);
    if (!pb) return result;
    TrackState state;
    state.timeUtcUs = timeUtcUs;
    const std::size_t i = pb->index;
    const double f = pb->fraction;
    const LogPositionSample& a = positions_[i];
    const LogPositionSample& b = positions_[std::min(i + 1, positions_.size() - 1)];
    state.position = f == 0 ? grid_[i] : lerp(grid_[i], grid_[i + 1], f);
    zone_.reverse(state.position, state.latitudeDeg, state.longitudeDeg);
    state.altitudeMslM = a.altitudeMslM + f * (b.altitudeMslM - a.altitudeMslM);
    if (f == 0)
        state.heightAboveTakeoffM = a.heightAboveTakeoffM;
    else if (a.heightAboveTakeoffM && b.heightAboveTakeoffM)
        state.heightAboveTakeoffM =
            *a.heightAboveTakeoffM + f * (*b.heightAboveTakeoffM - *a.heightAboveTakeoffM);

    std::string reason;
    if (!attitudes_.empty()) {
        const auto ab = bracket(attitudes_, timeUtcUs, options_.maxAttitudeGapS, "attitude", &reason);
        if (!ab) {
            result.reason = "attitude " + reason;
            return result;
        }
        const LogAttitudeSample& qa = attitudes_[ab->index];
        const LogAttitudeSample& qb = attitudes_[std::min(ab->index + 1, attitudes_.size() - 1)];
        state.attitude = slerp({qa.qw, qa.qx, qa.qy, qa.qz}, {qb.qw, qb.qx, qb.qy, qb.qz}, ab->fraction);
        state.headingDeg = yawDeg(*state.attitude);
        state.headingSource = HeadingSource::Attitude;
    } else if (!headings_.empty()) {
        const auto hb = bracket(headings_, timeUtcUs, options_.maxAttitudeGapS, "heading", &reason);
        if (!hb) {
            result.reason = "heading " + reason;
            return result;
        }
        const double ha = headings_[hb->index].headingDeg;
        const double hbDeg = headings_[std::min(hb->index + 1, headings_.size() - 1)].headingDeg;
        state.headingDeg = interpolateHeadingDeg(ha, hbDeg, hb->fraction);
        state.headingSource = HeadingSource::LoggedHeading;
    } else if (!courseAt(timeUtcUs, i, state, result.reason)) {
        return result;
    }

    if (!gimbal_.empty()) {
        const auto gb = bracket(gimbal_, timeUtcUs, options_.maxAttitudeGapS, "gimbal sample", &reason);
        if (!gb) {
            result.reason = "gimbal " + reason;
            return result;
        }
        const LogGimbalSample& ga = gimbal_[gb->index];
        const LogGimbalSample& gbS = gimbal_[std::min(gb->index + 1, gimbal_.size() - 1)];
        GimbalAngles g;
        g.pitchDeg = interpolateSignedAngleDeg(ga.pitchDeg, gbS.pitchDeg, gb->fraction);
        g.rollDeg = interpolateSignedAngleDeg(ga.rollDeg, gbS.rollDeg, gb->fraction);
        if (gb->fraction == 0)
            g.yawDeg = ga.yawDeg ? std::optional<double>(wrap360Deg(*ga.yawDeg)) : std::nullopt;
        else if (ga.yawDeg && gbS.yawDeg)
            g.yawDeg = interpolateHeadingDeg(*ga.yawDeg, *gbS.yawDeg, gb->fraction);
        state.gimbal = g;
    }
    result.state = std::move(state);
    return result;
}

}  // namespace spectramap
