#pragma once
// The cube of one frame of a flight, wherever it lives: a cube file, or a measurement of a camera session
// read through the session's reader (source/sessionframes.h). Every reader of a flight's frames (the replay,
// calibration panels, evaluation, the workstation's frame view) goes through here, so a session flight is
// read everywhere a folder of cubes is.
#include <string>

#include "cube/cube.h"
#include "source/flight.h"
#include "source/sessionframes.h"
#include "util/error.h"

namespace spectramap {

// "frames/frame_003.img" or "flight.cu3s #12" (resolved against the flight's folder): how messages name the
// frame's data.
std::string flightFrameOrigin(const Flight& flight, const FlightFrame& frame);

// A frame that cannot be read: what() is "<origin>: <problem>", and the two parts are kept apart so a caller
// that names the frame its own way ("frame 3 (<origin>): <problem>") names the file once.
class FrameCubeError : public Error {
  public:
    FrameCubeError(std::string origin, std::string problem);
    const std::string& origin() const { return origin_; }
    const std::string& problem() const { return problem_; }

  private:
    std::string origin_, problem_;
};

// Reads the frame's cube and checks its band count against the flight's camera. sessions may be null when
// the flight has no session frames; a session frame without one is an error saying which plugin reads it.
// Throws FrameCubeError.
Cube readFlightFrameCube(const Flight& flight, const FlightFrame& frame, SessionFrameReader* sessions);

// Whether any frame lives in a camera session.
bool hasSessionFrames(const Flight& flight);

}  // namespace spectramap
