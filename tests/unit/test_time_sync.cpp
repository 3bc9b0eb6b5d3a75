// The camera clock's offset from GPS time, found by sliding the camera's own GPS fixes along the log's track:
// a lawnmower at 5 m/s with a true offset of 3.217 s, the camera's fixes noisy, sparse or biased; refusals
// for a hover, one straight leg, too few fixes, an offset outside the search and fixes from another flight.
#include <gtest/gtest.h>

#include <cmath>

#include "flightlog/flighttrack.h"
#include "flightlog/timesync.h"
#include "synthetic_flight.h"

using namespace spectramap;
using namespace spectramap::synthetic;

namespace {

constexpr double kTrueOffsetS = 3.217;

struct Case {
    int legs = 6;  // 200 m legs, 20 m apart, at 5 m/s: 44 s each
    double logRateHz = 10;
    double logNoiseM = 0;  // the drone's GPS
    double cameraRateHz = 5;
    double cameraNoiseM = 0;  // per coordinate
    Point biasM;
    unsigned seed = 7;
};

TimeOffsetEstimate estimate(const Case& c, const TimeSyncOptions& options = {}, double rangeS = 10) {
    const PolylinePath path = lawnmower(200, 20, c.legs, 5);
    const FlightTrack track(logOf(path, c.logRateHz, c.logNoiseM, c.seed));
    const auto fixes = cameraFixesOf(path, c.cameraRateHz, kTrueOffsetS, c.cameraNoiseM, c.seed + 1, 5,
                                     path.durationS() - 5, c.biasM);
    return estimateTimeOffset(track, fixes, rangeS, options);
}

}  // namespace

TEST(TimeSync, ExactFixesGiveTheOffsetToTheMillisecond) {
    const TimeOffsetEstimate e = estimate({});
    ASSERT_TRUE(e.ok) << e.reason;
    EXPECT_TRUE(e.estimated);
    EXPECT_NEAR(e.offsetS, kTrueOffsetS, 0.001);
    EXPECT_LT(e.residualRmsM, 0.1);  // only the log's corner cutting at the turns
    EXPECT_NEAR(e.rmsSpeedMps, 5, 0.2);
    EXPECT_EQ(e.fixesUsed, e.fixesGiven);
}

TEST(TimeSync, OneMetreNoiseAtTenHertzWithinTenMilliseconds) {
    // 11 legs (8 min), 4800 fixes: one fix tells the time to 1 m / 5 m/s = 0.2 s, all of them to ~3 ms.
    Case c;
    c.legs = 11;
    c.cameraRateHz = 10;
    c.cameraNoiseM = 1.0;
    c.logNoiseM = 0.3;
    const TimeOffsetEstimate e = estimate(c);
    ASSERT_TRUE(e.ok) << e.reason;
    EXPECT_NEAR(e.offsetS, kTrueOffsetS, 0.010);
    // sqrt(2) * 1 m of camera noise, and the log's own.
    EXPECT_NEAR(e.residualRmsM, std::sqrt(2 * (1.0 + 0.09)), 0.15);
    EXPECT_LT(e.uncertaintyS, 0.005);
    EXPECT_GT(e.uncertaintyS, 0.001);
    EXPECT_LT(std::abs(e.offsetS - kTrueOffsetS), 4 * e.uncertaintyS);
}

TEST(TimeSync, NoiseInTheLogDoesNotPullTowardsHalfSampleOffsets) {
    // Both receivers fix on whole tenths of a second: at the true offset each camera fix meets one noisy log
    // fix, half a sample off it meets the mean of two (less noise). Compared unsmoothed, 0.3 m of log noise
    // pulls the estimate ~30 ms off; against the track averaged over 1 s it stays within a millisecond.
    Case c;
    c.logNoiseM = 0.3;
    c.cameraRateHz = 10;
    const TimeOffsetEstimate e = estimate(c);
    ASSERT_TRUE(e.ok) << e.reason;
    EXPECT_NEAR(e.offsetS, kTrueOffsetS, 0.002);
    TimeSyncOptions raw;
    raw.trackSmoothingS = 0;
    const TimeOffsetEstimate pulled = estimate(c, raw);
    ASSERT_TRUE(pulled.ok) << pulled.reason;
    EXPECT_GT(std::abs(pulled.offsetS - kTrueOffsetS), 0.010);
}

TEST(TimeSync, TwoMetreNoiseOnALongFlightWithinTenMilliseconds) {
    // 27 legs (20 min) at 10 Hz: 2 m / 5 m/s / sqrt(11800) = 3.7 ms.
    Case c;
    c.legs = 27;
    c.cameraRateHz = 10;
    c.cameraNoiseM = 2.0;
    const TimeOffsetEstimate e = estimate(c);
    ASSERT_TRUE(e.ok) << e.reason;
    EXPECT_NEAR(e.offsetS, kTrueOffsetS, 0.010);
    EXPECT_NEAR(e.residualRmsM, 2 * std::sqrt(2.0), 0.15);
}

TEST(TimeSync, OneHertzCameraGpsWithinTenMilliseconds) {
    // 14 legs (10 min), 600 fixes at 0.5 m: 0.5 / 5 / sqrt(600) = 4 ms.
    Case c;
    c.legs = 14;
    c.cameraRateHz = 1;
    c.cameraNoiseM = 0.5;
    const TimeOffsetEstimate e = estimate(c);
    ASSERT_TRUE(e.ok) << e.reason;
    EXPECT_NEAR(e.offsetS, kTrueOffsetS, 0.010);
    EXPECT_LT(e.uncertaintyS, 0.008);
}

TEST(TimeSync, ReceiverBiasIsSolvedNotReadAsTime) {
    Case c;
    c.cameraNoiseM = 0.5;
    c.biasM = {2.0, -1.5};
    const TimeOffsetEstimate e = estimate(c);
    ASSERT_TRUE(e.ok) << e.reason;
    EXPECT_NEAR(e.offsetS, kTrueOffsetS, 0.010);
    EXPECT_NEAR(e.biasEastM, 2.0, 0.1);
    EXPECT_NEAR(e.biasNorthM, -1.5, 0.1);
    EXPECT_LT(e.residualRmsM, 1.0);
    EXPECT_NE(describeTimeOffset(e).find("receiver bias "), std::string::npos) << describeTimeOffset(e);
}

TEST(TimeSync, HoverIsRefused) {
    // Two minutes over one point: the drone's GPS wanders by decimetres, the camera's by a metre.
    FlightLog log;
    Noise noise(3);
    for (int i = 0; i <= 1200; ++i)
        log.positions.push_back(fixAt({noise.gaussian(0.3), noise.gaussian(0.3)}, i / 10.0));
    const FlightTrack track(log);
    std::vector<CameraFix> fixes;
    for (int i = 10; i < 110; ++i) {
        const LogPositionSample s = fixAt({noise.gaussian(1), noise.gaussian(1)}, i);
        fixes.push_back({s.timeUtcUs - 3217000, s.latitudeDeg, s.longitudeDeg, s.altitudeMslM});
    }
    const TimeOffsetEstimate e = estimateTimeOffset(track, fixes, 10);
    EXPECT_FALSE(e.ok);
    EXPECT_NE(e.reason.find("the track does not move enough to find the time offset"), std::string::npos)
        << e.reason;
    EXPECT_NE(e.reason.find("--time-offset-s"), std::string::npos);
}

TEST(TimeSync, OneStraightLegCannotTellTimeFromBias) {
    const PolylinePath leg({{0, 0}, {0, 600}}, 5);
    const FlightTrack track(logOf(leg, 10));
    const auto fixes = cameraFixesOf(leg, 5, kTrueOffsetS, 0, 1, 5, leg.durationS() - 5);
    const TimeOffsetEstimate withBias = estimateTimeOffset(track, fixes, 10);
    EXPECT_FALSE(withBias.ok);
    EXPECT_NE(withBias.reason.find("the time offset is not determined"), std::string::npos)
        << withBias.reason;
    // Trusting the two receivers to agree, the leg does determine it.
    TimeSyncOptions noBias;
    noBias.solvePositionBias = false;
    const TimeOffsetEstimate trusted = estimateTimeOffset(track, fixes, 10, noBias);
    ASSERT_TRUE(trusted.ok) << trusted.reason;
    EXPECT_NEAR(trusted.offsetS, kTrueOffsetS, 0.001);
}

TEST(TimeSync, TooFewOrTooShortFixesAreRefused) {
    const PolylinePath path = lawnmower(200, 20, 2, 5);
    const FlightTrack track(logOf(path, 10));
    const auto few = cameraFixesOf(path, 1, kTrueOffsetS, 0, 1, 10, 14);
    const TimeOffsetEstimate e = estimateTimeOffset(track, few, 10);
    EXPECT_FALSE(e.ok);
    EXPECT_EQ(e.reason.rfind("only 5 camera GPS fixes", 0), 0u) << e.reason;
    // Fixes without coordinates (a camera before its first GPS fix writes zeros) do not count.
    auto blank = cameraFixesOf(path, 1, kTrueOffsetS, 0, 1, 10, 60);
    for (std::size_t i = 5; i < blank.size(); ++i) blank[i].latitudeDeg = blank[i].longitudeDeg = 0;
    const TimeOffsetEstimate b = estimateTimeOffset(track, blank, 10);
    EXPECT_FALSE(b.ok);
    EXPECT_EQ(b.reason.rfind(
                  "only 5 camera GPS fixes to find the time offset from (needs 10); 46 more have no valid "
                  "coordinates",
                  0),
              0u)
        << b.reason;
    const auto brief = cameraFixesOf(path, 10, kTrueOffsetS, 0, 1, 10, 15);
    const TimeOffsetEstimate s = estimateTimeOffset(track, brief, 10);
    EXPECT_FALSE(s.ok);
    EXPECT_NE(s.reason.find("span only "), std::string::npos) << s.reason;
}

TEST(TimeSync, OffsetOutsideTheSearchIsRefusedAndACentreFindsIt) {
    EXPECT_NE(estimate({}, {}, 2).reason.find("edge of the search range 0 +- 2 s"), std::string::npos);
    TimeSyncOptions centred;
    centred.searchCentreS = 4;
    const TimeOffsetEstimate e = estimate({}, centred, 2);
    ASSERT_TRUE(e.ok) << e.reason;
    EXPECT_NEAR(e.offsetS, kTrueOffsetS, 0.001);
}

TEST(TimeSync, FixesFromAnotherFlightAreRefused) {
    const PolylinePath path = lawnmower(200, 20, 4, 5);
    const FlightTrack track(logOf(path, 10));
    auto fixes = cameraFixesOf(path, 5, kTrueOffsetS, 0, 1, 5, path.durationS() - 5, {700, 300});
    // Another place, the same times: the bias would swallow a constant shift, so it is off here.
    TimeSyncOptions noBias;
    noBias.solvePositionBias = false;
    const TimeOffsetEstimate far = estimateTimeOffset(track, fixes, 10, noBias);
    EXPECT_FALSE(far.ok);
    EXPECT_NE(far.reason.find("do not follow the flight log's track"), std::string::npos) << far.reason;
    // Another day: no offset in the range overlaps the log.
    for (CameraFix& f : fixes) f.cameraTimeUs += 86400LL * 1000000;
    const TimeOffsetEstimate otherDay = estimateTimeOffset(track, fixes, 10);
    EXPECT_FALSE(otherDay.ok);
    EXPECT_NE(otherDay.reason.find("covers too few of the camera's GPS fixes"), std::string::npos)
        << otherDay.reason;
}

TEST(TimeSync, GivenOffsetSkipsTheEstimate) {
    const TimeOffsetEstimate e = givenTimeOffset(-1.5);
    EXPECT_TRUE(e.ok);
    EXPECT_FALSE(e.estimated);
    EXPECT_EQ(describeTimeOffset(e), "time offset -1.500 s (given)");
}

TEST(TimeSync, TooNoisyForTheFlightIsRefusedWithTheFigures) {
    // 8 m of camera GPS noise at 1 Hz over two legs: 8 / 5 / sqrt(70) = 0.19 s, beyond the 50 ms limit.
    const PolylinePath path = lawnmower(200, 20, 2, 5);
    const FlightTrack track(logOf(path, 10));
    const auto fixes = cameraFixesOf(path, 1, kTrueOffsetS, 8, 5, 5, path.durationS() - 5);
    TimeSyncOptions wide;
    wide.maxResidualRmsM = 30;
    const TimeOffsetEstimate e = estimateTimeOffset(track, fixes, 10, wide);
    EXPECT_FALSE(e.ok);
    EXPECT_NE(e.reason.find("the time offset is not determined: uncertainty 0."), std::string::npos)
        << e.reason;
    EXPECT_NE(e.reason.find("camera GPS fixes with a residual RMS of 1"), std::string::npos) << e.reason;
}
