// libFuzzer target: CSV flight records, with the DJI preset found from the header and with a column mapping
// (the first line of the input, when it starts with "columns:").
#include <cstdint>
#include <string_view>

#include "flightlog/csvflightlog.h"
#include "flightlog/flightlogreader.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::string_view bytes(reinterpret_cast<const char*>(data), size);
    spectramap::LogColumns columns;
    try {
        if (bytes.substr(0, 8) == "columns:") {
            const std::size_t end = bytes.find('\n');
            columns = spectramap::parseLogColumns(
                std::string(bytes.substr(8, end == bytes.npos ? bytes.npos : end - 8)));
            bytes.remove_prefix(end == bytes.npos ? bytes.size() : end + 1);
        }
        (void)spectramap::readCsvFlightLog(bytes, "/fuzz/log.csv", columns);
    } catch (const spectramap::Error&) {
    }
    return 0;
}
