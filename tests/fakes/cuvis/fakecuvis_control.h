#pragma once
// Scripting and inspection of the fake Cuvis C API (tests only).
//
// A fake session file (.cu3s) is JSON:
//   { "fake_cuvis_session": 1,
//     "fps": 4,                                   optional: recorded in internal mode
//     "processing_mode": "reflectance",           optional, the stored cubes' (raw, dark, reflectance as
//                                                 float, 10000 = 100 %, radiance); default raw
//     "frames": [ { "cube": "frames/frame_000.img",   an 8-bit ENVI cube, relative to the session file;
//                                                      the raw 12-bit data is its DN x 16
//                   "dropped": false,                 a gap: get_mesu says status_no_measurement
//                   "stored_cube": true,              false: only raw data, "cube" appears after apply
//                   "gps": {"latitude": .., "longitude": .., "altitude": .., "time_ms": ..},  optional
//                   "capture_time_ms": 1713457800000,
//                   "distance_mm": 40000 } ],         optional (-1: unset)
//     "timeouts_before": [2],                     live: one timeout before delivering frame 2
//     "value": 100 }                              a reference session: every raw sample is this
// A measurement's wavelengths are always its cube header's, rounded to integer nm.
// A factory folder for a "camera" holds fake_camera.json, a session of the frames the camera captures.
#include <string>

namespace fakecuvis {

int initCalls();                  // cuvis_init calls in this process
int liveHandles();                // handles not yet freed
std::string lastOperationMode();  // "software", "internal", "external", "" before any set
double lastIntegrationTimeMs();
double lastFps();
bool continuousRunning();
int lastProcessingMode();  // CUVIS_PROCESSING_MODE of the last set_args, -1 before
void failNext(const std::string& function, const std::string& message);  // that function's next call fails

}  // namespace fakecuvis
