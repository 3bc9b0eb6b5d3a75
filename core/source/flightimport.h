#pragma once
// `flight import`: a folder of frames whose telemetry.csv holds only the camera's time (and, where the camera
// has a GPS, its fixes), plus the drone's flight log, into a Flight with every frame's pose from the log.
//
// The camera clock's offset to GPS time is given or estimated from the camera's fixes against the track
// (flightlog/timesync.h); each frame's position and attitude come from the track at its GPS time, turned by
// the camera's mounting (flightlog/framepose.h). Without terrain the ground is flat at the take-off
// elevation: heightAboveGroundM is the one place that says so.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "flightlog/flightlogreader.h"
#include "flightlog/framepose.h"
#include "flightlog/timesync.h"
#include "geo/terrain.h"
#include "source/camerarecord.h"
#include "source/flight.h"

namespace spectramap {

struct FlightImportOptions {
    LogReadOptions log;                 // --log-columns
    std::optional<double> timeOffsetS;  // --time-offset-s; unset: estimated
    double timeOffsetSearchS = 30;      // --time-offset-search-s: offsets tried are +- this
    double maxGapS = 1;                 // --max-gap-s: a frame in a longer gap of the log is left out
    bool strict = false;                // --strict: a frame left out is an error
    CameraMounting mounting;            // --boresight, --no-gimbal
    std::optional<double> fovDeg;       // --camera-fov-deg, for rows of the telemetry without fov_deg
    // Where the flight will be written: cube paths are written relative to its folder.
    std::filesystem::path flightFile;
    // --dem: the terrain (any GDAL raster, any CRS). Each frame's height above ground is then its altitude
    // above sea level minus the terrain under the camera, and the flight names the DEM (relative to it), so
    // processing georeferences on the terrain. Empty: flat ground at the take-off elevation.
    std::filesystem::path demPath;
};

struct FlightImport {
    Flight flight;  // poses from the log, frame times on GPS time, with its import record
    std::string logFormat;
    TimeOffsetEstimate timeOffset;
    FramePoseSet poses;  // kept and left out (left out also for being at or below the take-off height)
    std::int64_t trackStartUtcUs = 0, trackEndUtcUs = 0;
    double trackLengthM = 0;  // horizontal, along the log's positions
    // The log's positions (glitches removed): the track the workstation's Import Flight dialog draws.
    std::vector<LogPositionSample> trackPositions;
    std::vector<std::string> warnings;  // the log's and the track's
};

// Flat ground at the take-off elevation: the log's height above take-off where it has one, else the altitude
// above sea level minus the take-off's (the log's first fix).
double heightAboveGroundM(const FramePoseResult& pose, double takeoffAltitudeMslM);
// Over terrain: the altitude above sea level minus the terrain under the camera; nullopt where the terrain
// has no height there.
std::optional<double> heightAboveGroundM(const FramePoseResult& pose, const Terrain& terrain,
                                         const UtmZone& zone);

// The import of a camera record (source/camerarecord.h) however it was read: recordFile names it in errors,
// and its frames' relative cubes are relative to framesDir. Throws Error naming the file: log unreadable, no
// camera fixes and no offset given, the offset not estimable (the estimator's reason, and to give
// --time-offset-s), no frame covered, a frame left out under strict.
FlightImport importFlight(const CameraRecord& record, const std::filesystem::path& recordFile,
                          const std::filesystem::path& framesDir, const std::filesystem::path& logPath,
                          const FlightImportOptions& options);
// framesDir holds telemetry.csv (source/telemetrycsv.h's camera record) and the cubes; as above, and the
// telemetry's errors.
FlightImport importFlight(const std::filesystem::path& framesDir, const std::filesystem::path& logPath,
                          const FlightImportOptions& options);

// "2024-04-18T16:29:45.000Z - 2024-04-18T16:31:10.000Z (85.0 s), 412.3 m long" for the import to print.
std::string describeTrack(const FlightImport& import);

}  // namespace spectramap
