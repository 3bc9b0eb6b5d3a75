// libFuzzer target: ENVI spectral libraries (.hdr + .sli). Input: the header text, "\n@@DATA@@\n", then the
// binary samples.
#include <cstdint>

#include "fuzzsupport.h"
#include "spectral/import/envispeclib.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace spectramap;
    const auto [header, samples] = fuzz::splitTwoFiles(data, size);
    fuzz::writeScratch("library.hdr", header);
    const auto sli = fuzz::writeScratch("library.sli", samples);
    try {
        (void)readEnviSpectralLibrary(sli);
    } catch (const Error&) {
    }
    return 0;
}
