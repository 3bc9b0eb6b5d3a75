#pragma once
// What a drone's flight controller logged, in one form whatever wrote it (PX4 ULog, ArduPilot DataFlash, a
// CSV flight record): time-stamped positions, attitudes and gimbal angles on GPS (UTC) time. The readers
// below fill it; the track (interpolation, time sync) and the flight import read it and never see the file
// format.
//
// Times are UTC in microseconds since the Unix epoch. A log whose clock is not yet tied to UTC (no GPS fix)
// has its samples' UTC times from the first fix's offset between the controller's boot clock and UTC.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace spectramap {

// One position fix (GPS, or the controller's fused global position).
struct LogPositionSample {
    std::int64_t timeUtcUs = 0;
    double latitudeDeg = 0;
    double longitudeDeg = 0;
    double altitudeMslM = 0;                    // above mean sea level
    std::optional<double> heightAboveTakeoffM;  // where the log has it (PX4 local z, DJI height)
    std::optional<double> courseDeg;            // course over ground, clockwise from true north
    std::optional<double> groundSpeedMps;
};

// The vehicle's attitude: body (x forward, y right, z down) to local NED, as a unit quaternion (w, x, y, z),
// the convention of PX4's vehicle_attitude.q and ArduPilot's ATT (from roll/pitch/yaw).
struct LogAttitudeSample {
    std::int64_t timeUtcUs = 0;
    double qw = 1, qx = 0, qy = 0, qz = 0;
};

// A heading alone (a CSV record's compass heading with no attitude), clockwise from true north.
struct LogHeadingSample {
    std::int64_t timeUtcUs = 0;
    double headingDeg = 0;
};

// A gimbal's angles where the log has them: yaw clockwise from true north, pitch negative down (-90 = nadir),
// roll positive right, in degrees (the DJI record's and the gimbal messages' convention).
struct LogGimbalSample {
    std::int64_t timeUtcUs = 0;
    std::optional<double> yawDeg;
    double pitchDeg = 0;
    double rollDeg = 0;
};

struct FlightLog {
    std::string path;    // the file read
    std::string format;  // "PX4 ULog", "ArduPilot DataFlash", "CSV", "DJI flight record CSV"
    std::vector<LogPositionSample> positions;  // ascending time
    std::vector<LogAttitudeSample> attitudes;  // ascending time
    std::vector<LogHeadingSample> headings;    // ascending time (only where there is no attitude)
    std::vector<LogGimbalSample> gimbal;       // ascending time
    std::vector<std::string> warnings;         // named, for the user: dropped samples, glitches, gaps

    bool empty() const { return positions.empty(); }
    std::int64_t firstUtcUs() const { return positions.empty() ? 0 : positions.front().timeUtcUs; }
    std::int64_t lastUtcUs() const { return positions.empty() ? 0 : positions.back().timeUtcUs; }
};

}  // namespace spectramap
