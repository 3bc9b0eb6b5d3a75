#pragma once
// The library's own file format: versioned JSON (schema documented in docs/formats.md).
#include <filesystem>
#include <string>

#include "spectral/spectrallibrary.h"

namespace spectramap {

inline constexpr int kLibrarySchemaVersion = 1;

std::string libraryToJson(const SpectralLibrary& library);
// sourceName is used in error messages (the file name).
SpectralLibrary libraryFromJson(const std::string& json, const std::string& sourceName);

// Atomic save (temporary file + rename); throws Error naming the file.
void saveLibraryJson(const SpectralLibrary& library, const std::filesystem::path& path);
SpectralLibrary loadLibraryJson(const std::filesystem::path& path);

}  // namespace spectramap
