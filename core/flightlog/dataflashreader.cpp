#include "flightlog/dataflashreader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

#include "flightlog/cameramounting.h"
#include "flightlog/logtidy.h"
#include "util/error.h"

namespace spectramap {

namespace fs = std::filesystem;

namespace {

constexpr std::uint8_t kHead1 = 0xA3, kHead2 = 0x95;
constexpr int kFmtId = 128;
constexpr int kFmtLength = 89;  // head 3 + Type 1 + Length 1 + Name 4 + Format 16 + Columns 64
constexpr std::int64_t kGpsEpochUnixS = 315964800;  // 1980-01-06T00:00:00Z
constexpr std::int64_t kGpsLeapSeconds = 18;        // GPS - UTC since 2017-01-01
constexpr int kGpsFix3d = 3;
constexpr double kMaxGpsWeek = 10000;  // the year 2171
constexpr double kWeekMs = 7 * 86400 * 1000.0;

template <typename T>
double loadAs(const std::uint8_t* at) {
    T value;
    std::memcpy(&value, at, sizeof value);
    return static_cast<double>(value);
}

}  // namespace

int dataFlashFieldBytes(char c) {
    switch (c) {
        case 'b':
        case 'B':
        case 'M':
            return 1;
        case 'h':
        case 'H':
        case 'c':
        case 'C':
            return 2;
        case 'i':
        case 'I':
        case 'f':
        case 'e':
        case 'E':
        case 'L':
        case 'n':
            return 4;
        case 'd':
        case 'q':
        case 'Q':
            return 8;
        case 'N':
            return 16;
        case 'Z':
        case 'a':
            return 64;
        default:
            return 0;
    }
}

namespace {

// One column's value in its unit (c/C/e/E are stored times 100, L is 1e-7 degrees); nullopt for text.
std::optional<double> decode(char c, const std::uint8_t* at) {
    switch (c) {
        case 'b':
            return loadAs<std::int8_t>(at);
        case 'B':
        case 'M':
            return loadAs<std::uint8_t>(at);
        case 'h':
            return loadAs<std::int16_t>(at);
        case 'H':
            return loadAs<std::uint16_t>(at);
        case 'i':
            return loadAs<std::int32_t>(at);
        case 'I':
            return loadAs<std::uint32_t>(at);
        case 'f':
            return loadAs<float>(at);
        case 'd':
            return loadAs<double>(at);
        case 'c':
            return loadAs<std::int16_t>(at) / 100.0;
        case 'C':
            return loadAs<std::uint16_t>(at) / 100.0;
        case 'e':
            return loadAs<std::int32_t>(at) / 100.0;
        case 'E':
            return loadAs<std::uint32_t>(at) / 100.0;
        case 'L':
            return loadAs<std::int32_t>(at) * 1e-7;
        case 'q':
            return loadAs<std::int64_t>(at);
        case 'Q':
            return loadAs<std::uint64_t>(at);
        default:
            return std::nullopt;  // n N Z text, a int16[32]
    }
}

std::string fixedText(const std::uint8_t* at, std::size_t size) {
    const auto* text = reinterpret_cast<const char*>(at);
    return std::string(text, std::find(text, text + size, '\0'));
}

class DataFlashParser {
  public:
    DataFlashParser(std::string_view bytes, const fs::path& path, const std::vector<std::string>& wanted)
        : data_(reinterpret_cast<const std::uint8_t*>(bytes.data())),
          size_(bytes.size()),
          path_(path),
          wanted_(wanted) {
        // FMT describes itself; a log's own FMT for 128 is checked against this one.
        DataFlashFormat fmt{
            kFmtId, kFmtLength, "FMT", "BBnNZ", {"Type", "Length", "Name", "Format", "Columns"}};
        formats_[kFmtId] = fmt;
    }

    DataFlashData parse() {
        std::size_t at = 0;
        while (at < size_) {
            if (size_ - at < 3) {
                if (data_[at] == kHead1 && (size_ - at < 2 || data_[at + 1] == kHead2)) {
                    cutShort(at, "a message head");
                    break;
                }
                skipTo(at, true);
                continue;
            }
            if (data_[at] != kHead1 || data_[at + 1] != kHead2) {
                skipTo(at, true);
                continue;
            }
            const int id = data_[at + 2];
            const auto it = formats_.find(id);
            if (it == formats_.end()) {
                unknownIds_.push_back("unknown message id " + std::to_string(id) + " at byte " +
                                      std::to_string(at));
                skipTo(at, false);
                continue;
            }
            const DataFlashFormat& format = it->second;
            if (static_cast<std::size_t>(format.length) > size_ - at) {
                cutShort(at, "a " + format.name + " message of " + std::to_string(format.length) + " bytes");
                break;
            }
            const std::uint8_t* body = data_ + at + 3;
            if (id == kFmtId) {
                define(body, at);
            } else if (const auto wanted = std::find(wanted_.begin(), wanted_.end(), format.name);
                       wanted != wanted_.end()) {
                store(format, body);
                ++dataMessages_;
            }
            at += static_cast<std::size_t>(format.length);
        }
        if (skippedBytes_ > 0)
            result_.warnings.push_back(std::to_string(skippedBytes_) +
                                       " byte(s) that are not a message were skipped (torn or corrupt data)");
        if (!unknownIds_.empty())
            result_.warnings.push_back(std::to_string(unknownIds_.size()) +
                                       " message(s) with an id no FMT "
                                       "describes were skipped, the first: " +
                                       unknownIds_.front());
        return std::move(result_);
    }

  private:
    [[noreturn]] void fail(const std::string& problem) const { throwFileError(path_, problem); }
    // An error before any wanted message was read, a warning after (a power loss keeps the flight).
    void cutShort(std::size_t at, const std::string& what) {
        endInsideMessage(path_, size_, at, what, dataMessages_ > 0, result_.warnings);
    }

    // Resynchronises on the next head, as pymavlink does after a bad byte (junk: counted as such; else the
    // message of an unknown id, counted by itself).
    void skipTo(std::size_t& at, bool junk) {
        std::size_t next = at + 1;
        while (next + 1 < size_ && !(data_[next] == kHead1 && data_[next + 1] == kHead2)) ++next;
        if (next + 1 >= size_) next = size_;
        if (junk) skippedBytes_ += next - at;
        at = next;
    }

    void define(const std::uint8_t* body, std::size_t at) {
        DataFlashFormat format;
        format.id = body[0];
        format.length = body[1];
        format.name = fixedText(body + 2, 4);
        format.format = fixedText(body + 6, 16);
        const std::string columns = fixedText(body + 22, 64);
        const std::string where = "FMT at byte " + std::to_string(at) + " for id " +
                                  std::to_string(format.id) + " (" + format.name + ")";
        std::size_t from = 0;
        while (from <= columns.size() && !columns.empty()) {
            std::size_t comma = columns.find(',', from);
            if (comma == std::string::npos) comma = columns.size();
            format.columns.push_back(columns.substr(from, comma - from));
            from = comma + 1;
        }
        int bytes = 3;
        for (const char c : format.format) {
            const int size = dataFlashFieldBytes(c);
            if (size == 0) fail(where + ": unknown format character '" + std::string(1, c) + "'");
            bytes += size;
        }
        if (bytes != format.length)
            fail(where + ": format \"" + format.format + "\" is " + std::to_string(bytes) +
                 " bytes but Length says " + std::to_string(format.length));
        if (format.columns.size() != format.format.size())
            fail(where + ": " + std::to_string(format.columns.size()) + " column names for " +
                 std::to_string(format.format.size()) + " format characters");
        if (format.id == kFmtId && format.length != kFmtLength)
            fail(where + ": FMT itself must be " + std::to_string(kFmtLength) + " bytes");
        formats_[format.id] = format;
    }

    void store(const DataFlashFormat& format, const std::uint8_t* body) {
        DataFlashMessages& messages = result_.messages[format.name];
        if (messages.format.name.empty() || messages.format.format != format.format) {
            if (!messages.rows.empty()) messages.rows.clear();  // redefined: the new layout only
            messages.format = format;
        }
        std::vector<double> row;
        row.reserve(format.format.size());
        for (const char c : format.format) {
            row.push_back(decode(c, body).value_or(std::nan("")));
            body += dataFlashFieldBytes(c);
        }
        messages.rows.push_back(std::move(row));
    }

    const std::uint8_t* data_;
    std::size_t size_;
    const fs::path& path_;
    const std::vector<std::string>& wanted_;
    std::map<int, DataFlashFormat> formats_;
    DataFlashData result_;
    std::size_t skippedBytes_ = 0;
    std::size_t dataMessages_ = 0;  // wanted messages read so far
    std::vector<std::string> unknownIds_;
};

// Column values of one message type by name; nullopt where the log's version lacks the column.
class Columns {
  public:
    explicit Columns(const DataFlashMessages& m) : m_(m) {}
    std::optional<double> get(std::size_t row, std::initializer_list<const char*> names) const {
        for (const char* name : names)
            if (const int c = m_.column(name); c >= 0) return m_.rows[row][static_cast<std::size_t>(c)];
        return std::nullopt;
    }
    // The boot-clock time in microseconds (TimeUS; older logs: TimeMS).
    // nullopt when absent or impossible.
    std::optional<std::int64_t> bootUs(std::size_t row) const {
        std::optional<double> us = get(row, {"TimeUS"});
        if (!us)
            if (const auto ms = get(row, {"TimeMS"})) us = *ms * 1000;
        if (!us || !plausibleTimeUs(*us)) return std::nullopt;
        return static_cast<std::int64_t>(*us);
    }
    bool firstInstance(std::size_t row) const { return get(row, {"I", "Instance"}).value_or(0) == 0; }

  private:
    const DataFlashMessages& m_;
};

}  // namespace

int DataFlashMessages::column(const std::string& name) const {
    const auto it = std::find(format.columns.begin(), format.columns.end(), name);
    return it == format.columns.end() ? -1 : static_cast<int>(it - format.columns.begin());
}

std::int64_t gpsWeekMsToUtcUs(int week, std::int64_t weekMs) {
    return (kGpsEpochUnixS - kGpsLeapSeconds + static_cast<std::int64_t>(week) * 7 * 86400) * 1000000 +
           weekMs * 1000;
}

DataFlashData parseDataFlash(std::string_view bytes, const fs::path& path,
                             const std::vector<std::string>& wanted) {
    return DataFlashParser(bytes, path, wanted).parse();
}

FlightLog readDataFlashFlightLog(std::string_view bytes, const fs::path& path) {
    const DataFlashData data = parseDataFlash(bytes, path, {"GPS", "ATT", "POS", "BARO"});
    FlightLog log;
    log.path = path.string();
    log.format = "ArduPilot DataFlash";
    log.warnings = data.warnings;
    const auto find = [&](const char* name) -> const DataFlashMessages* {
        const auto it = data.messages.find(name);
        return it == data.messages.end() ? nullptr : &it->second;
    };

    // The boot clock's offset to UTC from the GPS week and milliseconds, median over the 3D fixes.
    std::vector<std::int64_t> offsetsUs;
    const DataFlashMessages* gpsMessages = find("GPS");
    if (gpsMessages) {
        const Columns gps(*gpsMessages);
        for (std::size_t row = 0; row < gpsMessages->rows.size(); ++row) {
            const auto week = gps.get(row, {"GWk", "Week"}), ms = gps.get(row, {"GMS", "TimeMS"});
            const auto boot = gps.bootUs(row);
            if (!gps.firstInstance(row) || !week || !ms || !boot || !(*week >= 1 && *week <= kMaxGpsWeek) ||
                !(*ms >= 0 && *ms < kWeekMs) || gps.get(row, {"Status"}).value_or(0) < kGpsFix3d)
                continue;
            if (gpsMessages->column("TimeUS") < 0) continue;  // GMS doubles as the boot time in old logs
            offsetsUs.push_back(gpsWeekMsToUtcUs(static_cast<int>(*week), static_cast<std::int64_t>(*ms)) -
                                *boot);
        }
    }
    if (offsetsUs.empty())
        throwFileError(path, "has no GPS message with a 3D fix and GPS week/time (GWk, GMS)");
    BootToUtc clock(std::move(offsetsUs));
    const auto utcOf = [&](const Columns& columns, std::size_t row) {
        return clock.utcUs(columns.bootUs(row));
    };
    std::size_t noFix = 0;
    const Columns gps(*gpsMessages);
    for (std::size_t row = 0; row < gpsMessages->rows.size(); ++row) {
        if (!gps.firstInstance(row)) continue;
        const auto lat = gps.get(row, {"Lat"}), lon = gps.get(row, {"Lng"});
        if (gps.get(row, {"Status"}).value_or(0) < kGpsFix3d || !lat || !lon || (*lat == 0 && *lon == 0)) {
            ++noFix;
            continue;
        }
        const auto utc = utcOf(gps, row);
        if (!utc) continue;
        LogPositionSample p;
        p.timeUtcUs = *utc;
        p.latitudeDeg = *lat;
        p.longitudeDeg = *lon;
        p.altitudeMslM = gps.get(row, {"Alt"}).value_or(0);
        p.groundSpeedMps = gps.get(row, {"Spd"});
        p.courseDeg = gps.get(row, {"GCrs"});
        log.positions.push_back(p);
    }
    if (noFix > 0)
        log.warnings.push_back(std::to_string(noFix) + " GPS message(s) without a 3D fix were dropped");
    if (log.positions.empty())
        if (const DataFlashMessages* posMessages = find("POS")) {
            const Columns pos(*posMessages);
            for (std::size_t row = 0; row < posMessages->rows.size(); ++row) {
                const auto utc = utcOf(pos, row);
                if (!utc) continue;
                LogPositionSample p;
                p.timeUtcUs = *utc;
                p.latitudeDeg = pos.get(row, {"Lat"}).value_or(0);
                p.longitudeDeg = pos.get(row, {"Lng"}).value_or(0);
                p.altitudeMslM = pos.get(row, {"Alt"}).value_or(0);
                p.heightAboveTakeoffM = pos.get(row, {"RelHomeAlt"});
                if (p.latitudeDeg != 0 || p.longitudeDeg != 0) log.positions.push_back(p);
            }
            log.warnings.push_back("no GPS fix: positions from POS (the fused estimate)");
        }
    // Height above take-off: the barometer's altitude (relative to its level at boot), nearest in time.
    if (const DataFlashMessages* baroMessages = find("BARO")) {
        const Columns baro(*baroMessages);
        std::vector<HeightSample> heights;
        for (std::size_t row = 0; row < baroMessages->rows.size(); ++row)
            if (const auto alt = baro.get(row, {"Alt"});
                alt && baro.firstInstance(row) && std::isfinite(*alt))
                if (const auto utc = utcOf(baro, row)) heights.push_back({*utc, *alt});
        fillHeightAboveTakeoff(log.positions, std::move(heights));
    }
    if (const DataFlashMessages* attMessages = find("ATT")) {
        const Columns att(*attMessages);
        for (std::size_t row = 0; row < attMessages->rows.size(); ++row) {
            const auto roll = att.get(row, {"Roll"}), pitch = att.get(row, {"Pitch"}),
                       yaw = att.get(row, {"Yaw"});
            if (!roll || !pitch || !yaw || !std::isfinite(*roll + *pitch + *yaw)) continue;
            const auto utc = utcOf(att, row);
            if (!utc) continue;
            const AttitudeQuaternion q = attitudeFromEuler(*yaw, *pitch, *roll);
            log.attitudes.push_back({*utc, q.w, q.x, q.y, q.z});
        }
    }
    warnImpossibleTimes(log, clock.impossibleTimes());
    tidyFlightLog(log, path);
    return log;
}

}  // namespace spectramap
