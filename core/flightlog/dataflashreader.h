#pragma once
// ArduPilot DataFlash (.bin): messages "0xA3 0x95 id payload", each id described by an FMT message (id 128)
// with its length, format characters and column names. GPS (week and milliseconds to UTC), ATT (roll, pitch,
// yaw), POS (the fused position), BARO (height above the take-off level) are read.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "flightlog/flightlog.h"

namespace spectramap {

// One message type as its FMT describes it.
struct DataFlashFormat {
    int id = 0;
    int length = 0;  // the whole message, the 3 head bytes included
    std::string name;
    std::string format;                // one character per column (b B h H i I f d n N Z c C e E L M q Q a)
    std::vector<std::string> columns;  // as many as format characters
};

// The messages of one type, decoded to numbers (text columns left out) in column order.
struct DataFlashMessages {
    DataFlashFormat format;
    std::vector<std::vector<double>> rows;
    int column(const std::string& name) const;  // -1 when absent
};

struct DataFlashData {
    std::map<std::string, DataFlashMessages> messages;  // by name, only the wanted names
    std::vector<std::string> warnings;
};

// Bytes of one FMT format character; 0 for a character that is not one.
int dataFlashFieldBytes(char formatChar);

// GPS time (week since 1980-01-06, milliseconds into the week) to UTC microseconds (18 leap seconds).
std::int64_t gpsWeekMsToUtcUs(int week, std::int64_t weekMs);

// Bytes that are not a message head, and ids no FMT describes, are skipped up to the next head with a
// warning (as pymavlink does: a log written at power loss often has a torn message). A malformed FMT or a
// message cut by the end of the file is an Error.
DataFlashData parseDataFlash(std::string_view bytes, const std::filesystem::path& path,
                             const std::vector<std::string>& wantedNames);
FlightLog readDataFlashFlightLog(std::string_view bytes, const std::filesystem::path& path);

}  // namespace spectramap
