#pragma once
// Shared by the fuzz targets: a private scratch folder for readers that take a path, and the rule that a bad
// input may only ever end in spectramap::Error (anything else escapes and libFuzzer reports it as a crash).
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>

namespace spectramap::fuzz {

// One folder per fuzzing process (parallel jobs do not share files); RAM-backed when /dev/shm exists.
// Removed again when the fuzzer exits normally (a crash leaves it for inspection).
inline const std::filesystem::path& scratchFolder() {
    struct Folder {
        std::filesystem::path path;
        Folder() {
            const char* base = std::filesystem::is_directory("/dev/shm") ? "/dev/shm" : "/tmp";
            path = std::filesystem::path(base) / ("spectramap-fuzz-" + std::to_string(getpid()));
            std::filesystem::create_directories(path);
        }
        ~Folder() {
            std::error_code ec;
            std::filesystem::remove_all(path, ec);
        }
    };
    static const Folder folder;
    return folder.path;
}

inline std::filesystem::path writeScratch(const std::string& name, std::string_view bytes) {
    const std::filesystem::path path = scratchFolder() / name;
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(bytes.data(), std::streamsize(bytes.size()));
    return path;
}

// Two files in one input: "<first>\n@@DATA@@\n<second>" (no marker: all of it is the first file).
inline std::pair<std::string_view, std::string_view> splitTwoFiles(const std::uint8_t* data,
                                                                   std::size_t size) {
    const std::string_view all(reinterpret_cast<const char*>(data), size);
    constexpr std::string_view marker = "\n@@DATA@@\n";
    const std::size_t at = all.find(marker);
    if (at == std::string_view::npos) return {all, {}};
    return {all.substr(0, at), all.substr(at + marker.size())};
}

inline std::string asString(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

}  // namespace spectramap::fuzz
