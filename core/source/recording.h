#pragma once
// The recordings a replay opens, all read as a Flight: a flight file (or its folder), a folder of cubes
// with telemetry.csv, or a single cube (with its pose given by the caller, since a cube alone has none).
#include <filesystem>
#include <optional>
#include <string>

#include "source/flight.h"

namespace spectramap {

enum class RecordingKind { FlightFile, CubeFolder, SingleCube };
std::string recordingKindName(RecordingKind kind);  // "flight", "cube-folder", "cube"

// What `path` looks like, from names only (nothing is parsed): nullopt with `why` filled when it is none of
// the three.
std::optional<RecordingKind> detectRecording(const std::filesystem::path& path, std::string* why = nullptr);

// Reads the recording as a flight. pose: the single cube's pose (required there); fovDeg: for telemetry
// rows without one and for a single cube whose pose has none. Throws Error naming the file.
Flight loadRecording(const std::filesystem::path& path, const std::optional<FramePose>& pose = std::nullopt,
                     std::optional<double> fovDeg = std::nullopt);

}  // namespace spectramap
