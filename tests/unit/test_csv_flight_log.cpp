// CSV flight records: the DJI preset found by its header, a column mapping, time formats, bad cells.
#include <gtest/gtest.h>

#include <string>

#include "errors.h"
#include "flightlog/csvflightlog.h"
#include "flightlog/flightlogreader.h"
#include "util/error.h"

namespace spectramap {
namespace {

const std::string kDjiHeader =
    "datetime(utc),latitude,longitude,height_above_takeoff(feet),altitude_above_seaLevel(feet),"
    "compass_heading(degrees),gimbal_heading(degrees),gimbal_pitch(degrees),battery_percent\n";

TEST(CsvFlightLog, DjiPresetFromTheHeaderInMetres) {
    const std::string csv =
        kDjiHeader +
        "2023-05-12 10:15:30.500,0,0,0,1640.4,10,10,0,99\n"  // before the first fix
        "2023-05-12 10:15:31.000,47.3977,8.5456,100,1640.4,359.5,12.5,-90,99\n"
        "2023-05-12 10:15:31.000,47.3977,8.5456,100,1640.4,359.5,12.5,-90,99\n"  // repeated
        "2023-05-12 10:15:32.250,47.3978,8.5457,\"110.5\",1650.9,0.5,14,-88.5,98\n";
    const FlightLog log = readFlightLogBytes(csv, "/x/dji.csv");
    EXPECT_EQ(log.format, "DJI flight record CSV");
    ASSERT_EQ(log.positions.size(), 2u);
    EXPECT_EQ(log.positions[0].timeUtcUs, 1683886531000000);  // 2023-05-12T10:15:31Z
    EXPECT_EQ(log.positions[1].timeUtcUs, 1683886532250000);
    EXPECT_DOUBLE_EQ(log.positions[0].altitudeMslM, 1640.4 * 0.3048);
    EXPECT_DOUBLE_EQ(*log.positions[1].heightAboveTakeoffM, 110.5 * 0.3048);
    ASSERT_EQ(log.headings.size(), 3u);  // a heading is a heading with or without a fix
    EXPECT_DOUBLE_EQ(log.headings[1].headingDeg, 359.5);
    ASSERT_EQ(log.gimbal.size(), 3u);
    EXPECT_DOUBLE_EQ(log.gimbal[2].pitchDeg, -88.5);
    EXPECT_DOUBLE_EQ(*log.gimbal[2].yawDeg, 14);
    ASSERT_EQ(log.warnings.size(), 4u);
    EXPECT_EQ(log.warnings[0], "1 row(s) without a position fix (empty or 0,0) dropped");
    EXPECT_EQ(log.warnings[1],
              "1 position sample(s) at a time already logged were dropped (the first one kept)");
}

// Airdata-style exports: datetime(utc) in whole seconds, rows 100 ms apart by time(millisecond). Each row
// gets its own time (the datetime truncated to the second pins the offset), none is dropped as a repeat.
TEST(CsvFlightLog, DjiWholeSecondDatetimesUseElapsedMilliseconds) {
    std::string csv = "time(millisecond),datetime(utc),latitude,longitude,compass_heading(degrees)\n";
    for (int i = 0; i < 25; ++i) {
        const int ms = 300 + i * 100;               // the recording began at 10:15:29.700
        const int second = 29 + (700 + ms) / 1000;  // truncated, 30 .. 32
        csv += std::to_string(ms) + ",2023-05-12 10:15:" + std::to_string(second) + "," +
               std::to_string(47.3977 + i * 1e-6) + ",8.5456,90\n";
    }
    const FlightLog log = readFlightLogBytes(csv, "/x/dji.csv");
    ASSERT_EQ(log.positions.size(), 25u);
    EXPECT_TRUE(log.warnings.empty());
    EXPECT_EQ(log.positions[0].timeUtcUs, 1683886530000000);   // 10:15:30.000
    EXPECT_EQ(log.positions[24].timeUtcUs, 1683886532400000);  // 10:15:32.400
}

TEST(CsvFlightLog, ColumnMappingWithUnixSeconds) {
    const LogReadOptions options{parseLogColumns("time=t, lat=Lat,lon=Lon,alt=Alt,yaw=Yaw")};
    const std::string csv =
        "t,Lat,Lon,Alt,Yaw\n1713457800.25,52.1,13.2,40,-90\n1713457801,52.2,13.3,41,450\n";
    const FlightLog log = readFlightLogBytes(csv, "/x/log.csv", options);
    EXPECT_EQ(log.format, "CSV");
    ASSERT_EQ(log.positions.size(), 2u);
    EXPECT_EQ(log.positions[0].timeUtcUs, 1713457800250000);
    EXPECT_DOUBLE_EQ(log.positions[0].altitudeMslM, 40);  // metres: the column is not named in feet
    ASSERT_EQ(log.headings.size(), 2u);
    EXPECT_DOUBLE_EQ(log.headings[0].headingDeg, 270);
    EXPECT_DOUBLE_EQ(log.headings[1].headingDeg, 90);
}

TEST(CsvFlightLog, TimeFormats) {
    EXPECT_EQ(parseLogTimeUtcUs("2024-04-18T16:30:00Z"), 1713457800000000);
    EXPECT_EQ(parseLogTimeUtcUs("2024-04-18T16:30:00.123456Z"), 1713457800123456);
    EXPECT_EQ(parseLogTimeUtcUs("2024-04-18T18:30:00+02:00"), 1713457800000000);
    EXPECT_EQ(parseLogTimeUtcUs("2024-04-18T12:30:00-0400"), 1713457800000000);
    EXPECT_EQ(parseLogTimeUtcUs("2024-04-18 16:30:00.5"), 1713457800500000);
    EXPECT_EQ(parseLogTimeUtcUs("1713457800"), 1713457800000000);
    EXPECT_FALSE(parseLogTimeUtcUs("2024-02-30 10:00:00"));
    EXPECT_FALSE(parseLogTimeUtcUs("2024-04-18 25:00:00"));
    EXPECT_FALSE(parseLogTimeUtcUs("2024-04-18T16:30:00+2"));
    EXPECT_FALSE(parseLogTimeUtcUs("yesterday"));
    EXPECT_FALSE(parseLogTimeUtcUs(""));
}

void expectError(const std::string& csv, const LogColumns& columns, const std::string& message) {
    EXPECT_TRUE(test::contains(
        test::errorOf([&] { (void)readFlightLogBytes(csv, "/x/bad.csv", LogReadOptions{columns}); }),
        message));
}

TEST(CsvFlightLog, BadCellsNameLineAndColumn) {
    expectError(kDjiHeader + "2023-05-12 10:15:31,47.3,8.5,1o0,1640,10,10,0,99\n", {},
                "/x/bad.csv: line 2, column 'height_above_takeoff(feet)': \"1o0\" is not a number");
    expectError(kDjiHeader + "12/05/2023 10:15,47.3,8.5,100,1640,10,10,0,99\n", {},
                "line 2, column 'datetime(utc)': \"12/05/2023 10:15\" is not a time");
    expectError(kDjiHeader + "2023-05-12 10:15:31,97.3,8.5,100,1640,10,10,0,99\n", {},
                "line 2, column 'latitude': 97.3 is outside [-90, 90]");
    expectError(kDjiHeader + "2023-05-12 10:15:31,47.3,8.5,100\n", {},
                "line 2: has 4 cells but the header has 9");
    expectError("a,b\n1,2\n", {}, "/x/bad.csv: is not a ULog, a DataFlash log or a DJI flight record CSV");
    expectError("t,y,x\n1,2,3\n", parseLogColumns("time=t,lat=y,lon=lon"), "the header has no column 'lon'");
    expectError("t,y\n1,2\n", parseLogColumns("time=t,lat=y"), "the log columns give no 'lon' column");
    expectError(kDjiHeader + "2023-05-12 10:15:31,0,0,100,1640,10,10,0,99\n", {}, "holds no position at all");
    expectError("", {}, "is empty");
}

TEST(CsvFlightLog, ColumnMappingText) {
    const LogColumns columns = parseLogColumns("time=Time (UTC), lat=lat,lon=lon,gimbal_pitch=GP");
    EXPECT_EQ(columns.at("time"), "Time (UTC)");
    EXPECT_EQ(columns.at("gimbal_pitch"), "GP");
    EXPECT_THROW(parseLogColumns("time=a,speed=b"), Error);
    EXPECT_THROW(parseLogColumns("time=a,time=b"), Error);
    EXPECT_THROW(parseLogColumns("time"), Error);
    EXPECT_THROW(parseLogColumns("lat="), Error);
}

}  // namespace
}  // namespace spectramap
