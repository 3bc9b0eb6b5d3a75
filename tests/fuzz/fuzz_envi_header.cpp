// libFuzzer target: ENVI cubes through GDAL and our header fields (the format check of every field we read,
// wavelength units, lists, data size check).
// Input: the .hdr text, "\n@@DATA@@\n", then the data file's bytes.
#include <cstdint>

#include "cube/cubereader.h"
#include "cube/enviheader.h"
#include "cube/enviheaderfields.h"
#include "fuzzsupport.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace spectramap;
    const auto [header, samples] = fuzz::splitTwoFiles(data, size);
    try {
        // The field parsers on their own too, with the whole header as one value.
        const std::string text(header);
        (void)splitEnviList(text);
        (void)parseEnviNumberList(text, "fuzz.hdr", "wavelength");
    } catch (const Error&) {
    }
    try {
        // The header check on its own, as readCube runs it before GDAL sees the header.
        const EnviLayout layout =
            validateEnviCubeHeader(parseEnviHeaderText(std::string(header), "fuzz.hdr"), "fuzz.hdr");
        (void)layout.dataBytes();
    } catch (const Error&) {
    }
    fuzz::writeScratch("cube.hdr", header);
    const auto img = fuzz::writeScratch("cube.img", samples);
    try {
        const CubeInfo info = readCubeInfo(img);
        // Reading the samples allocates what the header describes; the size check must have bounded it.
        if (static_cast<double>(info.width) * info.height * info.bands <= 1 << 20) (void)readCube(img);
    } catch (const Error&) {
    }
    return 0;
}
