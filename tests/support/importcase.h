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

#include "demo/demoflight.h"
#include "flightlog/cameramounting.h"
#include "flightlog/ulogwriter.h"
#include "util/utctime.h"

namespace spectramap::test {

inline constexpr double kImportCaseCameraLagS = 2.5;  // camera clock + 2.5 s = GPS time

struct ImportCaseWaypoint {
    std::int64_t timeUtcUs = 0;
    double latitudeDeg = 0, longitudeDeg = 0, altitudeMslM = 0, headingDeg = 0;
};

// The waypoint moved metres along a heading (local flat approximation: these are only the legs between
// frames, whose poses are exact).
inline ImportCaseWaypoint importCaseMoved(ImportCaseWaypoint w, double alongM, double headingDeg,
                                          double dtS) {
    const double h = headingDeg * M_PI / 180;
    w.latitudeDeg += alongM * std::cos(h) / 111320.0;
    w.longitudeDeg += alongM * std::sin(h) / (111320.0 * std::cos(w.latitudeDeg * M_PI / 180));
    w.timeUtcUs += static_cast<std::int64_t>(std::llround(dtS * 1e6));
    return w;
}

inline std::vector<ImportCaseWaypoint> importCaseWaypoints(const Flight& flight) {
    std::vector<ImportCaseWaypoint> points;
    const std::vector<FlightFrame>& frames = flight.frames;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const FramePose& p = frames[i].pose;
        const ImportCaseWaypoint here{frames[i].timeUtcMs * 1000, p.latitudeDeg, p.longitudeDeg, p.altitudeM,
                                      p.headingDeg};
        const bool lineStart = i == 0 || std::abs(frames[i - 1].pose.headingDeg - p.headingDeg) > 90;
        const bool lineEnd =
            i + 1 == frames.size() || std::abs(frames[i + 1].pose.headingDeg - p.headingDeg) > 90;
        if (i == 0) {  // take off 50 m before the first frame, climb, fly in along the line
            ImportCaseWaypoint ground = importCaseMoved(here, -50, p.headingDeg, -12);
            ground.altitudeMslM = p.altitudeM - p.heightAglM;
            points.push_back(ground);
            points.push_back(importCaseMoved(here, -50, p.headingDeg, -10));
        } else if (lineStart) {
            points.push_back(importCaseMoved(here, -5, p.headingDeg, -1));
        }
        points.push_back(here);
        if (i + 1 == frames.size())
            points.push_back(importCaseMoved(here, 50, p.headingDeg, 10));
        else if (lineEnd)
            points.push_back(importCaseMoved(here, 5, p.headingDeg, 1));
    }
    return points;
}

// The drone's log: positions and attitudes at 10 Hz and at every waypoint.
inline FlightLog importCaseLog(const Flight& flight) {
    const std::vector<ImportCaseWaypoint> points = importCaseWaypoints(flight);
    std::vector<std::int64_t> times;
    for (std::int64_t t = points.front().timeUtcUs; t < points.back().timeUtcUs; t += 100000)
        times.push_back(t);
    for (const ImportCaseWaypoint& w : points) times.push_back(w.timeUtcUs);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    FlightLog log;
    std::size_t k = 0;
    for (const std::int64_t t : times) {
        while (k + 2 < points.size() && points[k + 1].timeUtcUs <= t) ++k;
        const ImportCaseWaypoint& a = points[k];
        const ImportCaseWaypoint& b = points[k + 1];
        const double f = std::clamp(double(t - a.timeUtcUs) / double(b.timeUtcUs - a.timeUtcUs), 0.0, 1.0);
        LogPositionSample p;
        p.timeUtcUs = t;
        p.latitudeDeg = a.latitudeDeg + f * (b.latitudeDeg - a.latitudeDeg);
        p.longitudeDeg = a.longitudeDeg + f * (b.longitudeDeg - a.longitudeDeg);
        p.altitudeMslM = a.altitudeMslM + f * (b.altitudeMslM - a.altitudeMslM);
        log.positions.push_back(p);
        const double turnDeg = std::remainder(b.headingDeg - a.headingDeg, 360.0);
        const AttitudeQuaternion q = attitudeFromEuler(a.headingDeg + f * turnDeg, 0, 0);
        log.attitudes.push_back({t, q.w, q.x, q.y, q.z});
    }
    return log;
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
