#pragma once
// A field team's flight, made from the demo flight: the frames' cubes with a telemetry.csv holding only the
// camera's time (GPS time - 2.5 s) and its GPS fixes, and the drone's PX4 ULog of a track that passes through
// every frame's pose (take-off on the ground, straight legs 1 s either side of each line's ends, turns
// between the lines), at 10 Hz and at each frame's time, with attitude quaternions from the headings.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "demo/demofieldrecord.h"
#include "demo/demoflight.h"
#include "flightlog/ulogwriter.h"
#include "util/utctime.h"

namespace spectramap::test {

inline constexpr double kImportCaseCameraLagS = 2.5;  // camera clock + 2.5 s = GPS time

// The demo flight the import cases are made of: 3 lines of 4 frames over 45 s (enough fixes and turns for the
// time sync), 16 x 16 px, 8 bands.
inline DemoFlightOptions importCaseDemoOptions() {
    DemoFlightOptions options;
    options.frames = 12;
    options.widthPx = options.heightPx = 16;
    options.bands = 8;
    return options;
}

// Horizontal distance between two poses, metres (local flat approximation: the poses are centimetres apart).
inline double horizontalDistanceM(const FramePose& a, const FramePose& b) {
    const double northM = (a.latitudeDeg - b.latitudeDeg) * 111320.0;
    const double eastM = (a.longitudeDeg - b.longitudeDeg) * 111320.0 * std::cos(a.latitudeDeg * M_PI / 180);
    return std::hypot(northM, eastM);
}

// The drone's log: positions and attitudes at 10 Hz and at every frame (demo/demofieldrecord.h).
inline FlightLog importCaseLog(const Flight& flight) {
    return demoDroneLog(flight);
}

// frames/telemetry.csv (the camera's record: cube, camera time, GPS) and log.ulg in dir. lastFrameLateS
// moves the last frame's camera time (not its fix) that much later: a frame the log does not cover.
inline void writeImportCase(const Flight& flight, const std::filesystem::path& dir, bool withGps = true,
                            double lastFrameLateS = 0) {
    std::filesystem::create_directories(dir / "frames");
    std::ofstream csv(dir / "frames" / "telemetry.csv");
    csv.precision(12);
    csv << "cube,time_utc" << (withGps ? ",latitude_deg,longitude_deg,altitude_m" : "") << ",fov_deg,id\n";
    for (std::size_t i = 0; i < flight.frames.size(); ++i) {
        const FlightFrame& frame = flight.frames[i];
        std::int64_t cameraMs = frame.timeUtcMs - std::llround(kImportCaseCameraLagS * 1000);
        if (i + 1 == flight.frames.size()) cameraMs += std::llround(lastFrameLateS * 1000);
        csv << flight.cubePath(frame).string() << "," << formatUtcTime(cameraMs);
        if (withGps)
            csv << "," << frame.pose.latitudeDeg << "," << frame.pose.longitudeDeg << ","
                << frame.pose.altitudeM;
        csv << "," << frame.pose.fovDeg << "," << frame.id << "\n";
    }
    csv.close();
    writeULog(importCaseLog(flight), dir / "log.ulg");
}

}  // namespace spectramap::test
