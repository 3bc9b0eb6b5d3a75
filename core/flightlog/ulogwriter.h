#pragma once
// Writes a FlightLog as a PX4 ULog (the current message versions: sensor_gps with degrees as doubles,
// vehicle_attitude quaternions), the way PX4's logger lays it out, so the demo and the tests can hand the
// importer the file a PX4 drone brings home.
#include <filesystem>
#include <string>

#include "flightlog/flightlog.h"

namespace spectramap {

// The log's bytes: positions as 3D fixes with time_utc_usec, attitudes as vehicle_attitude, on a boot clock
// that starts 1 s before the first sample.
std::string ulogBytes(const FlightLog& log);
// ulogBytes written atomically; Error naming the file when it cannot be written.
void writeULog(const FlightLog& log, const std::filesystem::path& path);

}  // namespace spectramap
