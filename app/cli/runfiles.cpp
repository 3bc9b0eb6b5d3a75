#include "runfiles.h"

#include "source/recording.h"

namespace fs = std::filesystem;

namespace spectramap::cli {

void addFlightInputs(RunFiles& files, const Flight& flight) {
    files.addInput(flight.file, "the flight file");
    for (const FlightFrame& frame : flight.frames)
        files.addInput(flight.cubePath(frame), "the cube of frame " + std::to_string(frame.id));
    if (!flight.truth.empty()) files.addInput(flight.resolve(flight.truth), "the flight's truth raster");
    if (!flight.library.empty()) files.addInput(flight.resolve(flight.library), "the flight's library");
    if (!flight.dem.empty()) files.addInput(flight.resolve(flight.dem), "the flight's DEM");
}

void addRecordingInputs(RunFiles& files, const fs::path& recording) {
    std::error_code ec;
    if (detectRecording(recording) == std::optional(RecordingKind::FlightFile)) {
        addFlightInputs(files, loadFlight(recording));
        return;
    }
    if (!fs::is_directory(recording, ec)) {
        files.addInput(recording, "the recording");
        return;
    }
    // A folder of cubes with telemetry.csv: whatever is in it (two levels, as recordings are laid out).
    for (auto it = fs::recursive_directory_iterator(recording, ec); !ec && it != fs::end(it);
         it.increment(ec)) {
        if (it.depth() > 1) it.disable_recursion_pending();
        if (it->is_regular_file(ec)) files.addInput(it->path(), "a file of the recording");
    }
}

}  // namespace spectramap::cli
