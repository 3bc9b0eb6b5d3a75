#pragma once
// The field flight of importcase.h as a camera session instead of a folder: OUT/flight.cu3s, a session of the
// fake Cuvis SDK (tests/fakes/cuvis/fakecuvis_control.h) holding the demo's frames with the camera's time
// (GPS time - 2.5 s), beside the drone's log OUT/log.ulg. Measurement 1 is a gap, so demo frame i is
// measurement i + (i > 0); measurement 6 (demo frame 5) holds raw data only; the frames listed in noGps have
// no GPS fix (the time sync wants 10 fixes); lastFrameLateS moves the last frame's camera time that much
// later (and takes its fix away): a frame the log does not cover. processingMode: the session's (the fake's
// "processing_mode": raw, reflectance, ...).
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "importcase.h"

namespace spectramap::test {

// The session measurement of demo frame i.
inline int importSessionMeasurement(std::size_t demoIndex) {
    return static_cast<int>(demoIndex) + (demoIndex > 0 ? 1 : 0);
}

inline std::filesystem::path writeImportSession(const Flight& flight, const std::filesystem::path& dir,
                                                const std::set<std::size_t>& noGps = {3},
                                                double lastFrameLateS = 0,
                                                const std::string& processingMode = "raw") {
    writeImportCase(flight, dir);
    const std::filesystem::path session = dir / "flight.cu3s";
    std::ofstream out(session);
    out.precision(12);
    out << "{ \"fake_cuvis_session\": 1, \"fps\": 4, \"processing_mode\": \"" << processingMode
        << "\", \"frames\": [\n";
    for (std::size_t i = 0; i < flight.frames.size(); ++i) {
        const FlightFrame& frame = flight.frames[i];
        const bool last = i + 1 == flight.frames.size();
        std::int64_t cameraMs = frame.timeUtcMs - std::llround(kImportCaseCameraLagS * 1000);
        if (last) cameraMs += std::llround(lastFrameLateS * 1000);
        out << "  {\"cube\": \"" << flight.cubePath(frame).string() << "\", \"capture_time_ms\": " << cameraMs
            << ", \"integration_ms\": 10, \"stored_cube\": " << (i == 5 ? "false" : "true");
        if (!noGps.count(i) && !(last && lastFrameLateS != 0))
            out << ", \"gps\": {\"latitude\": " << frame.pose.latitudeDeg
                << ", \"longitude\": " << frame.pose.longitudeDeg
                << ", \"altitude\": " << frame.pose.altitudeM << ", \"time_ms\": " << cameraMs << "}";
        out << "}" << (last ? "\n" : ",\n");
        if (i == 0) out << "  {\"dropped\": true},\n";
    }
    out << "] }\n";
    return session;
}

}  // namespace spectramap::test
