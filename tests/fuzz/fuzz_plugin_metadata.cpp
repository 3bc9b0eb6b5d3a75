// libFuzzer target: plugin metadata JSON, which the registry validates before any plugin code runs.
#include <QByteArray>

#include <cstdint>

#include "plugin/pluginmetadata.h"
#include "util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        const auto meta = spectramap::parsePluginMetadata(
            QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(size)));
        if (meta.threshold) (void)meta.threshold->fromDisplay(meta.threshold->toDisplay(meta.threshold->max));
    } catch (const spectramap::Error&) {
    }
    return 0;
}
