#include "geo/terrainray.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "util/error.h"
#include "util/jsontext.h"

namespace spectramap {

namespace {

constexpr double kBisectionM = 1e-4;  // the bracket along the ray at which bisection stops
constexpr double kOnGroundM = 1e-9;   // a sample this close above the ground is on it (a plane's rounding)

std::string where(const UtmPoint& p) {
    return "E " + json::number(std::round(p.eastingM * 1000) / 1000) + ", N " +
           json::number(std::round(p.northingM * 1000) / 1000);
}

}  // namespace

TerrainHit intersectTerrain(const Terrain& terrain, const TerrainRay& ray, double maxRangeM) {
    const auto pointAt = [&](double s) {
        return UtmPoint{ray.origin.eastingM + ray.east * s, ray.origin.northingM + ray.north * s};
    };
    // Height of the ray above the terrain at s; nullopt where the terrain has no height.
    const auto above = [&](double s) -> std::optional<double> {
        const auto h = terrain.heightMslM(pointAt(s));
        if (!h) return std::nullopt;
        return ray.originMslM + ray.up * s - *h;
    };
    if (const auto start = above(0); start && *start < -kOnGroundM)
        throw Error("the camera is below the terrain at " + where(ray.origin) + " (camera at " +
                    json::number(ray.originMslM) + " m, terrain at " + json::number(ray.originMslM - *start) +
                    " m above sea level)");

    const double top = terrain.maxHeightMslM(), bottom = terrain.minHeightMslM();
    double sBegin = 0, sEnd = maxRangeM;
    if (ray.up < 0) {
        if (ray.originMslM > top) sBegin = (ray.originMslM - top) / -ray.up;
        sEnd = std::min(sEnd, (ray.originMslM - bottom) / -ray.up);
    } else if (ray.originMslM > top) {
        sEnd = -1;  // level or rising above the highest point: never meets it
    }
    // The last sample above the ground (at sBegin the ray is at the highest point: above by construction).
    double prevS = sBegin, prevAbove = 0;
    bool havePrev = sBegin > 0, holeSincePrev = false;
    const double step = std::max(terrain.marchStepM(), 1e-3);
    for (double s = sBegin; s <= sEnd;) {
        const std::optional<double> a = above(s);
        if (!a) {
            holeSincePrev = true;
        } else if (*a > kOnGroundM) {
            prevS = s;
            prevAbove = *a;
            havePrev = true;
            holeSincePrev = false;
        } else {
            if (!havePrev || holeSincePrev)
                throw Error("the ray reaches the ground at " + where(pointAt(s)) +
                            " after passing where the DEM has no height (a no-data hole or its edge)");
            // Bisection of [prevS (above), s (on or below)].
            double lo = prevS, hi = s, aLo = prevAbove, aHi = *a;
            while (hi - lo > kBisectionM && aHi < -kOnGroundM) {
                const double mid = 0.5 * (lo + hi);
                const std::optional<double> am = above(mid);
                if (!am)
                    throw Error("the ray reaches the ground in a no-data hole of the DEM at " +
                                where(pointAt(mid)));
                if (*am > kOnGroundM) {
                    lo = mid;
                    aLo = *am;
                } else {
                    hi = mid;
                    aHi = *am;
                }
            }
            // The crossing within the last bracket, linear in it.
            const double hit = aHi >= -kOnGroundM || aLo - aHi <= 0 ? hi : lo + (hi - lo) * aLo / (aLo - aHi);
            TerrainHit out;
            out.point = pointAt(hit);
            out.rangeM = hit;
            out.heightMslM = ray.originMslM + ray.up * hit;
            return out;
        }
        if (s == sEnd) break;
        s = std::min(s + step, sEnd);
    }
    if (sEnd < 0) throw Error("the ray does not come down to the terrain (it is level or rising above it)");
    if (holeSincePrev && sEnd < maxRangeM)
        throw Error("the ray does not meet the terrain inside the DEM (" + terrain.description() +
                    "): it passes below the terrain's lowest point at " + where(pointAt(sEnd)) +
                    ", where the DEM has no height (outside it or a no-data hole)");
    throw Error("the ray does not meet the terrain inside the DEM (" + terrain.description() + ") within " +
                json::number(std::round(std::max(sEnd, 0.0))) + " m of the camera");
}

}  // namespace spectramap
