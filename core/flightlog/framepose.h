#pragma once
// Each frame's pose from the track: its camera-clock time plus the time offset is GPS time, the track gives
// position and attitude there, the mounting turns the attitude into the camera's heading, pitch and roll.
// Frames the track does not cover are left out by id with the reason, or, with strict, are an error.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flightlog/cameramounting.h"
#include "flightlog/flighttrack.h"
#include "geo/cameramodel.h"

namespace spectramap {

enum class AngleSource { Body, Gimbal, Level };   // Level: no attitude, only a heading (pitch and roll 0)
const char* angleSourceName(AngleSource source);  // "body attitude", "gimbal", "level (heading only)"

struct FramePoseResult {
    bool ok = false;
    std::string reason;  // why not, when !ok
    // latitude, longitude, heading, pitch, roll; heightAglM is 0: the caller sets it from the terrain
    // (altitudeMslM minus the ground under the camera) or from heightAboveTakeoffM over flat ground.
    CameraPose pose;
    double altitudeMslM = 0;
    std::optional<double> heightAboveTakeoffM;
    HeadingSource headingSource = HeadingSource::Attitude;
    AngleSource angleSource = AngleSource::Body;
    std::vector<std::string> notes;  // e.g. a hover's kept course
};

FramePoseResult poseForFrame(const FlightTrack& track, std::int64_t frameUtcUs,
                             const CameraMounting& mounting);

// Camera clock + offset = GPS time, rounded to the microsecond.
std::int64_t frameUtcUs(std::int64_t cameraTimeUs, double timeOffsetS);

struct FrameTime {
    std::string id;
    std::int64_t cameraTimeUs = 0;
};

struct PosedFrame {
    std::string id;
    std::int64_t utcUs = 0;
    FramePoseResult result;
};

struct LeftOutFrame {
    std::string id;
    std::int64_t utcUs = 0;
    std::string reason;
};

struct FramePoseSet {
    std::vector<PosedFrame> kept;  // in the frames' order
    std::vector<LeftOutFrame> leftOut;
    std::vector<std::string> notes;  // "frame 12: hovering (0.3 m/s): course over ground kept from ..."
};

struct FramePosePolicy {
    bool strict = false;  // --strict: a frame the track does not cover is an error, not left out
};

// "118 frames kept, 2 left out:" then one line per left-out frame ("  frame f3: after the log: ..."), for the
// import to print.
std::string describeFramePoses(const FramePoseSet& set);

// Poses every frame. Throws Error naming every left-out frame and its reason under strict, and when no
// frame is kept at all (the log does not cover the frames: a wrong log or time offset).
FramePoseSet poseFrames(const FlightTrack& track, const std::vector<FrameTime>& frames, double timeOffsetS,
                        const CameraMounting& mounting, const FramePosePolicy& policy = {});

}  // namespace spectramap
