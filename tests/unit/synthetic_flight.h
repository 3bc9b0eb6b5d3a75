#pragma once
// Analytic flights for the track tests: a path in UTM metres (polyline at constant speed, or a circle),
// sampled into a FlightLog like a flight controller would log it, and the camera's own noisy GPS fixes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "flightlog/flightlog.h"
#include "flightlog/timesync.h"
#include "geo/utmzone.h"

namespace spectramap::synthetic {

// 47.8 N 10.47 E: zone 32, 110 km east of the central meridian, so grid north is ~1.1 degrees off true north.
inline const UtmZone kZone{32, true};
constexpr double kOriginEastM = 610000, kOriginNorthM = 5300000;
constexpr std::int64_t kStartUtcUs = 1765000000LL * 1000000;  // 2025-12-06
constexpr double kPi = 3.14159265358979323846;

struct Point {
    double eastM = 0, northM = 0;
};

// Position on the ground in grid metres (relative to the origin) as a function of seconds since the start.
class Path {
  public:
    virtual ~Path() = default;
    virtual Point at(double tS) const = 0;
    virtual double durationS() const = 0;
};

// Waypoints flown at constant speed (corners turned instantly).
class PolylinePath : public Path {
  public:
    PolylinePath(std::vector<Point> waypoints, double speedMps)
        : points_(std::move(waypoints)), speed_(speedMps) {
        cumulative_.push_back(0);
        for (std::size_t i = 1; i < points_.size(); ++i)
            cumulative_.push_back(cumulative_.back() + std::hypot(points_[i].eastM - points_[i - 1].eastM,
                                                                  points_[i].northM - points_[i - 1].northM));
    }
    Point at(double tS) const override {
        const double s = std::clamp(tS * speed_, 0.0, cumulative_.back());
        std::size_t i = 1;
        while (i + 1 < points_.size() && cumulative_[i] < s) ++i;
        const double len = cumulative_[i] - cumulative_[i - 1];
        const double f = len > 0 ? (s - cumulative_[i - 1]) / len : 0;
        return {points_[i - 1].eastM + f * (points_[i].eastM - points_[i - 1].eastM),
                points_[i - 1].northM + f * (points_[i].northM - points_[i - 1].northM)};
    }
    double durationS() const override { return cumulative_.back() / speed_; }

  private:
    std::vector<Point> points_;
    std::vector<double> cumulative_;
    double speed_;
};

// A lawnmower: north-south legs of legM, spacingM apart, until durationS.
inline PolylinePath lawnmower(double legM, double spacingM, int legs, double speedMps) {
    std::vector<Point> points;
    for (int i = 0; i < legs; ++i) {
        const double e = i * spacingM;
        const bool up = i % 2 == 0;
        points.push_back({e, up ? 0 : legM});
        points.push_back({e, up ? legM : 0});
    }
    return PolylinePath(points, speedMps);
}

// Counter-clockwise seen from above would turn left; this one flies clockwise (heading increasing), starting
// at the circle's west point heading (grid) north.
class CirclePath : public Path {
  public:
    CirclePath(double radiusM, double speedMps, double durationS)
        : r_(radiusM), v_(speedMps), d_(durationS) {}
    Point at(double tS) const override {
        const double a = v_ * tS / r_;  // clockwise angle from the west point
        return {-r_ * std::cos(a), r_ * std::sin(a)};
    }
    // Grid heading of the tangent: north at t = 0, increasing.
    double gridHeadingDeg(double tS) const { return std::fmod(v_ * tS / r_ * 180 / kPi, 360.0); }
    double durationS() const override { return d_; }

  private:
    double r_, v_, d_;
};

inline std::int64_t utcUs(double tS) {
    return kStartUtcUs + static_cast<std::int64_t>(std::llround(tS * 1e6));
}

inline LogPositionSample fixAt(const Point& p, double tS, double altitudeMslM = 450) {
    LogPositionSample s;
    s.timeUtcUs = utcUs(tS);
    kZone.reverse({kOriginEastM + p.eastM, kOriginNorthM + p.northM}, s.latitudeDeg, s.longitudeDeg);
    s.altitudeMslM = altitudeMslM;
    return s;
}

inline Point gridOf(double latitudeDeg, double longitudeDeg) {
    const UtmPoint p = kZone.forward(latitudeDeg, longitudeDeg);
    return {p.eastingM - kOriginEastM, p.northingM - kOriginNorthM};
}

// Gaussian noise from mt19937 (whose sequence the standard fixes) by Box-Muller: the same on every library.
class Noise {
  public:
    explicit Noise(unsigned seed) : rng_(seed) {}
    double gaussian(double sigma) {
        const double u1 = (static_cast<double>(rng_()) + 1.0) / 4294967297.0;
        const double u2 = static_cast<double>(rng_()) / 4294967296.0;
        return sigma * std::sqrt(-2 * std::log(u1)) * std::cos(2 * kPi * u2);
    }

  private:
    std::mt19937 rng_;
};

// The flight controller's log: positions at rateHz along the path.
inline FlightLog logOf(const Path& path, double rateHz, double noiseM = 0, unsigned seed = 1) {
    FlightLog log;
    log.format = "synthetic";
    Noise noise(seed);
    const int n = static_cast<int>(std::floor(path.durationS() * rateHz)) + 1;
    for (int i = 0; i < n; ++i) {
        const double t = i / rateHz;
        Point p = path.at(t);
        p.eastM += noise.gaussian(noiseM);
        p.northM += noise.gaussian(noiseM);
        log.positions.push_back(fixAt(p, t));
    }
    return log;
}

// The camera's own GPS: fixes at rateHz on the camera clock (GPS time - offsetS), from startS to endS of the
// flight, with noiseM per coordinate and a constant receiver bias.
inline std::vector<CameraFix> cameraFixesOf(const Path& path, double rateHz, double offsetS, double noiseM,
                                            unsigned seed, double startS, double endS, Point biasM = {}) {
    std::vector<CameraFix> fixes;
    Noise noise(seed);
    for (double t = startS; t <= endS; t += 1.0 / rateHz) {
        Point p = path.at(t);
        p.eastM += biasM.eastM + noise.gaussian(noiseM);
        p.northM += biasM.northM + noise.gaussian(noiseM);
        const LogPositionSample s = fixAt(p, t);
        CameraFix f;
        f.cameraTimeUs = s.timeUtcUs - static_cast<std::int64_t>(std::llround(offsetS * 1e6));
        f.latitudeDeg = s.latitudeDeg;
        f.longitudeDeg = s.longitudeDeg;
        f.altitudeMslM = s.altitudeMslM;
        fixes.push_back(f);
    }
    return fixes;
}

}  // namespace spectramap::synthetic
