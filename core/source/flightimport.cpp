#include "source/flightimport.h"

#include <cmath>
#include <cstdio>

#include "source/telemetrycsv.h"
#include "util/error.h"
#include "util/utctime.h"

namespace spectramap {

namespace fs = std::filesystem;

double heightAboveGroundM(const FramePoseResult& pose, double takeoffAltitudeMslM) {
    if (pose.heightAboveTakeoffM) return *pose.heightAboveTakeoffM;
    return pose.altitudeMslM - takeoffAltitudeMslM;
}

std::optional<double> heightAboveGroundM(const FramePoseResult& pose, const Terrain& terrain,
                                         const UtmZone& zone) {
    const std::optional<double> groundM =
        terrain.heightMslM(zone.forward(pose.pose.latitudeDeg, pose.pose.longitudeDeg));
    if (!groundM) return std::nullopt;
    return pose.altitudeMslM - *groundM;
}

namespace {

double trackLengthM(const FlightTrack& track) {
    double lengthM = 0;
    const std::vector<LogPositionSample>& positions = track.positions();
    UtmPoint previous = track.zone().forward(positions.front().latitudeDeg, positions.front().longitudeDeg);
    for (const LogPositionSample& p : positions) {
        const UtmPoint point = track.zone().forward(p.latitudeDeg, p.longitudeDeg);
        lengthM += std::hypot(point.eastingM - previous.eastingM, point.northingM - previous.northingM);
        previous = point;
    }
    return lengthM;
}

TimeOffsetEstimate findTimeOffset(const FlightTrack& track, const CameraRecord& telemetry,
                                  const fs::path& recordFile, const FlightImportOptions& options) {
    if (options.timeOffsetS) return givenTimeOffset(*options.timeOffsetS);
    std::vector<CameraFix> fixes;
    for (const CameraRecordFrame& entry : telemetry.frames)
        if (entry.hasGps)
            fixes.push_back({entry.frame.timeUtcMs * 1000, entry.frame.pose.latitudeDeg,
                             entry.frame.pose.longitudeDeg, entry.frame.pose.altitudeM});
    if (fixes.empty())
        throwFileError(recordFile,
                       "the camera record has no GPS fixes" +
                           (telemetry.gpsFields.empty() ? std::string() : " (" + telemetry.gpsFields + ")") +
                           " to estimate the camera clock's offset from: give --time-offset-s");
    TimeOffsetEstimate estimate = estimateTimeOffset(track, fixes, options.timeOffsetSearchS);
    if (!estimate.ok)
        throwFileError(recordFile, "cannot estimate the camera clock's offset to the log's GPS time: " +
                                       estimate.reason + "; give --time-offset-s");
    return estimate;
}

// The cube as the flight file will name it: relative to the flight's folder where both are local.
fs::path cubeForFlight(const fs::path& framesDir, const fs::path& cube, const fs::path& flightFile) {
    const fs::path full = cube.is_absolute() ? cube : framesDir / cube;
    if (flightFile.empty()) return full;
    std::error_code ec;
    const fs::path base = fs::absolute(flightFile, ec).parent_path();
    const fs::path relative = fs::absolute(full, ec).lexically_normal().lexically_relative(base);
    return relative.empty() ? full : relative;
}

}  // namespace

FlightImport importFlight(const fs::path& framesDir, const fs::path& logPath,
                          const FlightImportOptions& options) {
    const fs::path csvPath = framesDir / kTelemetryFileName;
    return importFlight(loadCameraTelemetryCsv(csvPath, options.fovDeg), csvPath, framesDir, logPath,
                        options);
}

FlightImport importFlight(const CameraRecord& telemetry, const fs::path& recordFile,
                          const fs::path& framesDir, const fs::path& logPath,
                          const FlightImportOptions& options) {
    if (telemetry.frames.empty()) throwFileError(recordFile, "the camera record has no frames");
    const FlightLog log = readFlightLog(logPath.string(), options.log);
    TrackOptions trackOptions;
    trackOptions.maxPositionGapS = trackOptions.maxAttitudeGapS = options.maxGapS;
    const FlightTrack track(log, trackOptions);

    FlightImport result;
    result.logFormat = log.format;
    result.warnings = track.warnings();
    result.trackStartUtcUs = track.firstUtcUs();
    result.trackEndUtcUs = track.lastUtcUs();
    result.trackLengthM = trackLengthM(track);
    result.trackPositions = track.positions();
    result.timeOffset = findTimeOffset(track, telemetry, recordFile, options);

    std::vector<FrameTime> times;
    for (const CameraRecordFrame& entry : telemetry.frames)
        times.push_back({std::to_string(entry.frame.id), entry.frame.timeUtcMs * 1000});
    FramePoseSet poses;
    try {
        poses = poseFrames(track, times, result.timeOffset.offsetS, options.mounting, {options.strict});
    } catch (const Error& e) {
        throwFileError(logPath, e.what());
    }

    Flight& flight = result.flight;
    flight.file = options.flightFile;
    flight.name = telemetry.name;
    flight.camera = telemetry.camera;
    flight.radiometry = telemetry.radiometry;
    const double takeoffAltitudeMslM = track.positions().front().altitudeMslM;
    std::unique_ptr<DemTerrain> terrain;
    if (!options.demPath.empty()) {
        terrain = std::make_unique<DemTerrain>(options.demPath, track.zone());
        flight.dem = cubeForFlight(fs::current_path(), options.demPath, options.flightFile);
    }
    std::size_t next = 0;  // poses.kept follows the telemetry's order
    for (const CameraRecordFrame& entry : telemetry.frames) {
        if (next == poses.kept.size() || poses.kept[next].id != std::to_string(entry.frame.id)) continue;
        const PosedFrame& posed = poses.kept[next++];
        const std::optional<double> heightM =
            terrain ? heightAboveGroundM(posed.result, *terrain, track.zone())
                    : std::optional<double>(heightAboveGroundM(posed.result, takeoffAltitudeMslM));
        if (!heightM) {
            poses.leftOut.push_back({posed.id, posed.utcUs, "the DEM has no height under the camera"});
            continue;
        }
        if (!(*heightM > 0)) {
            char reason[96];
            std::snprintf(reason, sizeof reason, "%.2f m above the %s, at or below the ground", *heightM,
                          terrain ? "terrain" : "take-off");
            poses.leftOut.push_back({posed.id, posed.utcUs, reason});
            continue;
        }
        FlightFrame frame = entry.frame;
        frame.cube = cubeForFlight(framesDir, entry.frame.cube, options.flightFile);
        frame.timeUtcMs = posed.utcUs / 1000;  // GPS time from here on
        const CameraPose& pose = posed.result.pose;
        frame.pose.latitudeDeg = pose.latitudeDeg;
        frame.pose.longitudeDeg = pose.longitudeDeg;
        frame.pose.altitudeM = posed.result.altitudeMslM;
        frame.pose.heightAglM = *heightM;
        frame.pose.headingDeg = pose.headingDeg;
        frame.pose.pitchDeg = pose.pitchDeg;
        frame.pose.rollDeg = pose.rollDeg;
        flight.frames.push_back(std::move(frame));
    }
    if (flight.frames.size() != poses.kept.size()) {
        std::erase_if(poses.kept, [&](const PosedFrame& posed) {
            for (const LeftOutFrame& out : poses.leftOut)
                if (out.id == posed.id) return true;
            return false;
        });
        if (options.strict || flight.frames.empty())
            throwFileError(logPath, describeFramePoses(poses) + (options.strict ? " (--strict)" : ""));
    }
    result.poses = std::move(poses);

    FlightImportRecord record;
    record.logPath = logPath.string();
    record.logFormat = log.format;
    record.timeOffsetS = result.timeOffset.offsetS;
    record.timeOffsetEstimated = result.timeOffset.estimated;
    record.timeOffsetResidualRmsM = result.timeOffset.residualRmsM;
    record.timeOffsetUncertaintyS = result.timeOffset.uncertaintyS;
    record.boresightYawDeg = options.mounting.boresightYawDeg;
    record.boresightPitchDeg = options.mounting.boresightPitchDeg;
    record.boresightRollDeg = options.mounting.boresightRollDeg;
    record.useGimbal = options.mounting.useGimbal;
    record.heightSource = terrain ? "dem" : "takeoff";
    flight.importRecord = record;
    validateFlight(flight, options.flightFile.empty() ? recordFile : options.flightFile, false);
    return result;
}

std::string describeTrack(const FlightImport& import) {
    char text[160];
    std::snprintf(text, sizeof text, "%s - %s (%.1f s), %.1f m long",
                  formatUtcTime(import.trackStartUtcUs / 1000).c_str(),
                  formatUtcTime(import.trackEndUtcUs / 1000).c_str(),
                  double(import.trackEndUtcUs - import.trackStartUtcUs) / 1e6, import.trackLengthM);
    return text;
}

}  // namespace spectramap
