// libFuzzer target: the flight / telemetry file (flight.json) parser and its validation.
#include <cstdint>

#include "fuzzsupport.h"
#include "source/flight.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const spectramap::Flight flight =
            spectramap::flightFromJson(spectramap::fuzz::asString(data, size), "/fuzz/flight.json");
        spectramap::validateFlight(flight, flight.file, false);
        (void)spectramap::flightToJson(flight);
        for (const auto& frame : flight.frames)
            (void)spectramap::footprintSideM(frame.pose.heightAglM, frame.pose.fovDeg);
    } catch (const spectramap::Error&) {
    }
    return 0;
}
