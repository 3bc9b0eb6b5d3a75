// libFuzzer target: the ArduPilot DataFlash parser and the flight log made from it.
#include <cstdint>
#include <string_view>

#include "flightlog/dataflashreader.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        (void)spectramap::readDataFlashFlightLog(std::string_view(reinterpret_cast<const char*>(data), size),
                                                 "/fuzz/log.bin");
    } catch (const spectramap::Error&) {
    }
    return 0;
}
