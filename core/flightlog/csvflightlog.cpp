#include "flightlog/csvflightlog.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "flightlog/angles.h"
#include "flightlog/logtidy.h"
#include "util/error.h"
#include "util/text.h"

namespace spectramap {

namespace fs = std::filesystem;

namespace {

constexpr double kMetresPerFoot = 0.3048;
// DJI records time their rows by milliseconds since the recording began; datetime(utc) is often whole
// seconds.
constexpr const char* kElapsedMsRole = "elapsed_ms";
constexpr const char* kDjiElapsedColumn = "time(millisecond)";
constexpr double kMaxElapsedMs = 1e12;

// One CSV line into cells; double quotes may enclose a cell (commas inside kept, "" is a quote).
std::vector<std::string> splitCsv(std::string_view line) {
    std::vector<std::string> cells(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                cells.back() += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                cells.back() += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            cells.emplace_back();
        } else {
            cells.back() += c;
        }
    }
    for (std::string& cell : cells) cell = trimmed(cell);
    return cells;
}

bool inFeet(const std::string& column) {
    const std::string name = lowerCase(column);
    return name.find("(feet)") != std::string::npos || name.find("(ft)") != std::string::npos ||
           (name.size() > 3 && name.compare(name.size() - 3, 3, "_ft") == 0);
}

// Digits only, exactly count of them, at text[at...].
std::optional<int> digits(const std::string& text, std::size_t at, std::size_t count) {
    if (at + count > text.size()) return std::nullopt;
    int value = 0;
    for (std::size_t i = at; i < at + count; ++i) {
        if (text[i] < '0' || text[i] > '9') return std::nullopt;
        value = value * 10 + (text[i] - '0');
    }
    return value;
}

std::optional<std::int64_t> parseCalendarTime(const std::string& text) {
    // YYYY-MM-DD[T ]HH:MM:SS[.f...][Z|+HH:MM|-HH:MM|+HHMM]
    const auto year = digits(text, 0, 4), month = digits(text, 5, 2), day = digits(text, 8, 2);
    const auto hour = digits(text, 11, 2), minute = digits(text, 14, 2), second = digits(text, 17, 2);
    if (!year || !month || !day || !hour || !minute || !second || text[4] != '-' || text[7] != '-' ||
        (text[10] != 'T' && text[10] != ' ') || text[13] != ':' || text[16] != ':')
        return std::nullopt;
    const std::chrono::year_month_day date{std::chrono::year(*year), std::chrono::month(unsigned(*month)),
                                           std::chrono::day(unsigned(*day))};
    if (!date.ok() || *hour > 23 || *minute > 59 || *second > 60) return std::nullopt;
    std::int64_t us = (std::chrono::sys_days(date).time_since_epoch().count() * 86400LL + *hour * 3600LL +
                       *minute * 60LL + *second) *
                      1000000LL;
    std::size_t at = 19;
    if (at < text.size() && (text[at] == '.' || text[at] == ',')) {
        std::int64_t scale = 100000;
        std::size_t end = at + 1;
        for (; end < text.size() && text[end] >= '0' && text[end] <= '9'; ++end) {
            us += (text[end] - '0') * scale;
            scale /= 10;
        }
        if (end == at + 1) return std::nullopt;
        at = end;
    }
    if (at == text.size()) return us;  // no zone: UTC, as flight records write it
    if (text[at] == 'Z' && at + 1 == text.size()) return us;
    if (text[at] == '+' || text[at] == '-') {
        const auto zoneHours = digits(text, at + 1, 2);
        const std::size_t minutesAt = at + 3 < text.size() && text[at + 3] == ':' ? at + 4 : at + 3;
        const auto zoneMinutes = digits(text, minutesAt, 2);
        if (!zoneHours || !zoneMinutes || minutesAt + 2 != text.size()) return std::nullopt;
        const std::int64_t offsetUs = (*zoneHours * 3600LL + *zoneMinutes * 60LL) * 1000000LL;
        return text[at] == '+' ? us - offsetUs : us + offsetUs;
    }
    return std::nullopt;
}

class CsvRow {
  public:
    CsvRow(const fs::path& path, int lineNo, const std::map<std::string, std::size_t>& index,
           const LogColumns& columns, std::vector<std::string> cells)
        : path_(path), lineNo_(lineNo), index_(index), columns_(columns), cells_(std::move(cells)) {}

    [[noreturn]] void fail(const std::string& role, const std::string& problem) const {
        throwFileError(
            path_, "line " + std::to_string(lineNo_) + ", column '" + columns_.at(role) + "': " + problem);
    }
    bool has(const std::string& role) const { return columns_.count(role) != 0; }
    const std::string& cell(const std::string& role) const { return cells_[index_.at(role)]; }
    // The cell as a finite number (feet converted for feet columns); nullopt for an empty cell.
    std::optional<double> number(const std::string& role) const {
        if (!has(role) || cell(role).empty()) return std::nullopt;
        const std::string& text = cell(role);
        double value = 0;
        const char* first = text.data() + (text[0] == '+' ? 1 : 0);
        const auto result = std::from_chars(first, text.data() + text.size(), value);
        if (result.ec != std::errc() || result.ptr != text.data() + text.size() || !std::isfinite(value))
            fail(role, "\"" + text + "\" is not a number");
        return inFeet(columns_.at(role)) ? value * kMetresPerFoot : value;
    }
    double required(const std::string& role) const {
        const auto value = number(role);
        if (!value) fail(role, "is empty");
        return *value;
    }
    std::int64_t timeUs() const {
        const auto time = parseLogTimeUtcUs(cell("time"));
        if (!time)
            fail("time", "\"" + cell("time") +
                             "\" is not a time (ISO 8601, YYYY-MM-DD HH:MM:SS[.fff] UTC, or Unix seconds)");
        return *time;
    }

  private:
    const fs::path& path_;
    int lineNo_;
    const std::map<std::string, std::size_t>& index_;
    const LogColumns& columns_;
    std::vector<std::string> cells_;
};

bool isDjiHeader(const std::map<std::string, std::size_t>& index) {
    return index.count("datetime(utc)") && index.count("latitude") && index.count("longitude");
}

}  // namespace

LogColumns djiFlightRecordColumns() {
    return {{"time", "datetime(utc)"},
            {"lat", "latitude"},
            {"lon", "longitude"},
            {"alt", "altitude_above_seaLevel(feet)"},
            {"height", "height_above_takeoff(feet)"},
            {"yaw", "compass_heading(degrees)"},
            {"gimbal_yaw", "gimbal_heading(degrees)"},
            {"gimbal_pitch", "gimbal_pitch(degrees)"},
            {"gimbal_roll", "gimbal_roll(degrees)"}};
}

std::optional<std::int64_t> parseLogTimeUtcUs(const std::string& text) {
    if (text.size() >= 19 && text[4] == '-') return parseCalendarTime(text);
    double seconds = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), seconds);
    if (text.empty() || result.ec != std::errc() || result.ptr != text.data() + text.size() ||
        !std::isfinite(seconds) || std::fabs(seconds) > 1e11)
        return std::nullopt;
    return std::llround(seconds * 1e6);
}

FlightLog readCsvFlightLog(std::string_view bytes, const fs::path& path, const LogColumns& givenColumns) {
    FlightLog log;
    log.path = path.string();
    LogColumns columns = givenColumns;
    std::map<std::string, std::size_t> index;  // header name -> cell index (names as written)
    std::map<std::string, std::size_t> byRole;
    std::size_t cellCount = 0;
    std::size_t noFix = 0;
    int lineNo = 0;
    // Whole-second datetimes with elapsed milliseconds: rows on elapsed time, then all moved by the largest
    // datetime - elapsed (the datetime is truncated to the second, so the largest is the closest).
    std::optional<bool> elapsedTimes;
    std::int64_t elapsedToUtcUs = std::numeric_limits<std::int64_t>::min();
    std::size_t from = 0;
    while (from < bytes.size()) {
        std::size_t end = bytes.find('\n', from);
        if (end == std::string_view::npos) end = bytes.size();
        std::string_view line = bytes.substr(from, end - from);
        from = end + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        if (lineNo == 1 && line.substr(0, 3) == "\xef\xbb\xbf") line.remove_prefix(3);
        if (trimmed(std::string(line)).empty()) continue;
        std::vector<std::string> cells = splitCsv(line);
        if (cellCount == 0) {
            for (std::size_t i = 0; i < cells.size(); ++i) index.emplace(cells[i], i);
            if (columns.empty()) {
                if (!isDjiHeader(index))
                    throwFileError(
                        path,
                        "is not a ULog, a DataFlash log or a DJI flight record CSV (no datetime(utc), "
                        "latitude, longitude columns); give the CSV's columns with --log-columns "
                        "time=...,lat=...,lon=...");
                columns = djiFlightRecordColumns();
                for (auto it = columns.begin(); it != columns.end();)
                    it = index.count(it->second) || it->first == "time" || it->first == "lat" ||
                                 it->first == "lon"
                             ? std::next(it)
                             : columns.erase(it);
                if (index.count(kDjiElapsedColumn)) columns[kElapsedMsRole] = kDjiElapsedColumn;
                log.format = "DJI flight record CSV";
            } else {
                log.format = "CSV";
            }
            for (const char* role : {"time", "lat", "lon"})
                if (!columns.count(role))
                    throwFileError(path, std::string("the log columns give no '") + role + "' column");
            for (const auto& [role, name] : columns) {
                const auto it = index.find(name);
                if (it == index.end())
                    throwFileError(path, "line " + std::to_string(lineNo) + ": the header has no column '" +
                                             name + "' (for " + role + ")");
                byRole[role] = it->second;
            }
            cellCount = cells.size();
            continue;
        }
        if (cells.size() != cellCount)
            throwFileError(path, "line " + std::to_string(lineNo) + ": has " + std::to_string(cells.size()) +
                                     " cells but the header has " + std::to_string(cellCount));
        const CsvRow row(path, lineNo, byRole, columns, std::move(cells));
        std::int64_t timeUs = row.timeUs();
        if (!elapsedTimes)
            elapsedTimes = row.has(kElapsedMsRole) && row.cell("time").find('.') == std::string::npos;
        if (*elapsedTimes) {
            const double ms = row.required(kElapsedMsRole);
            if (!(ms >= 0 && ms < kMaxElapsedMs))
                row.fail(kElapsedMsRole, row.cell(kElapsedMsRole) + " is out of range");
            const std::int64_t elapsedUs = std::llround(ms * 1000);
            elapsedToUtcUs = std::max(elapsedToUtcUs, timeUs - elapsedUs);
            timeUs = elapsedUs;
        }
        const auto lat = row.number("lat"), lon = row.number("lon");
        if (lat && (*lat < -90 || *lat > 90)) row.fail("lat", row.cell("lat") + " is outside [-90, 90]");
        if (lon && (*lon < -180 || *lon > 180)) row.fail("lon", row.cell("lon") + " is outside [-180, 180]");
        if (!lat || !lon || (*lat == 0 && *lon == 0)) {
            ++noFix;  // DJI writes 0,0 before the first fix
        } else {
            LogPositionSample p;
            p.timeUtcUs = timeUs;
            p.latitudeDeg = *lat;
            p.longitudeDeg = *lon;
            p.altitudeMslM = row.number("alt").value_or(0);
            p.heightAboveTakeoffM = row.number("height");
            log.positions.push_back(p);
        }
        if (const auto yaw = row.number("yaw")) {
            log.headings.push_back({timeUs, wrap360Deg(*yaw)});
        }
        if (const auto pitch = row.number("gimbal_pitch")) {
            LogGimbalSample g;
            g.timeUtcUs = timeUs;
            g.pitchDeg = *pitch;
            g.rollDeg = row.number("gimbal_roll").value_or(0);
            g.yawDeg = row.number("gimbal_yaw");
            log.gimbal.push_back(g);
        }
    }
    if (cellCount == 0) throwFileError(path, "is empty (no CSV header, no ULog or DataFlash head)");
    if (elapsedTimes && *elapsedTimes) {
        for (auto& s : log.positions) s.timeUtcUs += elapsedToUtcUs;
        for (auto& s : log.headings) s.timeUtcUs += elapsedToUtcUs;
        for (auto& s : log.gimbal) s.timeUtcUs += elapsedToUtcUs;
    }
    if (noFix > 0)
        log.warnings.push_back(std::to_string(noFix) +
                               " row(s) without a position fix (empty or 0,0) dropped");
    tidyFlightLog(log, path);
    return log;
}

}  // namespace spectramap
