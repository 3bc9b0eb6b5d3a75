#pragma once
// One entry point for every drone log: readFlightLog picks the reader by the file's content (a PX4 ULog's
// magic, a DataFlash message head, else a CSV flight record) and hands back the common FlightLog.
#include <filesystem>
#include <map>
#include <string>
#include <string_view>

#include "flightlog/flightlog.h"

namespace spectramap {

// What a CSV flight record's columns mean, keyed by role: time, lat, lon, alt, yaw, height, gimbal_yaw,
// gimbal_pitch, gimbal_roll (the values are the header's column names).
using LogColumns = std::map<std::string, std::string>;

struct LogReadOptions {
    LogColumns columns;  // empty: a DJI flight record is recognised by its header
};

enum class LogFormat { ULog, DataFlash, Csv };

// "time=Time,lat=Lat,..." into roles; Error naming the text on an unknown role, a role given twice or a
// part without '='.
LogColumns parseLogColumns(const std::string& text);

// The format by the first bytes: "ULog\x01\x12\x35", 0xA3 0x95, else CSV.
LogFormat detectLogFormat(std::string_view bytes);

// Reads and checks the whole log; Error("<path>: <problem>") when it cannot be read or holds no position.
FlightLog readFlightLog(const std::string& path, const LogReadOptions& options = {});
// The same on bytes already in memory (the fuzz targets, the tests); path only names the file in messages.
FlightLog readFlightLogBytes(std::string_view bytes, const std::filesystem::path& path,
                             const LogReadOptions& options = {});

}  // namespace spectramap
