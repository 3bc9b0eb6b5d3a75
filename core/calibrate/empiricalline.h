#pragma once
// The empirical line: two or more panels of known reflectance in the scene (e.g. 5 %, 50 %, 95 %) give, per
// band, the gain and offset that map dark-subtracted raw counts to reflectance, by least squares; the
// residuals say how well a straight line fits. With a single white panel use whiteReferenceCalibration.
#include <optional>
#include <string>
#include <vector>

#include "calibrate/radiometriccalibration.h"

namespace spectramap {

struct PanelObservation {
    std::string name;                 // for messages ("grey panel")
    std::vector<double> meanDn;       // per band, raw (panelMean)
    std::vector<double> reflectance;  // per band, the panel's known reflectance (0..1)
};

struct EmpiricalLineFit {
    RadiometricCalibration calibration;
    std::vector<double> rmsResidual;  // per band, reflectance units (0 for two panels: the line is exact)
    std::vector<double> maxResidual;  // per band, the largest |fitted - known| over the panels
};

// darkDn: per band (subtracted before the fit; empty: zero, the offset takes the dark level). Throws Error
// for fewer than two panels, mismatched band counts, and bands where the panels' counts do not differ (no
// line through them), naming the bands.
EmpiricalLineFit empiricalLine(const std::vector<PanelObservation>& panels,
                               const std::vector<double>& darkDn = {},
                               std::optional<double> referenceIntegrationMs = std::nullopt);

}  // namespace spectramap
