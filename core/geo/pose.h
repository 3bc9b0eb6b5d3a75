#pragma once
// Where a frame was taken and the camera that took it, as flights, recordings and live sources report them
// (the georeferencing below the file formats: geo/ never needs to know which file a pose came from).
#include <optional>
#include <string>

#include "spectral/bandmask.h"

namespace spectramap {

// The camera as a flight records it: image size, bands and field of view.
struct FlightCamera {
    std::string model;
    int widthPx = 0;
    int heightPx = 0;
    int bands = 0;
    double fovDeg = 0;  // across the image width
    std::optional<double> fovXDeg, fovYDeg;
    // The camera's own bands to leave out (a sensor's known noisy or dead bands), used where a run's options
    // choose none (--exclude-nm, --bands, the classification dock take precedence).
    BandSelection bandSelection;
};

// Where and how a frame was taken.
struct FramePose {
    double latitudeDeg = 0;
    double longitudeDeg = 0;
    double altitudeM = 0;   // above mean sea level
    double heightAglM = 0;  // above the ground
    double headingDeg = 0;  // clockwise from north, image top along it
    double fovDeg = 0;      // across the image width
};

// Side of the ground footprint of a nadir camera at heightAglM with that field of view: 2 h tan(fov/2).
double footprintSideM(double heightAglM, double fovDeg);

}  // namespace spectramap
