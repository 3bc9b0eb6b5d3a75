// libFuzzer target: ECOSTRESS spectrum text files (readEcostressSpectrum), through a scratch file.
#include <cstdint>

#include "fuzzsupport.h"
#include "spectral/import/ecostress.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
    (void)spectramap::looksLikeEcostressHeader(std::string(bytes.substr(0, 512)));
    const auto path = spectramap::fuzz::writeScratch("spectrum.spectrum.txt", bytes);
    try {
        (void)spectramap::readEcostressSpectrum(path);
    } catch (const spectramap::Error&) {
    }
    return 0;
}
