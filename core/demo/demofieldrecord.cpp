#include "demo/demofieldrecord.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "flightlog/cameramounting.h"
#include "util/atomicfile.h"
#include "util/utctime.h"

namespace spectramap {

namespace {

struct Waypoint {
    std::int64_t timeUtcUs = 0;
    double latitudeDeg = 0, longitudeDeg = 0, altitudeMslM = 0, headingDeg = 0;
};

// The waypoint moved metres along a heading (local flat approximation: these are only the legs between
// frames, whose poses are exact).
Waypoint moved(Waypoint w, double alongM, double headingDeg, double dtS) {
    const double h = headingDeg * M_PI / 180;
    w.latitudeDeg += alongM * std::cos(h) / 111320.0;
    w.longitudeDeg += alongM * std::sin(h) / (111320.0 * std::cos(w.latitudeDeg * M_PI / 180));
    w.timeUtcUs += static_cast<std::int64_t>(std::llround(dtS * 1e6));
    return w;
}

std::vector<Waypoint> waypoints(const Flight& flight, std::optional<double> takeoffGroundMslM) {
    std::vector<Waypoint> points;
    const std::vector<FlightFrame>& frames = flight.frames;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const FramePose& p = frames[i].pose;
        const Waypoint here{frames[i].timeUtcMs * 1000, p.latitudeDeg, p.longitudeDeg, p.altitudeM,
                            p.headingDeg};
        const bool lineStart = i == 0 || std::abs(frames[i - 1].pose.headingDeg - p.headingDeg) > 90;
        const bool lineEnd =
            i + 1 == frames.size() || std::abs(frames[i + 1].pose.headingDeg - p.headingDeg) > 90;
        if (i == 0) {  // take off before the first frame, climb, fly in along the line
            Waypoint ground = moved(here, -kDemoTakeoffBeforeFirstFrameM, p.headingDeg, -12);
            ground.altitudeMslM = takeoffGroundMslM.value_or(p.altitudeM - p.heightAglM);
            points.push_back(ground);
            points.push_back(moved(here, -kDemoTakeoffBeforeFirstFrameM, p.headingDeg, -10));
        } else if (lineStart) {
            points.push_back(moved(here, -5, p.headingDeg, -1));
        }
        points.push_back(here);
        if (i + 1 == frames.size())
            points.push_back(moved(here, 50, p.headingDeg, 10));
        else if (lineEnd)
            points.push_back(moved(here, 5, p.headingDeg, 1));
    }
    return points;
}

}  // namespace

FlightLog demoDroneLog(const Flight& flight, std::optional<double> takeoffGroundMslM) {
    FlightLog log;
    if (flight.frames.empty()) return log;
    const std::vector<Waypoint> points = waypoints(flight, takeoffGroundMslM);
    std::vector<std::int64_t> times;
    for (std::int64_t t = points.front().timeUtcUs; t < points.back().timeUtcUs; t += 100000)
        times.push_back(t);
    for (const Waypoint& w : points) times.push_back(w.timeUtcUs);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    std::size_t k = 0;
    for (const std::int64_t t : times) {
        while (k + 2 < points.size() && points[k + 1].timeUtcUs <= t) ++k;
        const Waypoint& a = points[k];
        const Waypoint& b = points[k + 1];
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

void writeDemoCameraRecord(const Flight& flight, const std::filesystem::path& csvPath, double cameraLagS) {
    std::string text = "cube,time_utc,latitude_deg,longitude_deg,altitude_m\n";
    char line[256];
    for (const FlightFrame& frame : flight.frames) {
        const std::int64_t cameraMs = frame.timeUtcMs - std::llround(cameraLagS * 1000);
        std::snprintf(line, sizeof line, "%s,%s,%.9f,%.9f,%.3f\n", frame.cube.filename().string().c_str(),
                      formatUtcTime(cameraMs).c_str(), frame.pose.latitudeDeg, frame.pose.longitudeDeg,
                      frame.pose.altitudeM);
        text += line;
    }
    StagedOutput staged(csvPath);
    staged.write(text);
    staged.commit();
}

}  // namespace spectramap
