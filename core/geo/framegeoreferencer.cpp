#include "geo/framegeoreferencer.h"

#include <cmath>
#include <string>

#include "geo/terrainray.h"
#include "util/error.h"
#include "util/jsontext.h"

namespace spectramap {

namespace {
constexpr double kDegToRad = M_PI / 180.0;

std::string imagePoint(double xPx, double yPx) {
    return "image point " + std::to_string(xPx) + ", " + std::to_string(yPx);
}
}  // namespace

FrameGeoreferencer::FrameGeoreferencer(const CameraModel& camera, const CameraPose& pose, const UtmZone& zone,
                                       HeadingReference reference, std::shared_ptr<const Terrain> terrain)
    : camera_(camera), pose_(pose), zone_(zone), terrain_(std::move(terrain)) {
    camera_.validate();
    if (!terrain_ && !(pose.heightAglM > 0)) throw Error("pose: height above ground must be positive");
    if (!std::isfinite(pose.headingDeg) || !std::isfinite(pose.pitchDeg) || !std::isfinite(pose.rollDeg))
        throw Error("pose: heading, pitch and roll must be finite");
    double gammaDeg = 0, k = 1;
    nadir_ = zone_.forward(pose.latitudeDeg, pose.longitudeDeg, &gammaDeg, &k);
    if (reference == HeadingReference::TrueNorth) {
        gridHeadingDeg_ = pose.headingDeg - gammaDeg;
        scale_ = k;  // constant over a footprint of tens of metres (k changes by ~1e-8 per metre)
    } else {
        gridHeadingDeg_ = pose.headingDeg;
    }
    heightAglM_ = axisHeightM_ = pose.heightAglM;
    if (!terrain_) return;
    if (!pose.altitudeMslM || !std::isfinite(*pose.altitudeMslM))
        throw Error("pose: over a terrain the camera needs its altitude above sea level");
    const std::optional<double> under = terrain_->heightMslM(nadir_);
    if (!under)
        throw Error("the terrain (" + terrain_->description() + ") has no height under the camera at E " +
                    json::number(std::round(nadir_.eastingM)) + ", N " +
                    json::number(std::round(nadir_.northingM)) + " (outside the DEM or no data)");
    heightAglM_ = *pose.altitudeMslM - *under;
    if (!(heightAglM_ > 0))
        throw Error("the camera is below the terrain at E " + json::number(std::round(nadir_.eastingM)) +
                    ", N " + json::number(std::round(nadir_.northingM)) + " (camera at " +
                    json::number(*pose.altitudeMslM) + " m, terrain at " + json::number(*under) +
                    " m above sea level)");
    double axisGroundMslM = 0;
    onTerrain(camera_.cxPx(), camera_.cyPx(), &axisGroundMslM);
    axisHeightM_ = *pose.altitudeMslM - axisGroundMslM;
    if (!(axisHeightM_ > 0)) throw Error("the optical axis meets the terrain above the camera");
}

FrameGeoreferencer::Ray FrameGeoreferencer::cameraRay(double xPx, double yPx) const {
    // The ray in camera axes: right, forward (image top), down (optical axis).
    double right = (xPx - camera_.cxPx()) / camera_.focalXPx();
    double forward = (camera_.cyPx() - yPx) / camera_.focalYPx();
    double down = 1.0;
    if (pose_.pitchDeg != 0) {
        const double p = pose_.pitchDeg * kDegToRad;
        const double f = forward * std::cos(p) + down * std::sin(p);
        down = -forward * std::sin(p) + down * std::cos(p);
        forward = f;
    }
    if (pose_.rollDeg != 0) {
        const double q = pose_.rollDeg * kDegToRad;
        const double r = right * std::cos(q) + down * std::sin(q);
        down = -right * std::sin(q) + down * std::cos(q);
        right = r;
    }
    return {right, forward, down};
}

UtmPoint FrameGeoreferencer::onFlatGround(double xPx, double yPx, double heightBelowM) const {
    const Ray ray = cameraRay(xPx, yPx);
    if (!(ray.down > 1e-9)) throw Error(imagePoint(xPx, yPx) + " looks above the horizon");
    const double t = heightBelowM / ray.down * scale_;
    const double u = ray.right * t, v = ray.forward * t;
    const double h = gridHeadingDeg_ * kDegToRad;
    // Image top along the heading: forward = (sin h, cos h), right = (cos h, -sin h) in (east, north).
    return {nadir_.eastingM + u * std::cos(h) + v * std::sin(h),
            nadir_.northingM - u * std::sin(h) + v * std::cos(h)};
}

UtmPoint FrameGeoreferencer::onTerrain(double xPx, double yPx, double* hitHeightMslM) const {
    const Ray r = cameraRay(xPx, yPx);
    const double norm = std::sqrt(r.right * r.right + r.forward * r.forward + r.down * r.down);
    const double h = gridHeadingDeg_ * kDegToRad;
    TerrainRay ray;
    ray.origin = nadir_;
    ray.originMslM = *pose_.altitudeMslM;
    ray.east = scale_ * (r.right * std::cos(h) + r.forward * std::sin(h)) / norm;
    ray.north = scale_ * (-r.right * std::sin(h) + r.forward * std::cos(h)) / norm;
    ray.up = -r.down / norm;
    try {
        const TerrainHit hit = intersectTerrain(*terrain_, ray);
        if (hitHeightMslM) *hitHeightMslM = hit.heightMslM;
        return hit.point;
    } catch (const Error& e) {
        throw Error(imagePoint(xPx, yPx) + ": " + e.what());
    }
}

UtmPoint FrameGeoreferencer::toMap(double xPx, double yPx) const {
    return terrain_ ? onTerrain(xPx, yPx) : onFlatGround(xPx, yPx, pose_.heightAglM);
}

namespace {

// appendGroundPath with the segment's start on the ground already, and its end where known (a ring's next
// vertex): over a terrain each ray march costs a walk along the ray.
void appendEdge(const FrameGeoreferencer& georef, std::vector<UtmPoint>& out, ImagePointPx a, ImagePointPx b,
                const UtmPoint& start, const UtmPoint* end) {
    out.push_back(start);
    if (!georef.terrain()) return;
    const int pieces =
        static_cast<int>(std::ceil(std::hypot(b.x - a.x, b.y - a.y) / kTerrainVertexSpacingPx));
    if (pieces < 2) return;
    std::vector<UtmPoint> path{start};
    for (int k = 1; k < pieces; ++k) {
        const double f = double(k) / pieces;
        path.push_back(georef.toMap(a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)));
    }
    path.push_back(end ? *end : georef.toMap(b.x, b.y));
    // Distance of p from the line through a and b.
    const auto offLine = [](const UtmPoint& a, const UtmPoint& b, const UtmPoint& p) {
        const double dx = b.eastingM - a.eastingM, dy = b.northingM - a.northingM;
        const double length = std::hypot(dx, dy);
        if (length == 0) return std::hypot(p.eastingM - a.eastingM, p.northingM - a.northingM);
        return std::abs(dx * (p.northingM - a.northingM) - dy * (p.eastingM - a.eastingM)) / length;
    };
    // Greedy: from the last kept vertex, reach as far as every vertex between stays on the line.
    std::size_t anchor = 0;
    for (std::size_t j = 2; j < path.size(); ++j) {
        bool straight = true;
        for (std::size_t m = anchor + 1; m < j && straight; ++m)
            straight = offLine(path[anchor], path[j], path[m]) <= kTerrainCollinearM;
        if (straight) continue;
        anchor = j - 1;
        out.push_back(path[anchor]);
    }
}

}  // namespace

void FrameGeoreferencer::appendGroundPath(std::vector<UtmPoint>& out, double x0, double y0, double x1,
                                          double y1) const {
    appendEdge(*this, out, {x0, y0}, {x1, y1}, toMap(x0, y0), nullptr);
}

void FrameGeoreferencer::appendGroundRing(std::vector<UtmPoint>& out,
                                          const std::vector<ImagePointPx>& ring) const {
    std::vector<UtmPoint> vertices;
    vertices.reserve(ring.size());
    for (const ImagePointPx& p : ring) vertices.push_back(toMap(p.x, p.y));
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const std::size_t next = (i + 1) % ring.size();
        appendEdge(*this, out, ring[i], ring[next], vertices[i], &vertices[next]);
    }
}

std::array<UtmPoint, 4> FrameGeoreferencer::footprint() const {
    const double w = camera_.widthPx, hgt = camera_.heightPx;
    return {toMap(0, 0), toMap(w, 0), toMap(w, hgt), toMap(0, hgt)};
}

std::vector<UtmPoint> FrameGeoreferencer::groundOutline() const {
    const double w = camera_.widthPx, h = camera_.heightPx;
    std::vector<UtmPoint> outline;
    appendGroundRing(outline, {{0, 0}, {w, 0}, {w, h}, {0, h}});
    return outline;
}

double FrameGeoreferencer::gsdM() const {
    const double cx = camera_.cxPx(), cy = camera_.cyPx();
    auto dist = [](const UtmPoint& a, const UtmPoint& b) {
        return std::hypot(a.eastingM - b.eastingM, a.northingM - b.northingM);
    };
    auto at = [&](double x, double y) { return onFlatGround(x, y, axisHeightM_); };
    const double gx = dist(at(cx - 0.5, cy), at(cx + 0.5, cy));
    const double gy = dist(at(cx, cy - 0.5), at(cx, cy + 0.5));
    return 0.5 * (gx + gy) / scale_;
}

}  // namespace spectramap
