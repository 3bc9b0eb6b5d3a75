#pragma once
// Frames of a flight that live in a camera's session file (FlightFrame::sessionFrame: measurement N of a
// Cuvis .cu3s) rather than in cube files. Only the camera's source plugin reads a session, and core/source
// loads no plugins, so whoever holds the plugin registry hands a reader to the replay
// (pipeline/pluginsessionframes.h).
#include <filesystem>

#include "cube/cube.h"
#include "source/flight.h"

namespace spectramap {

class SessionFrameReader {
  public:
    virtual ~SessionFrameReader() = default;
    // The cube of measurement frame.sessionFrame of the session `session` (frame.cube, resolved). Throws
    // Error for a frame that cannot be read; one that names the session does so as throwFileError does
    // (util/fileerror.h), and its problem may begin "measurement N: ": readFlightFrameCube, which names the
    // frame's data as "flight.cu3s #N", takes the rest alone.
    virtual Cube read(const std::filesystem::path& session, const FlightFrame& frame) = 0;
};

// "flight.cu3s #12": how messages name a session frame.
std::string sessionFrameName(const std::filesystem::path& session, int sessionFrame);

}  // namespace spectramap
