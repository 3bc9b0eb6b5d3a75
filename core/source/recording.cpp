#include "source/recording.h"

#include <chrono>

#include "cube/cubereader.h"
#include "source/telemetrycsv.h"
#include "util/error.h"

namespace spectramap {

namespace fs = std::filesystem;

std::string recordingKindName(RecordingKind kind) {
    switch (kind) {
        case RecordingKind::FlightFile:
            return "flight";
        case RecordingKind::CubeFolder:
            return "cube-folder";
        case RecordingKind::SingleCube:
            return "cube";
    }
    return "?";
}

std::optional<RecordingKind> detectRecording(const fs::path& path, std::string* why) {
    auto no = [&](const std::string& reason) -> std::optional<RecordingKind> {
        if (why) *why = path.string() + ": " + reason;
        return std::nullopt;
    };
    std::error_code ec;
    if (path.empty()) return no("no recording given");
    if (fs::is_directory(path, ec)) {
        if (fs::is_regular_file(path / kFlightFileName, ec)) return RecordingKind::FlightFile;
        if (fs::is_regular_file(path / kTelemetryFileName, ec)) return RecordingKind::CubeFolder;
        return no(std::string("the folder has neither ") + kFlightFileName + " nor " + kTelemetryFileName);
    }
    if (!fs::exists(path, ec)) return no("no such file or folder");
    const std::string ext = path.extension().string();
    if (ext == ".json") return RecordingKind::FlightFile;
    if (path.filename() == kTelemetryFileName || ext == ".csv") return RecordingKind::CubeFolder;
    if (ext == ".cu3s" || ext == ".cu3") return no("a Cuvis session file (open it with sources.cuvis)");
    return RecordingKind::SingleCube;
}

Flight loadRecording(const fs::path& path, const std::optional<FramePose>& pose,
                     std::optional<double> fovDeg) {
    std::string why;
    const auto kind = detectRecording(path, &why);
    if (!kind) throw Error(why);
    switch (*kind) {
        case RecordingKind::FlightFile:
            return loadFlight(path);
        case RecordingKind::CubeFolder:
            return loadTelemetryCsv(fs::is_directory(path) ? path / kTelemetryFileName : path, fovDeg);
        case RecordingKind::SingleCube:
            break;
    }
    if (!pose)
        throwFileError(path,
                       "a single cube carries no pose: give its position, height above ground and "
                       "heading (--pose LAT,LON,HEIGHT_AGL_M,HEADING_DEG)");
    const CubeInfo info = readCubeInfo(path);
    Flight flight;
    flight.name = path.stem().string();
    flight.camera.widthPx = info.width;
    flight.camera.heightPx = info.height;
    flight.camera.bands = info.bands;
    FlightFrame frame;
    frame.cube = fs::absolute(path);
    frame.pose = *pose;
    if (!(frame.pose.fovDeg > 0)) frame.pose.fovDeg = fovDeg.value_or(0);
    if (!(frame.pose.fovDeg > 0)) throwFileError(path, "a single cube needs a field of view (--fov-deg)");
    flight.camera.fovDeg = frame.pose.fovDeg;
    // The file's modification time stands in for the capture time, which a cube does not record.
    const auto written = fs::last_write_time(path);
    frame.timeUtcMs = std::chrono::duration_cast<std::chrono::milliseconds>(
                          std::chrono::file_clock::to_sys(written).time_since_epoch())
                          .count();
    flight.frames.push_back(frame);
    validateFlight(flight, path, true);
    return flight;
}

}  // namespace spectramap
