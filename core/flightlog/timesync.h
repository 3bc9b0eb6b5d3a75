#pragma once
// The camera's clock against GPS time: one constant offset (camera clock + offset = GPS time), given or
// estimated by sliding the camera's own GPS fixes (the Cuvis GPS record) along the log's track until they
// fit best.
//
// Estimate: the mean squared horizontal distance between the fixes and the track at the shifted times, on a
// coarse grid over centre +- range, then a golden-section refinement to toleranceS. With solvePositionBias a
// constant east/north difference between the two receivers is removed first (two GPS receivers disagree by a
// metre or two, and on a straight leg such a bias would read as a time offset of bias / speed); the
// lawnmower's legs in opposite directions tell the two apart. The statistical uncertainty of the offset
// comes from the residuals and how much the velocity varies over the fixes; a track that does not move
// enough (a hover), or whose velocity does not vary (one straight leg, with the bias solved), is refused.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "flightlog/flighttrack.h"

namespace spectramap {

// One of the camera's own GPS fixes, on the camera's clock.
struct CameraFix {
    std::int64_t cameraTimeUs = 0;
    double latitudeDeg = 0;
    double longitudeDeg = 0;
    std::optional<double> altitudeMslM;  // not used: the fit is horizontal
};

struct TimeSyncOptions {
    double searchCentreS = 0;  // the offset the search is centred on (a camera clock known to be far off)
    double coarseStepS = 0.1;  // the grid: well inside the cost's basin (seconds wide at survey speeds)
    double toleranceS = 1e-4;  // the refinement's bracket
    int minFixes = 10;
    double minSpanS = 10;             // the fixes' time span
    double minCoveredFraction = 0.5;  // of the fixes the track must cover at a tried offset
    double minRmsSpeedMps = 1.0;      // below: a hover, the positions do not tell times apart
    double maxUncertaintyS = 0.05;    // a larger statistical uncertainty is refused
    // Two receivers on one drone agree to a few metres: a worse fit is the wrong log (or the wrong frames).
    double maxResidualRmsM = 10;
    bool solvePositionBias = true;
    // The track is compared averaged over this window (see timesync.cpp: the log's noise would otherwise
    // pull the estimate towards offsets between its samples); 0 compares the interpolated track itself.
    double trackSmoothingS = 1.0;
};

struct TimeOffsetEstimate {
    bool ok = false;
    std::string reason;       // why it was refused, when !ok
    bool estimated = false;   // false: given by the user (--time-offset-s)
    double offsetS = 0;       // camera clock + offset = GPS time
    double uncertaintyS = 0;  // one standard deviation, from the residuals
    double residualRmsM = 0;  // horizontal RMS distance of the fixes from the track at the offset
    double biasEastM = 0, biasNorthM = 0;  // camera fix minus track (0 unless solvePositionBias)
    double rmsSpeedMps = 0;                // the track's speed at the fixes
    int fixesUsed = 0;
    int fixesGiven = 0;
};

// searchRangeS: the offsets tried are options.searchCentreS +- searchRangeS.
TimeOffsetEstimate estimateTimeOffset(const FlightTrack& track, const std::vector<CameraFix>& fixes,
                                      double searchRangeS, const TimeSyncOptions& options = {});
// A given offset: no estimate.
TimeOffsetEstimate givenTimeOffset(double offsetS);
// "time offset 3.217 s +- 0.004 s (estimated from 600 camera fixes, residual RMS 0.52 m)" for the import.
std::string describeTimeOffset(const TimeOffsetEstimate& estimate);

}  // namespace spectramap
