// The ArduPilot DataFlash reader on logs written by the tests' DataFlash writer, and on hand-built bytes.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <string>

#include "dataflashwriter.h"
#include "errors.h"
#include "flightlog/cameramounting.h"
#include "flightlog/dataflashreader.h"
#include "flightlog/flightlogreader.h"
#include "flightlog/logangles.h"
#include "util/error.h"

namespace spectramap {
namespace {

using test::DataFlashWriter;

constexpr int kWeek = 2300;                 // 2024-02-04 (a Sunday) .. 2024-02-10
constexpr double kWeekMs = 123456789;       // Tuesday 10:17:36.789 GPS time
constexpr std::int64_t kBootUs = 50000000;  // the GPS message's TimeUS

// 2024-02-04T00:00:00Z is 1707004800 s; GPS runs 18 s ahead of UTC.
constexpr std::int64_t kUtcUs = (1707004800LL - 18) * 1000000 + 123456789LL * 1000;

std::string smallLog() {
    DataFlashWriter w;
    test::defineArduPilotFormats(w);
    // No fix yet (Status 1): dropped with a warning, no UTC from it.
    w.write(130, {double(kBootUs - 200000), 0.0, 1.0, 0.0, 0.0, 0.0, 99.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                  0.0});
    w.write(130, {double(kBootUs), 0.0, 3.0, kWeekMs, double(kWeek), 12.0, 0.8, 47.3977419, 8.5455942, 488.01,
                  5.5, 90.0, 0.1, 0.0, 1.0});
    w.write(131, {double(kBootUs + 20000), 0.0, 10.0, 0.0, -5.0, 0.0, 45.0, 0.0, 0.0, 1.0});
    w.write(133, {double(kBootUs + 10000), 0.0, 12.5, 101000.0, 20.0, 0.0, 0.0, 0.0, 0.0, 1.0});
    w.write(130, {double(kBootUs + 200000), 0.0, 3.0, kWeekMs + 200, double(kWeek), 12.0, 0.8, 47.3977500,
                  8.5456000, 489.0, 5.5, 90.0, 0.1, 0.0, 1.0});
    // A second receiver (I = 1) is left out.
    w.write(130, {double(kBootUs + 210000), 1.0, 3.0, kWeekMs + 210, double(kWeek), 12.0, 0.8, 1.0, 1.0, 1.0,
                  0.0, 0.0, 0.0, 0.0, 1.0});
    return w.bytes();
}

TEST(DataFlashReader, GpsWeekToUtc) {
    // GPS week 0 began 1980-01-06T00:00:00Z = 315964800 s Unix; 18 leap seconds since.
    EXPECT_EQ(gpsWeekMsToUtcUs(0, 0), (315964800LL - 18) * 1000000);
    EXPECT_EQ(gpsWeekMsToUtcUs(kWeek, std::int64_t(kWeekMs)), kUtcUs);
}

TEST(DataFlashReader, ReadsGpsAttitudeAndBaro) {
    const FlightLog log = readFlightLogBytes(smallLog(), "/x/flight.bin");
    EXPECT_EQ(log.format, "ArduPilot DataFlash");
    ASSERT_EQ(log.positions.size(), 2u);
    EXPECT_EQ(log.positions[0].timeUtcUs, kUtcUs);
    EXPECT_EQ(log.positions[1].timeUtcUs, kUtcUs + 200000);
    EXPECT_NEAR(log.positions[0].latitudeDeg, 47.3977419, 1e-9);
    EXPECT_NEAR(log.positions[0].longitudeDeg, 8.5455942, 1e-9);
    EXPECT_NEAR(log.positions[0].altitudeMslM, 488.01, 1e-9);  // 'e': centimetres
    EXPECT_NEAR(*log.positions[0].courseDeg, 90, 1e-6);
    EXPECT_NEAR(*log.positions[0].groundSpeedMps, 5.5, 1e-6);
    ASSERT_TRUE(log.positions[0].heightAboveTakeoffM);
    EXPECT_NEAR(*log.positions[0].heightAboveTakeoffM, 12.5, 1e-6);  // BARO Alt nearest in time
    ASSERT_EQ(log.attitudes.size(), 1u);
    EXPECT_EQ(log.attitudes[0].timeUtcUs, kUtcUs + 20000);
    const EulerDeg e = eulerDegFromQuaternion(
        {log.attitudes[0].qw, log.attitudes[0].qx, log.attitudes[0].qy, log.attitudes[0].qz});
    EXPECT_NEAR(e.rollDeg, 10, 1e-9);
    EXPECT_NEAR(e.pitchDeg, -5, 1e-9);
    EXPECT_NEAR(e.yawDeg, 45, 1e-9);
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_EQ(log.warnings[0], "1 GPS message(s) without a 3D fix were dropped");
}

// The gimbal's inverse of the mounting's attitudeFromEuler.
TEST(DataFlashReader, EulerFromQuaternionInvertsAttitudeFromEuler) {
    const EulerDeg e = eulerDegFromQuaternion(attitudeFromEuler(200, 30, -40));
    EXPECT_NEAR(e.yawDeg, 200, 1e-9);
    EXPECT_NEAR(e.pitchDeg, 30, 1e-9);
    EXPECT_NEAR(e.rollDeg, -40, 1e-9);
}

TEST(DataFlashReader, UnknownIdIsSkippedWithWarning) {
    std::string bytes = smallLog();
    // An id no FMT describes, with junk after it, before the last messages: skipped to the next head.
    bytes += "xyz";  // three bytes that are no message head
    const std::size_t at = bytes.size();
    bytes += std::string("\xA3\x95\x07junk", 7);
    DataFlashWriter tail;
    test::defineArduPilotFormats(tail);
    bytes += tail.bytes();
    const FlightLog log = readFlightLogBytes(bytes, "/x/flight.bin");
    EXPECT_EQ(log.positions.size(), 2u);
    ASSERT_EQ(log.warnings.size(), 3u);
    EXPECT_EQ(log.warnings[0], "3 byte(s) that are not a message were skipped (torn or corrupt data)");
    EXPECT_EQ(log.warnings[1],
              "1 message(s) with an id no FMT describes were skipped, the first: unknown message "
              "id 7 at byte " +
                  std::to_string(at));
}

void expectError(const std::string& bytes, const std::string& message) {
    EXPECT_TRUE(
        test::contains(test::errorOf([&] { (void)readFlightLogBytes(bytes, "/x/bad.bin"); }), message));
}

// Cut after data was read: the messages before the cut stay, with a warning; cut before any: an error.
TEST(DataFlashReader, TruncatedMessageNamesTheByte) {
    const std::string bytes = smallLog();
    const std::string cut = bytes.substr(0, bytes.size() - 5);
    const FlightLog whole = readFlightLogBytes(bytes, "/x/whole.bin");
    const FlightLog partial = readFlightLogBytes(cut, "/x/cut.bin");
    ASSERT_LE(partial.positions.size(), whole.positions.size());
    for (std::size_t i = 0; i < partial.positions.size(); ++i)
        EXPECT_EQ(partial.positions[i].timeUtcUs, whole.positions[i].timeUtcUs);
    const std::string expected = "cut short at byte " + std::to_string(cut.size()) + ": a GPS message of";
    EXPECT_TRUE(std::any_of(partial.warnings.begin(), partial.warnings.end(), [&](const std::string& w) {
        return test::contains(w, expected);
    })) << expected;
    DataFlashWriter w;
    w.defineFormat(130, "GPS", "QBB", "TimeUS,I,Status");
    std::string onlyFormats = w.bytes();
    onlyFormats += std::string("\xA3\x95\x82\x01", 4);  // a GPS message cut after one byte of its body
    expectError(onlyFormats,
                "/x/bad.bin: truncated at byte " + std::to_string(onlyFormats.size()) + " (a GPS message of");
}

TEST(DataFlashReader, MalformedFmtIsAnError) {
    DataFlashWriter w;
    w.defineFormat(130, "GPS", "QBB", "TimeUS,I,Status");
    w.bytes()[89 + 9 + 2] = 'X';  // the FMT's format field, 9 bytes into it: 'X' is no format character
    expectError(w.bytes(), "FMT at byte 89 for id 130 (GPS): unknown format character 'X'");
    DataFlashWriter lengths;
    lengths.defineFormat(131, "ATT", "Qcc", "TimeUS,Roll,Pitch");
    lengths.bytes()[89 + 4] = 20;  // Length says 20, the format is 3 + 8 + 2 + 2 = 15 bytes
    expectError(lengths.bytes(), "format \"Qcc\" is 15 bytes but Length says 20");
    DataFlashWriter names;
    names.defineFormat(132, "POS", "QLL", "TimeUS,Lat");
    expectError(names.bytes(), "2 column names for 3 format characters");
}

// Found by fuzz_dataflash: a TimeUS of 1.8e19 overflowed the conversion to microseconds (undefined
// behaviour). Times outside [0, 1e16) us are dropped and counted.
TEST(DataFlashReader, ImpossibleTimesAreDroppedWithWarning) {
    std::string bytes = smallLog();
    DataFlashWriter more;
    test::defineArduPilotFormats(more);
    more.write(131, {1.8e19, 0.0, 10.0, 0.0, -5.0, 0.0, 45.0, 0.0, 0.0, 1.0});
    more.write(130, {1.8e19, 0.0, 3.0, kWeekMs, double(kWeek), 12.0, 0.8, 47.0, 8.0, 488.0, 5.5, 90.0, 0.1,
                     0.0, 1.0});
    bytes += more.bytes();
    const FlightLog log = readFlightLogBytes(bytes, "/x/flight.bin");
    EXPECT_EQ(log.positions.size(), 2u);
    EXPECT_EQ(log.attitudes.size(), 1u);
    ASSERT_EQ(log.warnings.size(), 2u);
    EXPECT_EQ(log.warnings[1],
              "2 sample(s) with an impossible time (negative or after the year 2286) dropped");
}

TEST(DataFlashReader, NoFixIsAnError) {
    DataFlashWriter w;
    test::defineArduPilotFormats(w);
    w.write(131, {1e6, 0.0, 1.0, 0.0, 2.0, 0.0, 3.0, 0.0, 0.0, 1.0});
    expectError(w.bytes(), "has no GPS message with a 3D fix");
}

}  // namespace
}  // namespace spectramap
