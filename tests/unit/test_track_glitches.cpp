// GPS glitches of impossible speed are dropped with a named warning; fast but possible flight is not.
#include <gtest/gtest.h>

#include "flightlog/flighttrack.h"
#include "flightlog/trackglitches.h"
#include "synthetic_flight.h"

using namespace spectramap;
using namespace spectramap::synthetic;

namespace {

// A straight leg north at 5 m/s, fixes at 5 Hz.
FlightLog straightLog(int fixes = 50, double speedMps = 5, double rateHz = 5) {
    FlightLog log;
    for (int i = 0; i < fixes; ++i) log.positions.push_back(fixAt({0, speedMps * i / rateHz}, i / rateHz));
    return log;
}

}  // namespace

TEST(TrackGlitches, SingleOutlierBetweenGoodFixesIsDroppedWithItsSpeed) {
    FlightLog log = straightLog();
    log.positions[20] = fixAt({412, 20}, 4.0);  // 412 m east of the leg for one fix
    const GlitchFilterResult r = dropGpsGlitches(log.positions);
    EXPECT_EQ(r.droppedFixes, 1);
    ASSERT_EQ(r.kept.size(), 49u);
    ASSERT_EQ(r.warnings.size(), 1u);
    // 412 grid metres are 412.1 on the ground here (the UTM scale 0.99975): 2060 or 2061 m/s.
    EXPECT_EQ(
        r.warnings[0].rfind(
            "GPS glitch: 1 fix at " + formatTrackTime(utcUs(4.0)) + " dropped, 412 m in 0.2 s = 206", 0),
        0u)
        << r.warnings[0];
    // The track goes straight through: at the glitch's time it is on the leg.
    const FlightTrack track(log);
    const auto s = track.at(utcUs(4.0));
    ASSERT_TRUE(s);
    const Point p = gridOf(s->latitudeDeg, s->longitudeDeg);
    EXPECT_NEAR(p.eastM, 0, 0.01);
    EXPECT_NEAR(p.northM, 20, 0.01);
    EXPECT_EQ(track.warnings().size(), 2u);  // the glitch and "no yaw in the log"
}

TEST(TrackGlitches, RunOfFixesIsOneWarning) {
    FlightLog log = straightLog();
    for (int i = 10; i < 13; ++i) log.positions[i] = fixAt({300, 5.0 * i / 5}, i / 5.0);
    const GlitchFilterResult r = dropGpsGlitches(log.positions);
    EXPECT_EQ(r.droppedFixes, 3);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].rfind("GPS glitch: 3 fixes at " + formatTrackTime(utcUs(2.0)) + " .. " +
                                      formatTrackTime(utcUs(2.4)) + " dropped, 300 m in 0.2 s = 1500 m/s",
                                  0),
              0u)
        << r.warnings[0];
}

TEST(TrackGlitches, FirstFixOutlierIsDropped) {
    FlightLog log = straightLog();
    log.positions[0] = fixAt({-500, 0}, 0);
    const GlitchFilterResult r = dropGpsGlitches(log.positions);
    EXPECT_EQ(r.droppedFixes, 1);
    ASSERT_EQ(r.kept.size(), 49u);
    EXPECT_EQ(r.kept.front().timeUtcUs, utcUs(0.2));
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("the first fix"), std::string::npos) << r.warnings[0];
}

TEST(TrackGlitches, JumpThatStaysIsKeptWithAWarning) {
    FlightLog log = straightLog();
    for (int i = 25; i < 50; ++i) log.positions[i] = fixAt({800, 5.0 * i / 5}, i / 5.0);  // resumes elsewhere
    const GlitchFilterResult r = dropGpsGlitches(log.positions);
    EXPECT_EQ(r.droppedFixes, 0);
    EXPECT_EQ(r.kept.size(), 50u);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("GPS jump at"), std::string::npos) << r.warnings[0];
    EXPECT_NE(r.warnings[0].find("kept; check the log"), std::string::npos) << r.warnings[0];
}

TEST(TrackGlitches, FastButPossibleFlightIsKept) {
    // 40 m/s (a fast fixed wing) at 10 Hz: below the 60 m/s limit.
    const GlitchFilterResult r = dropGpsGlitches(straightLog(100, 40, 10).positions);
    EXPECT_EQ(r.droppedFixes, 0);
    EXPECT_TRUE(r.warnings.empty());
    // The same fixes with a 30 m/s limit: the filter does see the speed (and, never returning, keeps it).
    GlitchFilterOptions slow;
    slow.maxSpeedMps = 30;
    EXPECT_FALSE(dropGpsGlitches(straightLog(100, 40, 10).positions, slow).warnings.empty());
}

TEST(TrackGlitches, RepeatedTimeIsDropped) {
    FlightLog log = straightLog(10);
    log.positions.insert(log.positions.begin() + 5, log.positions[4]);
    const GlitchFilterResult r = dropGpsGlitches(log.positions);
    EXPECT_EQ(r.droppedFixes, 1);
    EXPECT_EQ(r.kept.size(), 10u);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_NE(r.warnings[0].find("does not follow the previous fix in time"), std::string::npos);
}
