#pragma once
// A flight: the frames a drone recorded plus where each was taken, as one JSON file beside the cubes.
//
//   {
//     "format": "spectramap-flight",      required, exactly this
//     "version": 2,                       required; newer versions are refused with a message (1 is still
//                                         read; it is written when nothing below needs 2)
//     "name": "RELLIS demo",              optional
//     "camera": {
//       "model": "Cubert Ultris X20 Plus",  optional
//       "widthPx": 410, "heightPx": 410,    required, > 0
//       "bands": 164,                       required, > 0
//       "fovDeg": 35,                       required, 0 < fov < 180, across the image width
//       "fovXDeg": 35, "fovYDeg": 35        optional, when the two axes differ
//       "excludeNm": "350-400,960-1000",    version 2, optional: the camera's bands to leave out of every
//       "useBands": "1-160"                 comparison (as --exclude-nm / --bands), unless a run chooses
//     },                                    its own
//     "frames": [                           required, may be empty
//       { "id": 0,                          required integer, unique
//         "cube": "frames/frame_000.img",   required: the cube's data file, relative to this file's folder
//                                           (or absolute); only a path to a local regular file: GDAL
//                                           virtual file systems (/vsi...), URLs and VRTs are refused
//         "sessionFrame": 12,               version 2, optional: "cube" is a camera's session file (a
//                                           Cuvis .cu3s) and the frame is its measurement 12 (0-based,
//                                           gaps counted), read through the source plugin (sources.cuvis)
//         "timeUtc": "2024-04-18T16:30:00.000Z",  required ISO-8601 with a zone (Z or +hh:mm);
//                                                  frames are in non-decreasing time order
//         "latitudeDeg": 30.63,             required, [-90, 90], WGS 84
//         "longitudeDeg": -96.48,           required, [-180, 180]
//         "altitudeM": 130,                 required, above mean sea level (GPS)
//         "heightAglM": 40,                 required, > 0: height above the ground, what scales the footprint
//         "headingDeg": 0,                  required, clockwise from north; the image top points along it
//         "fovDeg": 35,                     optional, default camera.fovDeg (zoom lenses)
//         "integrationMs": 12.5,            version 2, optional: the exposure (integration) time the frame
//                                           was taken with; required when the calibration scales by it
//         "pitchDeg": 1.2, "rollDeg": -0.4 } version 2, optional, default 0: the camera's tilt from nadir
//                                           (geo/cameramodel.h's CameraPose), from a drone log's attitude
//     ],
//     "truth": "truth.tif",                 optional: ground-truth label raster, relative like "cube"
//     "library": "library.json",            optional: spectral library to classify with
//     "dem": "dem.tif",                     version 2, optional: the terrain (DEM/DSM, any GDAL raster in
//                                           any CRS), relative like "cube": frames are georeferenced on it,
//                                           their height above ground from altitudeM minus the terrain
//                                           (heightAglM, still required, is then not read)
//     "radiometry": {                       version 2, optional: what the cube values are
//     (calibrate/radiometry.h)
//       "cubeValues": "raw",                "raw" (digital numbers), "reflectance" or "unknown" (default)
//       "reflectanceBy": "Cuvis SDK",       optional, with "reflectance": who made the cubes reflectance
//       "calibration": {                    optional, with "raw": raw counts to reflectance, per band b
//         "method": "empirical-line",       "white-reference" or "empirical-line"
//         "referenceIntegrationMs": 10,     optional: frames are scaled by this over their integrationMs
//         "darkDn": [...], "gain": [...], "offset": [...],   one number per band each
//         "rmsResidual": [...],             optional, per band (empirical line)
//         "illumination": [                 optional: the light measured on panels seen in several frames
//           { "frame": 3, "timeUtc": "...", "relative": [...] } ],   per band, 1 = the reference's light
//         "source": "panels.json, dark.img" optional, for people
//       }
//     },
//     "import": {                           version 2, optional, written by `flight import`, for people (not
//       "log": "log.ulg",                   read back): the drone log the poses came from, its format,
//       "logFormat": "PX4 ULog",            the camera clock's offset (camera + offset = GPS time) and how
//       "timeOffsetS": 2.5,                 it was found ("given" or "estimated", with the fit's residual
//       "timeOffsetSource": "estimated",    RMS and one-sigma uncertainty), the camera's mounting and where
//       "timeOffsetResidualRmsM": 0.1,      the height above ground came from ("takeoff": flat ground at the
//       "timeOffsetUncertaintyS": 0.002,    take-off elevation)
//       "mounting": { "boresightYawDeg": 0, "boresightPitchDeg": 0, "boresightRollDeg": 0,
//                     "useGimbal": true },
//       "heightSource": "takeoff" }
//   }
//
// Unknown keys are ignored, so later minor additions do not break older readers. The camera looks straight
// down (nadir); a frame covers 2 h tan(fovX/2) x 2 h tan(fovY/2) metres of flat ground (with a "dem": its
// pixels' rays meet the terrain, geo/framegeoreferencer.h).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/radiometry.h"
#include "geo/pose.h"
#include "util/utctime.h"

namespace spectramap {

inline constexpr int kFlightSchemaVersion = 2;  // the newest read and written
inline constexpr const char* kFlightFormatName = "spectramap-flight";
inline constexpr const char* kFlightFileName = "flight.json";
inline constexpr const char* kSessionFileSuffix = ".cu3s";  // a Cuvis camera session: frames by sessionFrame

struct FlightFrame {
    int id = 0;
    std::filesystem::path cube;  // as written in the file; see Flight::resolve
    // Set: `cube` is a camera session file (a Cuvis .cu3s) and this frame its measurement of that index
    // (source/sessionframes.h reads it).
    std::optional<int> sessionFrame;
    std::int64_t timeUtcMs = 0;  // milliseconds since 1970-01-01T00:00:00Z
    FramePose pose;
    std::optional<double> integrationMs;  // exposure time, when the recording has it
};

// Where an imported flight's poses came from (the "import" block).
struct FlightImportRecord {
    std::string logPath;
    std::string logFormat;
    double timeOffsetS = 0;
    bool timeOffsetEstimated = false;
    double timeOffsetResidualRmsM = 0;  // estimated only
    double timeOffsetUncertaintyS = 0;  // estimated only
    double boresightYawDeg = 0, boresightPitchDeg = 0, boresightRollDeg = 0;
    bool useGimbal = true;
    std::string heightSource = "takeoff";
};

struct Flight {
    std::string name;
    FlightCamera camera;
    std::vector<FlightFrame> frames;
    std::filesystem::path truth;                     // empty when the flight has none
    std::filesystem::path library;                   // empty when the flight has none
    std::filesystem::path dem;                       // the terrain to georeference on; empty: flat ground
    Radiometry radiometry;                           // empty for a version 1 flight
    std::optional<FlightImportRecord> importRecord;  // written, not read back (see "import" above)
    // The flight file this was read from or saved to (empty for one built in memory): relative paths in the
    // flight are relative to its folder.
    std::filesystem::path file;

    // A path from the flight (cube, truth, library, dem) as a usable path: absolute ones as they are,
    // relative ones against the flight file's folder.
    std::filesystem::path resolve(const std::filesystem::path& relative) const;
    std::filesystem::path cubePath(const FlightFrame& frame) const { return resolve(frame.cube); }
    // The frame with this id, or null.
    const FlightFrame* findFrame(int id) const;
};

// Reads and validates a flight. path may be the flight file or a folder holding flight.json. Throws Error
// naming the file (and the frame, for frame problems). Every frame's cube must exist.
Flight loadFlight(const std::filesystem::path& path);
// Validates (except that cube files exist: they may be written afterwards) and writes atomically. Sets
// nothing in flight; the saved file's relative paths are written as they are.
void saveFlight(const Flight& flight, const std::filesystem::path& path);

// The oldest schema version that holds the flight: 1 unless it has radiometry, excluded camera bands, frame
// exposure times, session frames, a DEM, tilted frames or an import record (so older readers, which would
// ignore them, refuse the file instead).
int flightSchemaVersionNeeded(const Flight& flight);
// The JSON text saveFlight writes (keys in the documented order, one frame per block), in that version.
std::string flightToJson(const Flight& flight);
// Parses and validates the values; sourcePath names the file in errors and becomes Flight::file.
Flight flightFromJson(const std::string& json, const std::filesystem::path& sourcePath);
// Throws Error("<sourcePath>: ...") for the first problem; checkFiles also requires every cube file to exist.
void validateFlight(const Flight& flight, const std::filesystem::path& sourcePath, bool checkFiles);

}  // namespace spectramap
