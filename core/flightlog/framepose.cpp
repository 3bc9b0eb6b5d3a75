#include "flightlog/framepose.h"

#include <cmath>

#include "util/error.h"

namespace spectramap {

const char* angleSourceName(AngleSource source) {
    switch (source) {
        case AngleSource::Body:
            return "body attitude";
        case AngleSource::Gimbal:
            return "gimbal";
        case AngleSource::Level:
            return "level (heading only)";
    }
    return "?";
}

std::int64_t frameUtcUs(std::int64_t cameraTimeUs, double timeOffsetS) {
    return cameraTimeUs + static_cast<std::int64_t>(std::llround(timeOffsetS * 1e6));
}

FramePoseResult poseForFrame(const FlightTrack& track, std::int64_t utcUs, const CameraMounting& mounting) {
    FramePoseResult result;
    const TrackLookup lookup = track.lookup(utcUs);
    if (!lookup.covered()) {
        result.reason = lookup.reason;
        return result;
    }
    const TrackState& s = *lookup.state;
    result.pose.latitudeDeg = s.latitudeDeg;
    result.pose.longitudeDeg = s.longitudeDeg;
    result.altitudeMslM = s.altitudeMslM;
    result.heightAboveTakeoffM = s.heightAboveTakeoffM;
    result.headingSource = s.headingSource;
    if (!s.headingNote.empty()) result.notes.push_back(s.headingNote);

    CameraAngles angles;
    if (s.gimbal && mounting.useGimbal) {
        // A gimbal without yaw turns with the body: the body's heading.
        angles = cameraAnglesOnGimbal(s.gimbal->yawDeg.value_or(s.headingDeg), s.gimbal->pitchDeg,
                                      s.gimbal->rollDeg, mounting);
        result.angleSource = AngleSource::Gimbal;
        if (s.gimbal->yawDeg) result.headingSource = HeadingSource::Gimbal;
    } else if (s.attitude) {
        angles = cameraAnglesOnBody(*s.attitude, mounting);
        result.angleSource = AngleSource::Body;
    } else {
        angles = cameraAnglesOnBody(attitudeFromEuler(s.headingDeg, 0, 0), mounting);
        result.angleSource = AngleSource::Level;
    }
    result.pose.headingDeg = angles.headingDeg;
    result.pose.pitchDeg = angles.pitchDeg;
    result.pose.rollDeg = angles.rollDeg;
    result.ok = true;
    return result;
}

namespace {

// The left-out frames, one line each; a wrong log leaves out thousands: the first ones tell why.
std::string leftOutListing(const std::vector<LeftOutFrame>& leftOut, std::size_t listed) {
    std::string text;
    for (std::size_t i = 0; i < leftOut.size() && i < listed; ++i)
        text += "\n  frame " + leftOut[i].id + ": " + leftOut[i].reason;
    if (leftOut.size() > listed) text += "\n  ... and " + std::to_string(leftOut.size() - listed) + " more";
    return text;
}

constexpr std::size_t kListedInErrors = 20;

}  // namespace

std::string describeFramePoses(const FramePoseSet& set) {
    std::string text =
        std::to_string(set.kept.size()) + (set.kept.size() == 1 ? " frame" : " frames") + " kept";
    if (set.leftOut.empty()) return text + ", none left out";
    return text + ", " + std::to_string(set.leftOut.size()) +
           " left out:" + leftOutListing(set.leftOut, set.leftOut.size());
}

FramePoseSet poseFrames(const FlightTrack& track, const std::vector<FrameTime>& frames, double timeOffsetS,
                        const CameraMounting& mounting, const FramePosePolicy& policy) {
    FramePoseSet set;
    for (const FrameTime& frame : frames) {
        const std::int64_t utcUs = frameUtcUs(frame.cameraTimeUs, timeOffsetS);
        FramePoseResult result = poseForFrame(track, utcUs, mounting);
        if (!result.ok) {
            set.leftOut.push_back({frame.id, utcUs, result.reason});
            continue;
        }
        for (const std::string& note : result.notes) set.notes.push_back("frame " + frame.id + ": " + note);
        set.kept.push_back({frame.id, utcUs, std::move(result)});
    }
    if (policy.strict && !set.leftOut.empty())
        throw Error(std::to_string(set.leftOut.size()) + " of " + std::to_string(frames.size()) +
                    " frames are not covered by the flight log (--strict):" +
                    leftOutListing(set.leftOut, kListedInErrors));
    if (!frames.empty() && set.kept.empty())
        throw Error("the flight log covers none of the " + std::to_string(frames.size()) +
                    " frames (wrong log or time offset?):" + leftOutListing(set.leftOut, kListedInErrors));
    return set;
}

}  // namespace spectramap
