#pragma once
// A folder of cubes with a telemetry table beside them (what many drone set-ups write instead of a flight
// file), read as a Flight. The file is `telemetry.csv` in the folder: comma-separated, a header row naming
// the columns (any order, each once, extra columns ignored, '#' lines skipped), one row per frame with
// exactly the header's number of cells:
//
//   cube,time_utc,latitude_deg,longitude_deg,altitude_m,height_agl_m,heading_deg[,fov_deg][,id][,integration_ms]
//   frame_000.img,2024-04-18T16:30:00.000Z,30.63,-96.48,130,40,0,35,0
//
// `cube` is relative to the folder (or absolute); `time_utc` is ISO-8601 with a zone, rows in time order;
// numbers are whole cells with a decimal point: latitude_deg in [-90, 90], longitude_deg in [-180, 180],
// height_agl_m > 0, heading_deg clockwise from north in [-180, 360] (0..360 and -180..180 both occur),
// fov_deg in (0, 180); `fov_deg` may be left out when the caller gives a field of view; `id` is a whole
// number, unique, default the row number from 0; `integration_ms`, the exposure time, > 0 (optional). The
// camera's size and bands come from the first cube's header, and so does what the values are where the
// header says (source/headerradiometry.h; else unknown). The result is validated like a flight file
// (every cube exists).
#include <filesystem>
#include <optional>
#include <vector>

#include "source/camerarecord.h"
#include "source/flight.h"

namespace spectramap {

inline constexpr const char* kTelemetryFileName = "telemetry.csv";

// csvPath is the table; fovDeg is used for rows without fov_deg. Throws Error("<csv>: line N: ...") naming
// the column.
Flight loadTelemetryCsv(const std::filesystem::path& csvPath, std::optional<double> fovDeg = std::nullopt);

// The camera's own record, for `flight import` (the poses come from the drone's log): only `cube` and
// `time_utc` (the camera's clock, which may be off GPS time) are required; `latitude_deg`, `longitude_deg`
// (and `altitude_m`) where the camera has a GPS, like the Cuvis record: both or neither per row;
// `height_agl_m` and `heading_deg` are ignored. The frames' poses hold the camera's fix (0 without one);
// camera holds the first cube's size and bands and the field of view.
CameraRecord loadCameraTelemetryCsv(const std::filesystem::path& csvPath,
                                    std::optional<double> fovDeg = std::nullopt);

}  // namespace spectramap
