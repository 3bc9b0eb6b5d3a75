#include "flightlog/flightlogreader.h"

#include <set>
#include <sstream>

#include "flightlog/csvflightlog.h"
#include "flightlog/dataflashreader.h"
#include "flightlog/ulogreader.h"
#include "util/error.h"
#include "util/inputfile.h"
#include "util/text.h"

namespace spectramap {

namespace {
const std::set<std::string> kRoles{"time",   "lat",        "lon",          "alt",        "yaw",
                                   "height", "gimbal_yaw", "gimbal_pitch", "gimbal_roll"};
}

LogColumns parseLogColumns(const std::string& text) {
    LogColumns columns;
    std::istringstream parts(text);
    std::string part;
    while (std::getline(parts, part, ',')) {
        part = trimmed(part);
        if (part.empty()) continue;
        const std::size_t equals = part.find('=');
        if (equals == std::string::npos)
            throw Error("log columns \"" + text + "\": \"" + part + "\" is not role=column");
        const std::string role = lowerCase(trimmed(part.substr(0, equals)));
        const std::string column = trimmed(part.substr(equals + 1));
        if (!kRoles.count(role))
            throw Error(
                "log columns \"" + text + "\": unknown role \"" + role +
                "\" (roles: time, lat, lon, alt, yaw, height, gimbal_yaw, gimbal_pitch, gimbal_roll)");
        if (column.empty()) throw Error("log columns \"" + text + "\": role " + role + " names no column");
        if (!columns.emplace(role, column).second)
            throw Error("log columns \"" + text + "\": role " + role + " is given twice");
    }
    return columns;
}

LogFormat detectLogFormat(std::string_view bytes) {
    if (bytes.substr(0, 7) == std::string_view("ULog\x01\x12\x35", 7)) return LogFormat::ULog;
    if (bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0xA3 &&
        static_cast<unsigned char>(bytes[1]) == 0x95)
        return LogFormat::DataFlash;
    return LogFormat::Csv;
}

FlightLog readFlightLogBytes(std::string_view bytes, const std::filesystem::path& path,
                             const LogReadOptions& options) {
    switch (detectLogFormat(bytes)) {
        case LogFormat::ULog:
            return readULogFlightLog(bytes, path);
        case LogFormat::DataFlash:
            return readDataFlashFlightLog(bytes, path);
        case LogFormat::Csv:
            break;
    }
    return readCsvFlightLog(bytes, path, options.columns);
}

FlightLog readFlightLog(const std::string& path, const LogReadOptions& options) {
    return readFlightLogBytes(readUserFile(path), path, options);
}

}  // namespace spectramap
