#pragma once
// A nadir-looking pinhole camera and the pose of one frame (the paper's Section III-C: GPS, height above
// ground and field of view put every pixel on the ground).
//
// Image axes: x to the right, y down, pixel (x, y) covers [x, x+1] x [y, y+1] (pixel-corner coordinates, as
// the region polygons use). The image top points along the heading. The principal point defaults to the
// image centre.
#include <optional>

#include "geo/pose.h"

namespace spectramap {

struct CameraModel {
    int widthPx = 0;
    int heightPx = 0;
    double fovXDeg = 0;                                // across the image width
    double fovYDeg = 0;                                // across the image height
    std::optional<double> principalXPx, principalYPx;  // default: the image centre

    // One FOV for a square-pixel sensor: fovY follows from the aspect ratio (equal for a square image).
    static CameraModel fromFov(int widthPx, int heightPx, double fovDeg);
    static CameraModel fromFovXY(int widthPx, int heightPx, double fovXDeg, double fovYDeg);
    // The flight's camera, with a frame's own FOV (zoom) when it has one.
    static CameraModel fromFlight(const FlightCamera& camera, double frameFovDeg = 0);

    double cxPx() const { return principalXPx.value_or(widthPx / 2.0); }
    double cyPx() const { return principalYPx.value_or(heightPx / 2.0); }
    double focalXPx() const;  // (W / 2) / tan(fovX / 2)
    double focalYPx() const;
    // Throws Error unless sizes are positive and 0 < FOV < 180 degrees.
    void validate() const;
};

// Where a frame was taken. Pitch and roll are 0 for a gimballed nadir camera.
struct CameraPose {
    double latitudeDeg = 0;
    double longitudeDeg = 0;
    double heightAglM = 0;  // above the (flat) ground
    double headingDeg = 0;  // clockwise from north; the image top points along it
    double pitchDeg = 0;    // positive: the optical axis tilts forward, along the heading
    double rollDeg = 0;     // positive: the optical axis tilts to the image right
    // Above mean sea level: what puts the camera over a terrain (framegeoreferencer.h); flat ground reads
    // heightAglM instead.
    std::optional<double> altitudeMslM;

    static CameraPose fromFrame(const FramePose& pose) {
        return {pose.latitudeDeg, pose.longitudeDeg, pose.heightAglM, pose.headingDeg,
                pose.pitchDeg,    pose.rollDeg,      pose.altitudeM};
    }
};

}  // namespace spectramap
