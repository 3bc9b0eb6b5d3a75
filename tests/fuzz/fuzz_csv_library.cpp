// libFuzzer target: CSV spectral libraries (readCsvLibrary), through a scratch file as users give them.
#include <cstdint>

#include "fuzzsupport.h"
#include "spectral/import/csvlibrary.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path =
        spectramap::fuzz::writeScratch("library.csv", {reinterpret_cast<const char*>(data), size});
    try {
        (void)spectramap::readCsvLibrary(path);
    } catch (const spectramap::Error&) {
    }
    return 0;
}
