#include "calibrate/empiricalline.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

#include "util/error.h"

namespace spectramap {

EmpiricalLineFit empiricalLine(const std::vector<PanelObservation>& panels, const std::vector<double>& darkDn,
                               std::optional<double> referenceIntegrationMs) {
    if (panels.size() < 2)
        throw Error("the empirical line needs at least two panels of known reflectance, not " +
                    std::to_string(panels.size()));
    const std::size_t bands = panels.front().meanDn.size();
    for (const PanelObservation& p : panels)
        if (p.meanDn.size() != bands || p.reflectance.size() != bands)
            throw Error("panel \"" + p.name + "\" has " + std::to_string(p.meanDn.size()) + " counts and " +
                        std::to_string(p.reflectance.size()) + " reflectances for " + std::to_string(bands) +
                        " bands");
    if (!darkDn.empty() && darkDn.size() != bands)
        throw Error("the dark reference has " + std::to_string(darkDn.size()) + " bands, the panels " +
                    std::to_string(bands));

    const Eigen::Index n = static_cast<Eigen::Index>(panels.size());
    EmpiricalLineFit fit;
    RadiometricCalibration& c = fit.calibration;
    c.darkDn = darkDn.empty() ? std::vector<double>(bands, 0.0) : darkDn;
    c.gain.resize(bands);
    c.offset.resize(bands);
    c.referenceIntegrationMs = referenceIntegrationMs;
    fit.rmsResidual.resize(bands);
    fit.maxResidual.resize(bands);
    std::vector<int> degenerate, missing;
    Eigen::MatrixXd design(n, 2);
    Eigen::VectorXd known(n);
    for (std::size_t b = 0; b < bands; ++b) {
        bool finite = true;
        for (Eigen::Index i = 0; i < n; ++i) {
            const PanelObservation& p = panels[static_cast<std::size_t>(i)];
            design(i, 0) = p.meanDn[b] - c.darkDn[b];
            design(i, 1) = 1.0;
            known(i) = p.reflectance[b];
            finite &= std::isfinite(design(i, 0)) && std::isfinite(known(i));
        }
        if (!finite) {
            missing.push_back(static_cast<int>(b));
            continue;
        }
        const double spread = design.col(0).maxCoeff() - design.col(0).minCoeff();
        if (!(spread > 1e-9 * std::max(1.0, design.col(0).cwiseAbs().maxCoeff()))) {
            degenerate.push_back(static_cast<int>(b));
            continue;
        }
        // Least squares through column-pivoting QR: stable even where the counts are large and close.
        const Eigen::Vector2d line = design.colPivHouseholderQr().solve(known);
        c.gain[b] = line(0);
        c.offset[b] = line(1);
        const Eigen::VectorXd residual = design * line - known;
        fit.rmsResidual[b] = std::sqrt(residual.squaredNorm() / static_cast<double>(n));
        fit.maxResidual[b] = residual.cwiseAbs().maxCoeff();
    }
    if (!missing.empty()) throw Error("a panel's counts or reflectance are missing in " + bandList(missing));
    if (!degenerate.empty())
        throw Error("the panels' counts do not differ in " + bandList(degenerate) +
                    ": no line through them (panels of different reflectance are needed)");
    c.validate();
    return fit;
}

}  // namespace spectramap
