// libFuzzer target: the Spectramap library JSON reader (libraryFromJson, what loadLibraryJson calls).
#include <cstdint>

#include "fuzzsupport.h"
#include "spectral/libraryjson.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const spectramap::SpectralLibrary library =
            spectramap::libraryFromJson(spectramap::fuzz::asString(data, size), "fuzz.json");
        // What is read must write back (the saver is the other half of the format).
        (void)spectramap::libraryToJson(library);
    } catch (const spectramap::Error&) {
    }
    return 0;
}
