#pragma once
// PX4 ULog (.ulg): the self-describing binary log of PX4's logger (header, then formats 'F' and
// subscriptions 'A' that name the data messages 'D'). Read once from memory; only the wanted topics' rows are
// kept (as the raw bytes of their format) and decoded field by field on access, so a large log stays fast.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "flightlog/flightlog.h"

namespace spectramap {

enum class ULogType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Int64, UInt64, Float, Double, Bool, Char };

// One scalar of a topic after nested types and arrays are flattened, named as pyulog names it
// ("q[0]", "accel.x", "sats[2].snr").
struct ULogField {
    std::string name;
    ULogType type = ULogType::UInt8;
    std::size_t offset = 0;  // within the row
};

using ULogValue = std::variant<std::int64_t, std::uint64_t, double>;

// One subscription's rows (a topic and its multi_id instance).
class ULogTopic {
  public:
    std::string name;
    int multiId = 0;
    std::size_t rowSize = 0;  // the format's size in bytes; shorter messages are zero-filled
    // Padding left out; shared by every subscription of one format (an array of 65535 chars is as many
    // fields).
    std::shared_ptr<const std::vector<ULogField>> layout;
    std::vector<std::uint8_t> rows;  // rowCount() * rowSize bytes

    const std::vector<ULogField>& fields() const { return *layout; }
    std::size_t rowCount() const { return rowSize == 0 ? 0 : rows.size() / rowSize; }
    const ULogField* field(const std::string& fieldName) const;
    // The stored value: integers exact (signed or unsigned 64-bit), float and double as double.
    ULogValue value(std::size_t row, const ULogField& f) const;
    double number(std::size_t row, const ULogField& f) const;
};

struct ULogData {
    int version = 0;
    std::uint64_t startTimestampUs = 0;  // the header's boot-clock time
    std::vector<ULogTopic> topics;
    std::map<std::string, std::string> info;  // 'I' messages with text values (sys_name, ver_hw, ...)
    std::vector<std::string> warnings;

    const ULogTopic* topic(const std::string& name, int multiId = 0) const;
};

// Parses a ULog. wantedTopics: the topics whose rows are kept (nullptr: all). Error("<path>: ...") on a file
// that is not a ULog, truncated at byte N, a malformed format or subscription; messages of unknown types are
// skipped (the format is extensible) and counted in a warning.
ULogData parseULog(std::string_view bytes, const std::filesystem::path& path,
                   const std::set<std::string>* wantedTopics = nullptr);
ULogData readULogFile(const std::filesystem::path& path, const std::set<std::string>* wantedTopics = nullptr);

// The flight log of a ULog: GPS fixes (vehicle_gps_position, else sensor_gps, else vehicle_global_position),
// vehicle_attitude quaternions and gimbal_device_attitude_status, on UTC from time_utc_usec.
FlightLog readULogFlightLog(std::string_view bytes, const std::filesystem::path& path);

}  // namespace spectramap
