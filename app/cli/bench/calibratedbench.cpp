#include "bench/calibratedbench.h"

#include <cmath>

#include "calibrate/radiometriccalibration.h"

namespace spectramap::cli {

BandAffine benchCalibration(int bands) {
    std::vector<double> darkDn(bands), whiteDn(bands);
    const std::vector<double> panel(bands, 0.95);
    for (int b = 0; b < bands; ++b) {
        const double t = bands > 1 ? static_cast<double>(b) / (bands - 1) : 0.0;
        darkDn[b] = 9 + 5 * std::sin(11.0 * b);
        // A weak blue end and a strong red edge: the white panel's signal 24-240 DN.
        const double response = 0.1 + 0.9 * std::pow(std::sin(1.4 * t + 0.2), 2);
        whiteDn[b] = darkDn[b] + 240 * response;
    }
    return whiteReferenceCalibration(darkDn, whiteDn, panel).affineFor();
}

std::vector<ClassReference> calibratedReferences(std::vector<ClassReference> references,
                                                 const BandAffine& map) {
    for (ClassReference& r : references)
        for (int b = 0; b < map.bands() && b < static_cast<int>(r.spectrum.size()); ++b)
            r.spectrum[b] = map.scale[b] * r.spectrum[b] + map.shift[b];
    return references;
}

}  // namespace spectramap::cli
