#pragma once
// A per-band affine map of a cube's samples, y_b = scale_b * x_b + shift_b: what a radiometric calibration
// is for one frame (calibrate/radiometriccalibration.h, RadiometricCalibration::affineFor). A classifier
// given one in its settings classifies y instead of the stored x; the similarity classifiers fold it into
// their reference rows rather than making a pass over the cube.
#include <vector>

namespace spectramap {

struct BandAffine {
    std::vector<double> scale;  // per band
    std::vector<double> shift;  // per band

    int bands() const { return static_cast<int>(scale.size()); }
    // One spectrum through the map (a picked pixel, calibrated); values past the map's bands stay as they are.
    std::vector<double> applied(std::vector<double> values) const {
        for (std::size_t b = 0; b < values.size() && b < scale.size(); ++b)
            values[b] = scale[b] * values[b] + shift[b];
        return values;
    }
    bool operator==(const BandAffine&) const = default;
};

}  // namespace spectramap
