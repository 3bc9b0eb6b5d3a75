#include "flightlog/timesync.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace spectramap {

namespace {

struct Fit {
    double meanSquareM2 = std::numeric_limits<double>::infinity();
    int count = 0;
    double biasEastM = 0, biasNorthM = 0;
};

// The track averaged over a window centred on each time. Both receivers fix on whole tenths of a GPS second,
// so at some offsets a camera fix meets one noisy log fix and at others the mean of two, whose noise is
// smaller: unsmoothed, that pulls the estimate towards half-sample offsets (30 ms for 0.3 m of log noise
// at 10 Hz). Averaged over many samples the noise no longer depends on the phase. A straight leg at
// constant speed is unchanged by a centred window.
class SmoothedTrack {
  public:
    SmoothedTrack(const FlightTrack& track, double windowS)
        : track_(track), halfUs_(std::llround(windowS * 0.5e6)) {
        const auto& fixes = track.positions();
        times_.reserve(fixes.size());
        for (const LogPositionSample& f : fixes) {
            times_.push_back(f.timeUtcUs);
            grid_.push_back(track.zone().forward(f.latitudeDeg, f.longitudeDeg));
        }
        integral_.assign(fixes.size(), UtmPoint{});
        for (std::size_t i = 1; i < fixes.size(); ++i) {
            const double dtS = static_cast<double>(times_[i] - times_[i - 1]) * 1e-6;
            integral_[i] = {
                integral_[i - 1].eastingM + 0.5 * dtS * (grid_[i - 1].eastingM + grid_[i].eastingM),
                integral_[i - 1].northingM + 0.5 * dtS * (grid_[i - 1].northingM + grid_[i].northingM)};
        }
    }

    // nullopt where the track does not cover the time itself.
    std::optional<UtmPoint> at(std::int64_t timeUtcUs) const {
        const std::optional<UtmPoint> p = track_.positionAt(timeUtcUs);
        if (!p || halfUs_ <= 0) return p;
        const std::int64_t from = std::max(times_.front(), timeUtcUs - halfUs_);
        const std::int64_t to = std::min(times_.back(), timeUtcUs + halfUs_);
        if (to <= from) return p;
        const UtmPoint a = integralAt(from), b = integralAt(to);
        const double spanS = static_cast<double>(to - from) * 1e-6;
        return UtmPoint{(b.eastingM - a.eastingM) / spanS, (b.northingM - a.northingM) / spanS};
    }

  private:
    UtmPoint integralAt(std::int64_t t) const {
        const auto after = std::upper_bound(times_.begin(), times_.end(), t);
        const std::size_t i = static_cast<std::size_t>(after - times_.begin()) - 1;
        if (i + 1 >= times_.size()) return integral_[i];
        const double f = static_cast<double>(t - times_[i]) / static_cast<double>(times_[i + 1] - times_[i]);
        const UtmPoint p{grid_[i].eastingM + f * (grid_[i + 1].eastingM - grid_[i].eastingM),
                         grid_[i].northingM + f * (grid_[i + 1].northingM - grid_[i].northingM)};
        const double dtS = static_cast<double>(t - times_[i]) * 1e-6;
        return {integral_[i].eastingM + 0.5 * dtS * (grid_[i].eastingM + p.eastingM),
                integral_[i].northingM + 0.5 * dtS * (grid_[i].northingM + p.northingM)};
    }

    const FlightTrack& track_;
    std::int64_t halfUs_;
    std::vector<std::int64_t> times_;
    std::vector<UtmPoint> grid_, integral_;
};

class OffsetCost {
  public:
    OffsetCost(const FlightTrack& track, const std::vector<CameraFix>& fixes, const TimeSyncOptions& options)
        : smoothed_(track, options.trackSmoothingS), fixes_(fixes), options_(options) {
        grid_.reserve(fixes.size());
        for (const CameraFix& f : fixes) grid_.push_back(track.zone().forward(f.latitudeDeg, f.longitudeDeg));
        for (std::size_t i = 0; i < fixes.size(); ++i) used_.push_back(i);
        minCount_ =
            std::max<std::size_t>(static_cast<std::size_t>(options.minFixes),
                                  static_cast<std::size_t>(std::ceil(options.minCoveredFraction *
                                                                     static_cast<double>(fixes.size()))));
    }

    // The fit over the fixes in use that the track covers at this offset.
    Fit operator()(double offsetS) const {
        Fit fit;
        double sumE = 0, sumN = 0, sumSq = 0;
        std::size_t count = 0;
        const auto offsetUs = static_cast<std::int64_t>(std::llround(offsetS * 1e6));
        for (std::size_t i : used_) {
            const std::optional<UtmPoint> p = smoothed_.at(fixes_[i].cameraTimeUs + offsetUs);
            if (!p) continue;
            const double de = grid_[i].eastingM - p->eastingM, dn = grid_[i].northingM - p->northingM;
            sumE += de;
            sumN += dn;
            sumSq += de * de + dn * dn;
            ++count;
        }
        fit.count = static_cast<int>(count);
        if (count < minCount_) return fit;
        const double n = static_cast<double>(count);
        if (options_.solvePositionBias) {
            fit.biasEastM = sumE / n;
            fit.biasNorthM = sumN / n;
            sumSq -= n * (fit.biasEastM * fit.biasEastM + fit.biasNorthM * fit.biasNorthM);
        }
        fit.meanSquareM2 = std::max(0.0, sumSq) / n;
        return fit;
    }

    // From here on only the fixes the track covers over the whole bracket: the set must not change while
    // the refinement compares costs.
    void keepCoveredOver(double fromS, double toS) {
        std::vector<std::size_t> kept;
        const auto fromUs = static_cast<std::int64_t>(std::llround(fromS * 1e6));
        const auto toUs = static_cast<std::int64_t>(std::llround(toS * 1e6));
        for (std::size_t i : used_)
            if (smoothed_.at(fixes_[i].cameraTimeUs + fromUs) && smoothed_.at(fixes_[i].cameraTimeUs + toUs))
                kept.push_back(i);
        used_ = std::move(kept);
    }

  private:
    SmoothedTrack smoothed_;
    const std::vector<CameraFix>& fixes_;
    const TimeSyncOptions& options_;
    std::vector<UtmPoint> grid_;
    std::vector<std::size_t> used_;
    std::size_t minCount_ = 0;
};

// How well a fit at this offset determines it: the track's RMS speed at the fixes, and (Gauss-Newton,
// d(residual)/d(offset) = -velocity) the offset's standard deviation. With the bias solved only the
// velocity's variation about its mean informs the offset.
struct Determination {
    double rmsSpeedMps = 0;
    double uncertaintyS = std::numeric_limits<double>::infinity();
};

Determination determination(const FlightTrack& track, const std::vector<CameraFix>& fixes, double offsetS,
                            const Fit& fit, bool solvedBias) {
    const auto offsetUs = static_cast<std::int64_t>(std::llround(offsetS * 1e6));
    double sumVe = 0, sumVn = 0, sumV2 = 0;
    int count = 0;
    for (const CameraFix& f : fixes) {
        const std::int64_t t = f.cameraTimeUs + offsetUs;
        if (!track.positionAt(t)) continue;
        const UtmPoint v = track.velocityAt(t);
        sumVe += v.eastingM;
        sumVn += v.northingM;
        sumV2 += v.eastingM * v.eastingM + v.northingM * v.northingM;
        ++count;
    }
    Determination d;
    if (count == 0) return d;
    const double n = count;
    d.rmsSpeedMps = std::sqrt(sumV2 / n);
    double information = sumV2;
    if (solvedBias) information -= (sumVe * sumVe + sumVn * sumVn) / n;
    const double sigma2 = fit.meanSquareM2 * n / std::max(1.0, 2 * n - (solvedBias ? 3.0 : 1.0));  // per axis
    // A relative floor: a velocity that does not vary leaves rounding, not information.
    if (information > 1e-9 * sumV2) d.uncertaintyS = std::sqrt(sigma2 / information);
    return d;
}

std::string hoverReason(double speedMps, const TimeSyncOptions& options) {
    return "the track does not move enough to find the time offset: RMS speed " +
           formatTrackNumber("%.2f", speedMps) + " m/s at the camera's GPS fixes (needs " +
           formatTrackNumber("%.2g", options.minRmsSpeedMps) +
           " m/s; a hover tells no times apart); give the offset with --time-offset-s";
}

// Either the fixes are too few or too noisy for the movement, or the velocity does not vary (one straight
// leg: a time offset and a position bias look alike); the figures tell which.
std::string undeterminedReason(double uncertaintyS, const Fit& fit, const TimeSyncOptions& options) {
    return "the time offset is not determined: uncertainty " +
           (std::isfinite(uncertaintyS) ? formatTrackNumber("%.3g", uncertaintyS) + " s"
                                        : std::string("unbounded")) +
           " (limit " + formatTrackNumber("%.3g", options.maxUncertaintyS) + " s) from " +
           std::to_string(fit.count) + " camera GPS fixes with a residual RMS of " +
           formatTrackNumber("%.3g", std::sqrt(fit.meanSquareM2)) + " m" +
           (options.solvePositionBias
                ? std::string("; a track whose velocity hardly varies (one straight leg) cannot "
                              "tell a time offset from a position bias")
                : std::string()) +
           "; give the offset with --time-offset-s";
}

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

TimeOffsetEstimate estimateTimeOffset(const FlightTrack& track, const std::vector<CameraFix>& givenFixes,
                                      double searchRangeS, const TimeSyncOptions& options) {
    const int given = static_cast<int>(givenFixes.size());
    // A fix without coordinates (a camera that had no GPS yet writes zeros or NaN) tells nothing.
    std::vector<CameraFix> fixes;
    fixes.reserve(givenFixes.size());
    for (const CameraFix& f : givenFixes)
        if (f.latitudeDeg >= -80 && f.latitudeDeg <= 84 && f.longitudeDeg >= -180 && f.longitudeDeg <= 180 &&
            !(f.latitudeDeg == 0 && f.longitudeDeg == 0))
            fixes.push_back(f);
    const std::string advice = "; give the offset with --time-offset-s";
    const int valid = static_cast<int>(fixes.size());
    if (valid < options.minFixes)
        return refused(
            "only " + std::to_string(valid) + " camera GPS fixes to find the time offset from (needs " +
                std::to_string(options.minFixes) + ")" +
                (valid < given ? "; " + std::to_string(given - valid) + " more have no valid coordinates"
                               : std::string()) +
                advice,
            given);
    const auto [firstFix, lastFix] = std::minmax_element(
        fixes.begin(), fixes.end(),
        [](const CameraFix& a, const CameraFix& b) { return a.cameraTimeUs < b.cameraTimeUs; });
    const double spanS = static_cast<double>(lastFix->cameraTimeUs - firstFix->cameraTimeUs) * 1e-6;
    if (spanS < options.minSpanS)
        return refused("the camera GPS fixes span only " + formatTrackNumber("%.3g", spanS) + " s (needs " +
                           formatTrackNumber("%.3g", options.minSpanS) + " s) to find the time offset" +
                           advice,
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
    const std::string range = formatTrackNumber("%.4g", options.searchCentreS) + " +- " +
                              formatTrackNumber("%.4g", searchRangeS) + " s";
    if (!std::isfinite(best.meanSquareM2))
        return refused("the flight log covers too few of the camera's GPS fixes at any time offset in " +
                           range + " (the log and the frames may be from different flights)",
                       given);
    if (std::sqrt(best.meanSquareM2) > options.maxResidualRmsM)
        return refused("the camera's GPS fixes do not follow the flight log's track: residual RMS " +
                           formatTrackNumber("%.3g", std::sqrt(best.meanSquareM2)) +
                           " m at the best time offset in " + range + " (limit " +
                           formatTrackNumber("%.3g", options.maxResidualRmsM) +
                           " m; the log and the frames may be from different flights)",
                       given);
    // A hover or a straight leg first: their flat cost puts the best offset anywhere, the edge included.
    const double coarseS = options.searchCentreS + static_cast<double>(bestK) * step;
    const Determination coarse = determination(track, fixes, coarseS, best, options.solvePositionBias);
    if (coarse.rmsSpeedMps < options.minRmsSpeedMps)
        return refused(hoverReason(coarse.rmsSpeedMps, options), given);
    if (!(coarse.uncertaintyS <= options.maxUncertaintyS))
        return refused(undeterminedReason(coarse.uncertaintyS, best, options), given);
    if (bestK == -steps || bestK == steps)
        return refused("the best time offset lies at the edge of the search range " + range +
                           ": widen the search" + advice,
                       given);

    // Golden section in the grid step around the best point.
    double lo = coarseS - step, hi = coarseS + step;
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
    const Fit fit = cost(offsetS);
    if (!std::isfinite(fit.meanSquareM2))
        return refused("the flight log covers too few of the camera's GPS fixes near the best time offset",
                       given);
    const Determination d = determination(track, fixes, offsetS, fit, options.solvePositionBias);

    TimeOffsetEstimate e;
    e.estimated = true;
    e.fixesGiven = given;
    e.fixesUsed = fit.count;
    e.offsetS = offsetS;
    e.residualRmsM = std::sqrt(fit.meanSquareM2);
    e.biasEastM = fit.biasEastM;
    e.biasNorthM = fit.biasNorthM;
    e.rmsSpeedMps = d.rmsSpeedMps;
    e.uncertaintyS = d.uncertaintyS;
    if (!(e.uncertaintyS <= options.maxUncertaintyS)) {
        e.reason = undeterminedReason(e.uncertaintyS, fit, options);
        return e;
    }
    e.ok = true;
    return e;
}

std::string describeTimeOffset(const TimeOffsetEstimate& e) {
    std::string text = "time offset " + formatTrackNumber("%.3f", e.offsetS) + " s";
    if (!e.estimated) return text + " (given)";
    text += " +- " + formatTrackNumber("%.3f", e.uncertaintyS) + " s (estimated from " +
            std::to_string(e.fixesUsed) + " of " + std::to_string(e.fixesGiven) +
            " camera GPS fixes, residual RMS " + formatTrackNumber("%.2f", e.residualRmsM) + " m";
    if (e.biasEastM != 0 || e.biasNorthM != 0)
        text += ", receiver bias " + formatTrackNumber("%.2f", e.biasEastM) + " m east, " +
                formatTrackNumber("%.2f", e.biasNorthM) + " m north";
    return text + ")";
}

}  // namespace spectramap
