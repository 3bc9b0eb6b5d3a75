#include "source/telemetrycsv.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cube/cubereader.h"
#include "source/headerradiometry.h"
#include "spectral/import/importcommon.h"
#include "util/error.h"
#include "util/inputfile.h"

namespace spectramap {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kRequiredColumns{"cube",       "time_utc",     "latitude_deg", "longitude_deg",
                                                "altitude_m", "height_agl_m", "heading_deg"};
// The import's camera record: the rest of the pose comes from the drone's log.
const std::vector<std::string> kCameraRecordColumns{"cube", "time_utc"};

std::vector<std::string> splitRow(const std::string& line) {
    std::vector<std::string> cells;
    std::istringstream parts(line + ",");  // the extra comma keeps a trailing empty cell
    std::string cell;
    while (std::getline(parts, cell, ',')) cells.push_back(trimmed(cell));
    return cells;
}

std::string joined(const std::vector<std::string>& names) {
    std::string text;
    for (const auto& name : names) text += (text.empty() ? "" : ",") + name;
    return text;
}

// One data row, read against the header's columns; every error names the file, the line and the column.
class RowReader {
  public:
    RowReader(const fs::path& csv, int lineNo, const std::map<std::string, std::size_t>& columns,
              std::vector<std::string> cells)
        : csv_(csv), lineNo_(lineNo), columns_(columns), cells_(std::move(cells)) {}

    [[noreturn]] void fail(const std::string& problem) const {
        throwFileError(csv_, "line " + std::to_string(lineNo_) + ": " + problem);
    }
    std::string cell(const std::string& name) const {
        const auto it = columns_.find(name);
        return it == columns_.end() ? std::string() : cells_[it->second];
    }
    // The whole cell as a finite number (C locale: a decimal comma would have split the cell).
    double number(const std::string& name) const {
        const std::string text = cell(name);
        double value = 0;
        const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() ||
            !std::isfinite(value))
            fail("'" + name + "' is not a number: \"" + text + "\"");
        return value;
    }
    double numberIn(const std::string& name, double low, double high, const std::string& range) const {
        const double value = number(name);
        if (!(value >= low && value <= high)) fail("'" + name + "' " + cell(name) + " is outside " + range);
        return value;
    }
    int wholeNumber(const std::string& name) const {
        const std::string text = cell(name);
        int value = 0;
        const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
        if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size())
            fail("'" + name + "' is not a whole number: \"" + text + "\"");
        return value;
    }

  private:
    const fs::path& csv_;
    int lineNo_;
    const std::map<std::string, std::size_t>& columns_;
    std::vector<std::string> cells_;
};

// Reads the rows; cameraRecord: only the camera record's columns are required (loadCameraTelemetryCsv).
CameraRecord readTelemetry(const fs::path& csvPath, std::optional<double> fovDeg, bool cameraRecord) {
    std::istringstream lines(readUserFile(csvPath));
    const std::vector<std::string>& required = cameraRecord ? kCameraRecordColumns : kRequiredColumns;

    CameraRecord telemetry;
    std::map<std::string, std::size_t> column;
    std::size_t columnCount = 0;
    std::map<int, int> lineOfId;
    int previousTimeLine = 0;
    std::string raw;
    int lineNo = 0;
    while (std::getline(lines, raw)) {
        ++lineNo;
        if (lineNo == 1 && raw.rfind("\xef\xbb\xbf", 0) == 0) raw.erase(0, 3);  // UTF-8 byte order mark
        const std::string line = trimmed(raw);
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells = splitRow(line);
        auto fail = [&](const std::string& problem) {
            throwFileError(csvPath, "line " + std::to_string(lineNo) + ": " + problem);
        };
        if (columnCount == 0) {
            for (std::size_t i = 0; i < cells.size(); ++i) {
                const std::string name = lowerCase(cells[i]);
                if (name.empty()) fail("column " + std::to_string(i + 1) + " of the header has no name");
                if (!column.emplace(name, i).second)
                    fail("the header names column '" + name + "' twice (columns " +
                         std::to_string(column[name] + 1) + " and " + std::to_string(i + 1) + ")");
            }
            for (const std::string& name : required)
                if (!column.count(name))
                    fail("the header has no column '" + name + "' (needs " + joined(required) + ")");
            columnCount = cells.size();
            continue;
        }
        // A row with more cells than the header is most often a decimal comma ("30,63"): reading it by
        // position would shift every later column.
        if (cells.size() != columnCount)
            fail("has " + std::to_string(cells.size()) + " cells but the header has " +
                 std::to_string(columnCount) + " (cells are separated by commas; decimals take a point)");
        const RowReader row(csvPath, lineNo, column, std::move(cells));
        CameraRecordFrame entry;
        FlightFrame& frame = entry.frame;
        frame.id = static_cast<int>(telemetry.frames.size());
        if (!row.cell("id").empty()) frame.id = row.wholeNumber("id");
        if (const auto [it, fresh] = lineOfId.emplace(frame.id, lineNo); !fresh)
            fail("'id' " + std::to_string(frame.id) + " is already used on line " +
                 std::to_string(it->second));
        frame.cube = row.cell("cube");
        if (frame.cube.empty()) fail("'cube' is empty");
        if (row.cell("time_utc").empty())
            fail("frame " + std::to_string(frame.id) +
                 " has no 'time_utc' (every frame needs the camera's time)");
        const auto time = parseUtcTime(row.cell("time_utc"));
        if (!time) fail("'time_utc' is not ISO-8601 with a zone: \"" + row.cell("time_utc") + "\"");
        frame.timeUtcMs = *time;
        const std::vector<CameraRecordFrame>& frames = telemetry.frames;
        if (!frames.empty() && frame.timeUtcMs < frames.back().frame.timeUtcMs)
            fail("'time_utc' " + row.cell("time_utc") + " is before line " +
                 std::to_string(previousTimeLine) + "'s (" + formatUtcTime(frames.back().frame.timeUtcMs) +
                 "): rows must be in time order");
        previousTimeLine = lineNo;
        entry.hasGps =
            !cameraRecord || !row.cell("latitude_deg").empty() || !row.cell("longitude_deg").empty();
        if (entry.hasGps) {
            frame.pose.latitudeDeg = row.numberIn("latitude_deg", -90, 90, "[-90, 90]");
            frame.pose.longitudeDeg = row.numberIn("longitude_deg", -180, 180, "[-180, 180]");
            if (!cameraRecord || !row.cell("altitude_m").empty())
                frame.pose.altitudeM = row.number("altitude_m");
        }
        if (!cameraRecord) {
            frame.pose.heightAglM = row.number("height_agl_m");
            if (!(frame.pose.heightAglM > 0))
                fail("'height_agl_m' " + row.cell("height_agl_m") + " must be > 0 (height above the ground)");
            frame.pose.headingDeg = row.numberIn("heading_deg", -180, 360, "[-180, 360]");
        }
        if (!row.cell("fov_deg").empty()) {
            frame.pose.fovDeg = row.number("fov_deg");
            if (!(frame.pose.fovDeg > 0 && frame.pose.fovDeg < 180))
                fail("'fov_deg' " + row.cell("fov_deg") + " is outside 0..180 degrees (exclusive)");
        } else if (fovDeg) {
            frame.pose.fovDeg = *fovDeg;
        } else {
            fail(cameraRecord ? "no 'fov_deg' for this frame and no field of view given (--camera-fov-deg)"
                              : "no 'fov_deg' for this frame and no field of view given (--fov-deg)");
        }
        if (!row.cell("integration_ms").empty()) {
            frame.integrationMs = row.number("integration_ms");
            if (!(*frame.integrationMs > 0))
                fail("'integration_ms' " + row.cell("integration_ms") + " must be > 0 milliseconds");
        }
        telemetry.frames.push_back(std::move(entry));
    }
    if (columnCount == 0) throwFileError(csvPath, "empty: no header row");
    if (telemetry.frames.empty()) throwFileError(csvPath, "no frames after the header row");

    const FlightFrame& first = telemetry.frames.front().frame;
    const fs::path firstCube = first.cube.is_absolute() ? first.cube : csvPath.parent_path() / first.cube;
    std::error_code ec;
    if (!fs::exists(firstCube, ec))
        throwFileError(csvPath, "frame " + std::to_string(first.id) + ": cube " + firstCube.string() +
                                    " does not exist");
    const CubeInfo info = readCubeInfo(firstCube);
    telemetry.camera.widthPx = info.width;
    telemetry.camera.heightPx = info.height;
    telemetry.camera.bands = info.bands;
    telemetry.camera.fovDeg = first.pose.fovDeg;
    // What the values are, from the first cube's header like the size.
    telemetry.radiometry = headerRadiometry(info.metadata, info.sampleType);
    return telemetry;
}

}  // namespace

Flight loadTelemetryCsv(const fs::path& csvPath, std::optional<double> fovDeg) {
    CameraRecord telemetry = readTelemetry(csvPath, fovDeg, false);
    Flight flight;
    flight.file = csvPath;
    flight.name = csvPath.parent_path().filename().string();
    flight.camera = telemetry.camera;
    flight.radiometry = telemetry.radiometry;
    for (CameraRecordFrame& entry : telemetry.frames) flight.frames.push_back(std::move(entry.frame));
    validateFlight(flight, csvPath, true);
    return flight;
}

CameraRecord loadCameraTelemetryCsv(const fs::path& csvPath, std::optional<double> fovDeg) {
    CameraRecord record = readTelemetry(csvPath, fovDeg, true);
    record.name = fs::absolute(csvPath).lexically_normal().parent_path().parent_path().filename().string();
    record.gpsFields = "latitude_deg, longitude_deg";
    return record;
}

}  // namespace spectramap
