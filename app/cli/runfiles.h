#pragma once
// What the CLI commands share to keep a run's outputs apart from its inputs.
#include "source/flight.h"
#include "util/outputguard.h"

namespace spectramap::cli {

// Every file of a flight as an input: the flight file, each frame's cube (with its header), the truth
// raster and the library it names.
void addFlightInputs(RunFiles& files, const Flight& flight);
// A recording given as a path (a flight file, a folder of cubes, one cube): every file it is made of.
void addRecordingInputs(RunFiles& files, const std::filesystem::path& recording);

}  // namespace spectramap::cli
