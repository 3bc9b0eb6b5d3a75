// libFuzzer target: USGS splib07 records. Input: the record, then "\n@@DATA@@\n" and its wavelength file
// (without a marker the record is read against a fixed 10-channel wavelength file).
#include <cstdint>

#include "fuzzsupport.h"
#include "spectral/import/usgsrecord.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace spectramap;
    auto [record, wavelengths] = fuzz::splitTwoFiles(data, size);
    static const std::string fixed =
        "splib07a Wavelengths ASD 0.35-2.5 microns\n0.4\n0.5\n0.6\n0.7\n0.8\n0.9\n1.0\n1.1\n1.2\n1.3\n";
    if (wavelengths.empty()) wavelengths = fixed;
    ImportOptions options;
    options.usgsWavelengthFile =
        fuzz::writeScratch("splib07a_Wavelengths_ASD_0.35-2.5_microns_2151_ch.txt", wavelengths);
    const auto path = fuzz::writeScratch("splib07a_Fuzz_Sample_ASDFRa_AREF.txt", record);
    try {
        (void)isUsgsTitleLine(std::string(record.substr(0, record.find('\n'))));
        (void)readUsgsRecord(path, options);
    } catch (const Error&) {
    }
    return 0;
}
