#pragma once
// What a path given to the workstation is (a file manager's "Open with", `spectramap PATH`): a flight (its
// folder or flight.json), a spectral library (Spectramap JSON, ENVI .sli, USGS, ECOSTRESS, CSV) or a cube. Decided
// by the folder's content, the extension, and where that is ambiguous (.json, .hdr) by the file's content.
#include <filesystem>
#include <string>

namespace spectramap {

enum class InputKind { Flight, LibraryJson, LibraryImport, Cube };

struct DetectedInput {
    InputKind kind = InputKind::Cube;
    std::filesystem::path path;  // a flight folder becomes its flight.json
};

// Throws Error naming the path when it does not exist, is a folder without flight.json, is not a regular file,
// or is none of the kinds above.
DetectedInput detectInputKind(const std::filesystem::path& path);

}  // namespace spectramap
