// libFuzzer target: the PX4 ULog parser (every topic decoded) and the flight log made from it.
#include <cstdint>
#include <string_view>

#include "flightlog/ulogreader.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    try {
        const spectramap::ULogData log = spectramap::parseULog(bytes, "/fuzz/log.ulg");
        for (const auto& topic : log.topics)
            for (std::size_t row = 0; row < topic.rowCount(); ++row)
                for (const auto& field : topic.fields()) (void)topic.number(row, field);
    } catch (const spectramap::Error&) {
    }
    try {
        (void)spectramap::readULogFlightLog(bytes, "/fuzz/log.ulg");
    } catch (const spectramap::Error&) {
    }
    return 0;
}
