#pragma once
// What a camera records of its own frames, for `flight import` (the poses come from the drone's log): per
// frame its cube (a file, or frame N of a session file), its time on the camera's clock (which may be off GPS
// time) and the camera's GPS fix where it has one. Read from a folder's telemetry.csv (telemetrycsv.h) or,
// through its source plugin, from a camera's session file (a Cuvis .cu3s). Plugins return it
// (CameraSourcePlugin::cameraRecord): a member added is an interface change (the plugin IID).
#include <string>
#include <vector>

#include "source/flight.h"

namespace spectramap {

struct CameraRecordFrame {
    FlightFrame frame;  // timeUtcMs on the camera's clock; pose: the camera's fix (0 without one)
    bool hasGps = false;
};

struct CameraRecord {
    std::string name;     // the flight's name: the folder above the frames, the session's folder
    FlightCamera camera;  // image size, bands and field of view
    // What the cube values are, as far as the recording says (a session's processing mode, the cubes'
    // headers); the imported flight's radiometry. Unknown where it does not say.
    Radiometry radiometry;
    std::vector<CameraRecordFrame> frames;
    // Where the record keeps its fixes, for the message when it has none ("latitude_deg, longitude_deg").
    std::string gpsFields;
};

}  // namespace spectramap
