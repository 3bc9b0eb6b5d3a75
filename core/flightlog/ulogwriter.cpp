#include "flightlog/ulogwriter.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <string_view>

#include "util/atomicfile.h"

namespace spectramap {

namespace {

constexpr std::string_view kMagic("ULog\x01\x12\x35", 7);
constexpr std::uint16_t kGpsId = 0, kAttitudeId = 1;
// As PX4 orders fields (largest first) with the padding the logger leaves out of every data message.
constexpr std::string_view kGpsFormat =
    "sensor_gps:uint64_t timestamp;uint64_t time_utc_usec;double latitude_deg;double longitude_deg;"
    "double altitude_msl_m;float vel_m_s;float cog_rad;uint8_t fix_type;uint8_t[7] _padding0;";
constexpr std::size_t kGpsTrailingPadding = 7;
constexpr std::string_view kAttitudeFormat = "vehicle_attitude:uint64_t timestamp;float[4] q;";
constexpr std::uint8_t kFix3d = 3;

template <typename T>
void put(std::string& out, T value) {
    char bytes[sizeof value];
    std::memcpy(bytes, &value, sizeof value);
    out.append(bytes, sizeof value);
}

void message(std::string& out, char type, const std::string& body) {
    put(out, static_cast<std::uint16_t>(body.size()));
    out += type;
    out += body;
}

std::string subscription(std::uint16_t id, std::string_view name) {
    std::string body(1, '\0');  // multi_id 0
    put(body, id);
    body += name;
    return body;
}

}  // namespace

std::string ulogBytes(const FlightLog& log) {
    std::int64_t firstUs = std::numeric_limits<std::int64_t>::max();
    if (!log.positions.empty()) firstUs = log.positions.front().timeUtcUs;
    if (!log.attitudes.empty()) firstUs = std::min(firstUs, log.attitudes.front().timeUtcUs);
    if (firstUs == std::numeric_limits<std::int64_t>::max()) firstUs = 0;
    const std::int64_t bootUtcUs = firstUs - 1000000;
    const auto bootUs = [&](std::int64_t utcUs) { return static_cast<std::uint64_t>(utcUs - bootUtcUs); };

    std::string out(kMagic);
    out += '\x01';                             // version
    put(out, std::uint64_t{0});                // the logger's start on the boot clock
    message(out, 'B', std::string(40, '\0'));  // no compatibility flags, no appended data
    {
        const std::string key = "char[10] sys_name";
        std::string body(1, static_cast<char>(key.size()));
        body += key + "Spectramap";
        message(out, 'I', body);
    }
    message(out, 'F', std::string(kGpsFormat));
    message(out, 'F', std::string(kAttitudeFormat));
    message(out, 'A', subscription(kGpsId, "sensor_gps"));
    message(out, 'A', subscription(kAttitudeId, "vehicle_attitude"));

    std::size_t p = 0, a = 0;
    while (p < log.positions.size() || a < log.attitudes.size()) {
        const bool position =
            a == log.attitudes.size() ||
            (p < log.positions.size() && log.positions[p].timeUtcUs <= log.attitudes[a].timeUtcUs);
        std::string body;
        if (position) {
            const LogPositionSample& s = log.positions[p++];
            put(body, kGpsId);
            put(body, bootUs(s.timeUtcUs));
            put(body, static_cast<std::uint64_t>(s.timeUtcUs));
            put(body, s.latitudeDeg);
            put(body, s.longitudeDeg);
            put(body, s.altitudeMslM);
            put(body, static_cast<float>(s.groundSpeedMps.value_or(std::nan(""))));
            put(body, static_cast<float>(s.courseDeg ? *s.courseDeg * std::numbers::pi / 180 : std::nan("")));
            put(body, kFix3d);  // the 7 padding bytes left out, as the logger does
            static_assert(kGpsTrailingPadding == 7);
        } else {
            const LogAttitudeSample& s = log.attitudes[a++];
            put(body, kAttitudeId);
            put(body, bootUs(s.timeUtcUs));
            for (const double q : {s.qw, s.qx, s.qy, s.qz}) put(body, static_cast<float>(q));
        }
        message(out, 'D', body);
    }
    return out;
}

void writeULog(const FlightLog& log, const std::filesystem::path& path) {
    writeFileAtomically(path, ulogBytes(log));
}

}  // namespace spectramap
