#pragma once
// What a field team brings home besides the cubes, made from a demo flight's true poses: the drone's flight
// log and the camera's own record (time and GPS only, like the Cuvis SDK's GPS record), on a camera clock
// that runs behind GPS time. `demo-data --terrain` writes them, and the flight-import tests build their case
// from them (tests/support/importcase.h).
#include <filesystem>
#include <optional>

#include "flightlog/flightlog.h"
#include "source/flight.h"

namespace spectramap {

// The drone's log of a track that passes through every frame's pose: take-off on the ground 50 m before the
// first frame, climb, straight legs 1 s either side of each line's ends, turns between the lines; positions
// and attitude quaternions (from the headings, level) at 10 Hz and at each frame's time. The take-off's
// altitude: takeoffGroundMslM, or the first frame's altitude minus its height above ground.
FlightLog demoDroneLog(const Flight& flight, std::optional<double> takeoffGroundMslM = std::nullopt);

// The local metres (along the first frame's heading, from it) of the take-off in demoDroneLog.
inline constexpr double kDemoTakeoffBeforeFirstFrameM = 50;

// The camera's record: csv with cube (file name, next to it), time_utc (GPS time - cameraLagS) and the
// camera GPS fix (latitude_deg, longitude_deg, altitude_m); no heading, no height, no field of view. Throws
// Error naming the file.
void writeDemoCameraRecord(const Flight& flight, const std::filesystem::path& csvPath, double cameraLagS);

}  // namespace spectramap
