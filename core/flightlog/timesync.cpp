#include "flightlog/timesync.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace spectramap {

namespace {

std::string number(const char* format, double value) {
    char text[48];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

struct Fit {
    double meanSquareM2 = std::numeric_limits<double>::infinity();
    int count = 0;
    double biasEastM = 0, biasNorthM = 0;
};

class OffsetCost {
  public:
    OffsetCost(const FlightTrack& track, const std::vector<CameraFix>& fixes, const TimeSyncOptions& options)
        : track_(track), fixes_(fixes), options_(options) {
        grid_.reserve(fixes.size());
        for (const CameraFix& f : fixes) grid_.push_back(track.zone().forward(f.latitudeDeg, f.longitudeDeg));
        for (std::size_t i = 0; i < fixes.size(); ++i) used_.push_back(i);
        minCount_ = std::max<std::size_t>(static_cast<std::size_t>(options.minFixes),
                                          static_cast<std::size_t>(std::ceil(options.minCoveredFraction *
                                                                             static_cast<double>(fixes.size()))));
    }

    // The fit over the fixes in use that the track covers at this offset.
    Fit operator()(double offsetS, std::vector<UtmPoint>* residuals = nullptr) const {
        Fit fit;
        double sumE = 0, sumN = 0, sumSq = 0;
        std::vector<UtmPoint> r;
        r.reserve(used_.size());
        const auto offsetUs = static_cast<std::int64_t>(std::llround(offsetS * 1e6));
        for (std::size_t i : used_) {
            const std::optional<UtmPoint> p = track_.positionAt(fixes_[i].cameraTimeUs + offsetUs);
            if (!p) continue;
            const double de = grid_[i].eastingM - p->eastingM, dn = grid_[i].northingM - p->northingM;
            r.push_back({de, dn});
            sumE += de;
            sumN += dn;
            sumSq += de * de + dn * dn;
        }
        fit.count = static_cast<int>(r.size());
        if (r.size() < minCount_) return fit;
        const double n = static_cast<double>(r.size());
        if (options_.solvePositionBias) {
            fit.biasEastM = sumE / n;
            fit.biasNorthM = sumN / n;
            sumSq -= n * (fit.biasEastM * fit.biasEastM + fit.biasNorthM * fit.biasNorthM);
        }
        fit.meanSquareM2 = std::max(0.0, sumSq) / n;
        if (residuals) *residuals = std::move(r);
        return fit;
    }

    // From here on only the fixes the track covers over the whole bracket: the set must not change while
    // the refinement compares costs.
    void keepCoveredOver(double fromS, double toS) {
        std::vector<std::size_t> kept;
        const auto fromUs = static_cast<std::int64_t>(std::llround(fromS * 1e6));
        const auto toUs = static_cast<std::int64_t>(std::llround(toS * 1e6));
        for (std::size_t i : used_)
            if (track_.positionAt(fixes_[i].cameraTimeUs + fromUs) && track_.positionAt(fixes_[i].cameraTimeUs + toUs))
                kept.push_back(i);
        used_ = std::move(kept);
    }
    const std::vector<std::size_t>& used() const { return used_; }

  private:
    const FlightTrack& track_;
    const std::vector<CameraFix>& fixes_;
    const TimeSyncOptions& options_;
    std::vector<UtmPoint> grid_;
    std::vector<std::size_t> used_;
    std::size_t minCount_ = 0;
};

TimeOffsetEstimate refused(std::string reason, int fixesGiven) {
    TimeOffsetEstimate e;
    e.estimated = true;
    e.reason = std::move(reason);
    e.fixesGiven = fixesGiven;
    return e;
}

}  // namespace

TimeOffsetEstimate givenTimeOffset(double offsetS) {
    TimeOffsetEstimate e;
    e.ok = true;
    e.offsetS = offsetS;
    return e;
}

TimeOffsetEstimate estimateTimeOffset(const FlightTrack& track, const std::vector<CameraFix>& fixes,
                                      double searchRangeS, const TimeSyncOptions& options) {
    const int given = static_cast<int>(fixes.size());
    const std::string advice = "; give the offset with --time-offset-s";
    if (given < options.minFixes)
        return refused("only " + std::to_string(given) + " camera GPS fixes to find the time offset from (needs " +
                           std::to_string(options.minFixes) + ")" + advice,
                       given);
    const auto [firstFix, lastFix] = std::minmax_element(
        fixes.begin(), fixes.end(), [](const CameraFix& a, const CameraFix& b) { return a.cameraTimeUs < b.cameraTimeUs; });
    const double spanS = static_cast<double>(lastFix->cameraTimeUs - firstFix->cameraTimeUs) * 1e-6;
    if (spanS < options.minSpanS)
        return refused("the camera GPS fixes span only " + number("%.3g", spanS) + " s (needs " +
                           number("%.3g", options.minSpanS) + " s) to find the time offset" + advice,
                       given);
    if (!(searchRangeS > 0) || !(options.coarseStepS > 0))
        return refused("the time offset search range and step must be positive", given);

    OffsetCost cost(track, fixes, options);
    const double step = std::max(options.coarseStepS, searchRangeS / 100000.0);
    const long steps = static_cast<long>(std::ceil(searchRangeS / step));
    long bestK = 0;
    Fit best;
    for (long k = -steps; k <= steps; ++k) {
        const Fit fit = cost(options.searchCentreS + static_cast<double>(k) * step);
        if (fit.meanSquareM2 < best.meanSquareM2) {
            best = fit;
            bestK = k;
        }
    }
    const std::string range = number("%.4g", options.searchCentreS) + " +- " + number("%.4g", searchRangeS) + " s";
    if (!std::isfinite(best.meanSquareM2))
        return refused("the flight log covers too few of the camera's GPS fixes at any time offset in " + range +
                           " (the log and the frames may be from different flights)",
                       given);
    if (bestK == -steps || bestK == steps)
        return refused("the best time offset lies at the edge of the search range " + range +
                           ": widen the search" + advice,
                       given);

    // Golden section in the grid step around the best point.
    double lo = options.searchCentreS + static_cast<double>(bestK - 1) * step;
    double hi = options.searchCentreS + static_cast<double>(bestK + 1) * step;
    cost.keepCoveredOver(lo, hi);
    const double invPhi = (std::sqrt(5.0) - 1) / 2;
    double a = hi - invPhi * (hi - lo), b = lo + invPhi * (hi - lo);
    double fa = cost(a).meanSquareM2, fb = cost(b).meanSquareM2;
    while (hi - lo > options.toleranceS) {
        if (fa < fb) {
            hi = b;
            b = a;
            fb = fa;
            a = hi - invPhi * (hi - lo);
            fa = cost(a).meanSquareM2;
        } else {
            lo = a;
            a = b;
            fa = fb;
            b = lo + invPhi * (hi - lo);
            fb = cost(b).meanSquareM2;
        }
    }
    const double offsetS = 0.5 * (lo + hi);
    std::vector<UtmPoint> residuals;
    const Fit fit = cost(offsetS, &residuals);
    if (!std::isfinite(fit.meanSquareM2))
        return refused("the flight log covers too few of the camera's GPS fixes near the best time offset", given);

    // Gauss-Newton: d(residual)/d(offset) = -velocity; with the bias solved only the velocity's variation
    // about its mean informs the offset.
    const auto offsetUs = static_cast<std::int64_t>(std::llround(offsetS * 1e6));
    double sumVe = 0, sumVn = 0, sumV2 = 0;
    std::vector<UtmPoint> velocities;
    for (std::size_t i : cost.used()) {
        const std::int64_t t = fixes[i].cameraTimeUs + offsetUs;
        if (!track.positionAt(t)) continue;
        const UtmPoint v = track.velocityAt(t);
        velocities.push_back(v);
        sumVe += v.eastingM;
        sumVn += v.northingM;
        sumV2 += v.eastingM * v.eastingM + v.northingM * v.northingM;
    }
    const double n = static_cast<double>(velocities.size());
    double information = sumV2;
    if (options.solvePositionBias) information -= (sumVe * sumVe + sumVn * sumVn) / n;
    const double dof = options.solvePositionBias ? 3.0 : 1.0;
    const double sigma2 = fit.meanSquareM2 * n / std::max(1.0, 2 * n - dof);  // per coordinate

    TimeOffsetEstimate e;
    e.estimated = true;
    e.fixesGiven = given;
    e.fixesUsed = fit.count;
    e.offsetS = offsetS;
    e.residualRmsM = std::sqrt(fit.meanSquareM2);
    e.biasEastM = fit.biasEastM;
    e.biasNorthM = fit.biasNorthM;
    e.rmsSpeedMps = std::sqrt(sumV2 / n);
    e.uncertaintyS = information > 0 ? std::sqrt(sigma2 / information) : std::numeric_limits<double>::infinity();
    if (e.rmsSpeedMps < options.minRmsSpeedMps) {
        e.reason = "the track does not move enough to find the time offset: RMS speed " +
                   number("%.2f", e.rmsSpeedMps) + " m/s at the camera's GPS fixes (needs " +
                   number("%.2g", options.minRmsSpeedMps) + " m/s; a hover tells no times apart)" + advice;
        return e;
    }
    if (!(e.uncertaintyS <= options.maxUncertaintyS)) {
        e.reason = "the time offset is not determined: uncertainty " + number("%.3g", e.uncertaintyS) +
                   " s (limit " + number("%.3g", options.maxUncertaintyS) + " s)" +
                   (options.solvePositionBias ? std::string("; the track's velocity varies too little to tell a "
                                                            "time offset from a position bias (one straight leg?)")
                                              : std::string()) +
                   advice;
        return e;
    }
    e.ok = true;
    return e;
}

std::string describeTimeOffset(const TimeOffsetEstimate& e) {
    std::string text = "time offset " + number("%.3f", e.offsetS) + " s";
    if (!e.estimated) return text + " (given)";
    text += " +- " + number("%.3f", e.uncertaintyS) + " s (estimated from " + std::to_string(e.fixesUsed) + " of " +
            std::to_string(e.fixesGiven) + " camera GPS fixes, residual RMS " + number("%.2f", e.residualRmsM) +
            " m";
    if (e.biasEastM != 0 || e.biasNorthM != 0)
        text += ", receiver bias " + number("%.2f", e.biasEastM) + " m east, " + number("%.2f", e.biasNorthM) +
                " m north";
    return text + ")";
}

}  // namespace spectramap
