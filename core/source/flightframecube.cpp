#include "source/flightframecube.h"

#include <algorithm>

#include "cube/cubereader.h"
#include "util/fileerror.h"

namespace spectramap {

FrameCubeError::FrameCubeError(std::string origin, std::string problem)
    : Error(origin + ": " + problem), origin_(std::move(origin)), problem_(std::move(problem)) {}

std::string flightFrameOrigin(const Flight& flight, const FlightFrame& frame) {
    const std::filesystem::path path = flight.cubePath(frame);
    return frame.sessionFrame ? sessionFrameName(path, *frame.sessionFrame) : path.string();
}

Cube readFlightFrameCube(const Flight& flight, const FlightFrame& frame, SessionFrameReader* sessions) {
    const std::filesystem::path path = flight.cubePath(frame);
    const std::string origin = flightFrameOrigin(flight, frame);
    if (frame.sessionFrame && !sessions)
        throw FrameCubeError(origin,
                             "a frame of a camera session, read only through the camera's source plugin "
                             "(sources.cuvis), which was not given here");
    Cube cube;
    try {
        cube = frame.sessionFrame ? sessions->read(path, frame) : readCube(path);
    } catch (const FrameCubeError&) {
        throw;
    } catch (const std::exception& e) {
        // A session reader names the session file (a FileError, or a plain Error beginning with the path) and
        // may name the measurement: the origin ("flight.cu3s #12") says both.
        const std::string problem = problemWithout(e, path);
        throw FrameCubeError(origin,
                             frame.sessionFrame
                                 ? problemAfter(problem, "measurement " + std::to_string(*frame.sessionFrame))
                                 : problem);
    }
    if (cube.bands() != flight.camera.bands)
        throw FrameCubeError(origin, "the cube has " + std::to_string(cube.bands()) +
                                         " bands, but the flight's camera has " +
                                         std::to_string(flight.camera.bands) + " (camera.bands)");
    return cube;
}

bool hasSessionFrames(const Flight& flight) {
    return std::any_of(flight.frames.begin(), flight.frames.end(),
                       [](const FlightFrame& frame) { return frame.sessionFrame.has_value(); });
}

}  // namespace spectramap
