#pragma once
// The flight log as a function of GPS (UTC) time: where the drone was, how it was turned, where its gimbal
// pointed, at any time the log covers.
//
// Positions interpolate linearly in metres (the UTM zone of the first fix, so a straight leg stays straight
// and a degree of longitude is not a degree of latitude), attitudes by quaternion slerp along the shorter
// path, headings and gimbal angles along the shorter arc (359 -> 1 passes 0). A time before the first
// sample, after the last, or inside a gap longer than the limit is not covered, with the reason.
//
// Heading, in order: the attitude's yaw; the log's heading samples; else the course over ground (a named
// warning: wind crabs the drone, so the course is not where its nose points), kept from the last good
// course while the drone hovers.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flightlog/flightlog.h"
#include "flightlog/trackglitches.h"
#include "geo/utmzone.h"

namespace spectramap {

struct TrackOptions {
    // Positions: GPS logs at 5-10 Hz; 1 s is 5-10 missing fixes, over which a straight interpolation is still
    // within decimetres on a survey leg, while a longer gap may hide a turn.
    double maxPositionGapS = 1.0;
    // Attitude, heading and gimbal samples (50-250 Hz in PX4, 10-25 Hz in DataFlash and CSV records).
    double maxAttitudeGapS = 1.0;
    GlitchFilterOptions glitches;  // maxSpeedMps = 60 (see trackglitches.h)
    // Course over ground: the velocity over this window centred on the time (the logged course where the
    // log has one), and only above the speed threshold (below it a hovering drone's GPS noise turns the
    // course at random).
    double courseWindowS = 2.0;
    double minCourseSpeedMps = 1.0;
    // Before the drone first moves there is no course: such times have no heading (not covered) unless
    // this takes the first good course (a drone that climbs and then flies off straight).
    bool firstCourseBeforeMovement = false;
};

// Body (x forward, y right, z down) to local NED, unit.
struct AttitudeQuaternion {
    double w = 1, x = 0, y = 0, z = 0;
};

struct GimbalAngles {
    std::optional<double> yawDeg;  // absolute, clockwise from true north
    double pitchDeg = 0;           // -90 = nadir
    double rollDeg = 0;
};

enum class HeadingSource { Attitude, LoggedHeading, CourseOverGround, Gimbal };
// "attitude", "logged heading", "course over ground", "gimbal yaw"
const char* headingSourceName(HeadingSource source);

struct TrackState {
    std::int64_t timeUtcUs = 0;
    double latitudeDeg = 0;
    double longitudeDeg = 0;
    double altitudeMslM = 0;
    std::optional<double> heightAboveTakeoffM;
    UtmPoint position;                           // in the track's zone
    std::optional<AttitudeQuaternion> attitude;  // where the log has attitudes
    double headingDeg = 0;                       // true north, [0, 360)
    HeadingSource headingSource = HeadingSource::Attitude;
    std::string headingNote;             // e.g. the hover's kept course, empty otherwise
    std::optional<GimbalAngles> gimbal;  // where the log has gimbal angles
};

struct TrackLookup {
    std::optional<TrackState> state;
    std::string reason;  // why not covered ("before the log: ...", "gap of 2.4 s between ... and ...")
    bool covered() const { return state.has_value(); }
};

class FlightTrack {
  public:
    // Drops GPS glitches (named in warnings()). Throws Error for a log without positions.
    explicit FlightTrack(const FlightLog& log, const TrackOptions& options = {});

    TrackLookup lookup(std::int64_t timeUtcUs) const;
    std::optional<TrackState> at(std::int64_t timeUtcUs) const { return lookup(timeUtcUs).state; }
    // The horizontal position alone (the time sync's inner loop): nullopt where positions do not cover it.
    std::optional<UtmPoint> positionAt(std::int64_t timeUtcUs) const;
    // Horizontal velocity (east, north in m/s, grid axes) over the course window centred on the time.
    UtmPoint velocityAt(std::int64_t timeUtcUs) const;

    const UtmZone& zone() const { return zone_; }
    const TrackOptions& options() const { return options_; }
    const std::vector<LogPositionSample>& positions() const { return positions_; }  // glitches removed
    std::int64_t firstUtcUs() const { return positions_.front().timeUtcUs; }
    std::int64_t lastUtcUs() const { return positions_.back().timeUtcUs; }
    bool hasAttitude() const { return !attitudes_.empty(); }
    bool hasLoggedHeading() const { return !headings_.empty(); }
    bool hasGimbal() const { return !gimbal_.empty(); }
    // The log's own warnings, then the track's (glitches, the heading fallback).
    const std::vector<std::string>& warnings() const { return warnings_; }

  private:
    struct Bracket {
        std::size_t index = 0;  // sample at or before the time
        double fraction = 0;    // towards index + 1
    };
    // Where the time falls among sorted sample times, or (into *reason, where given: the time sync asks
    // thousands of times and needs no text) the reason it is not covered.
    template <typename Sample>
    static std::optional<Bracket> bracket(const std::vector<Sample>& samples, std::int64_t timeUtcUs,
                                          double maxGapS, const std::string& what, std::string* reason);
    bool courseAt(std::int64_t timeUtcUs, std::size_t index, TrackState& state, std::string& reason) const;

    TrackOptions options_;
    UtmZone zone_;
    std::vector<LogPositionSample> positions_;
    std::vector<UtmPoint> grid_;        // positions_ in zone_
    std::vector<double> courseDeg_;     // per position sample, true north
    std::vector<double> speedMps_;      // per position sample, horizontal
    std::vector<long> lastGoodCourse_;  // per position sample: the latest sample <= it above the threshold
    long firstGoodCourse_ = -1;
    std::vector<LogAttitudeSample> attitudes_;
    std::vector<LogHeadingSample> headings_;
    std::vector<LogGimbalSample> gimbal_;
    std::vector<std::string> warnings_;
};

}  // namespace spectramap
