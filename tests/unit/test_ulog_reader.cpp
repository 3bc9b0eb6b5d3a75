// The PX4 ULog reader against pyulog (PX4's own reader): every value in the shared data's reference CSVs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "flightlog/flightlogreader.h"
#include "flightlog/ulogreader.h"
#include "testdata.h"
#include "util/error.h"
#include "util/inputfile.h"

namespace spectramap {
namespace {

namespace fs = std::filesystem;

fs::path ulogDir() {
    return test::sharedDataDir() / "px4_ulog";
}

// pyulog printed integers as integers and floats with Python's repr of the value as a float64 (a float32
// field widened first): the shortest text that reads back as that double. So the reference text, read with
// strtod, is exactly the stored value widened to double: compared with ==, no tolerance (NaN matches NaN).
::testing::AssertionResult sameValue(const ULogValue& value, const std::string& reference) {
    if (const auto* d = std::get_if<double>(&value)) {
        const double expected = std::strtod(reference.c_str(), nullptr);
        if (reference == "nan" ? std::isnan(*d) : *d == expected) return ::testing::AssertionSuccess();
        std::ostringstream text;
        text.precision(17);
        text << *d;
        return ::testing::AssertionFailure() << "float " << text.str() << " != " << reference;
    }
    const std::string text = std::visit([](auto v) { return std::to_string(v); }, value);
    if (text == reference) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "integer " << text << " != " << reference;
}

void checkReference(const std::string& name) {
    const fs::path ulg = ulogDir() / (name + ".ulg");
    const ULogData data = readULogFile(ulg);
    std::ifstream csv(ulogDir() / (name + ".reference.csv"));
    std::string line;
    std::getline(csv, line);
    if (!line.empty() && line.back() == '\r') line.pop_back();  // written on Windows line ends
    ASSERT_EQ(line, "topic,multi_id,row,field,value");
    int checked = 0, counts = 0;
    while (std::getline(csv, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::vector<std::string> cell;
        std::istringstream parts(line);
        for (std::string part; std::getline(parts, part, ',');) cell.push_back(part);
        ASSERT_EQ(cell.size(), 5u) << line;
        const ULogTopic* topic = data.topic(cell[0], std::stoi(cell[1]));
        ASSERT_NE(topic, nullptr) << line;
        if (cell[2] == "count") {
            EXPECT_EQ(std::to_string(topic->rowCount()), cell[4]) << line;
            ++counts;
            continue;
        }
        const std::size_t row = std::stoul(cell[2]);
        ASSERT_LT(row, topic->rowCount()) << line;
        const ULogField* field = topic->field(cell[3]);
        ASSERT_NE(field, nullptr) << line;
        EXPECT_TRUE(sameValue(topic->value(row, *field), cell[4])) << line;
        ++checked;
    }
    EXPECT_GT(checked, 100);
    EXPECT_GE(counts, 3);
}

TEST(ULogReader, ReproducesPyulogEventsLog) {
    SPECTRAMAP_REQUIRE_SHARED_FILE("px4_ulog/sample_px4_events.ulg");
    checkReference("sample_px4_events");
}

TEST(ULogReader, ReproducesPyulogTaggedLog) {
    SPECTRAMAP_REQUIRE_SHARED_FILE("px4_ulog/sample_logging_tagged_and_default_params.ulg");
    checkReference("sample_logging_tagged_and_default_params");
}

// The rows of a GPS topic with a 3D fix (the simulator logs its first rows with fix_type 0 or 2).
std::vector<std::size_t> fixedRows(const ULogTopic& gps) {
    std::vector<std::size_t> rows;
    for (std::size_t r = 0; r < gps.rowCount(); ++r)
        if (gps.number(r, *gps.field("fix_type")) >= 3) rows.push_back(r);
    return rows;
}

// The new message version (degrees as doubles): the fixes' positions on UTC, attitudes from vehicle_attitude.
TEST(ULogReader, FlightLogFromNewGpsMessages) {
    SPECTRAMAP_REQUIRE_SHARED_FILE("px4_ulog/sample_px4_events.ulg");
    const fs::path ulg = ulogDir() / "sample_px4_events.ulg";
    const ULogData data = readULogFile(ulg);
    const ULogTopic& gps = *data.topic("vehicle_gps_position");
    const std::vector<std::size_t> fixed = fixedRows(gps);
    ASSERT_EQ(fixed.size(), 423u);
    const FlightLog log = readFlightLog(ulg.string());
    EXPECT_EQ(log.format, "PX4 ULog");
    ASSERT_EQ(log.positions.size(), fixed.size());
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_EQ(log.warnings[0], "160 vehicle_gps_position row(s) without a 3D fix were dropped");
    for (const std::size_t i : {std::size_t(0), fixed.size() - 1}) {
        const std::size_t row = fixed[i];
        // This simulator's boot clock is UTC already: timestamp == time_utc_usec.
        EXPECT_EQ(log.positions[i].timeUtcUs, std::int64_t(gps.number(row, *gps.field("time_utc_usec"))));
        EXPECT_EQ(log.positions[i].latitudeDeg, gps.number(row, *gps.field("latitude_deg")));
        EXPECT_EQ(log.positions[i].longitudeDeg, gps.number(row, *gps.field("longitude_deg")));
        EXPECT_EQ(log.positions[i].altitudeMslM, gps.number(row, *gps.field("altitude_msl_m")));
    }
    // Height above take-off: -z of the local position nearest in time (this log's boot clock is UTC).
    const ULogTopic& local = *data.topic("vehicle_local_position");
    std::size_t nearest = 0;
    const auto gap = [&](std::size_t r) {
        return std::abs(local.number(r, *local.field("timestamp")) - double(log.positions[0].timeUtcUs));
    };
    for (std::size_t r = 1; r < local.rowCount(); ++r)
        if (gap(r) < gap(nearest)) nearest = r;
    ASSERT_TRUE(log.positions[0].heightAboveTakeoffM);
    EXPECT_EQ(*log.positions[0].heightAboveTakeoffM, -local.number(nearest, *local.field("z")));
    EXPECT_EQ(log.positions.back().timeUtcUs, 1710773381470000);  // the reference's last row
    EXPECT_DOUBLE_EQ(log.positions.back().latitudeDeg, 47.3977417);
    ASSERT_EQ(log.attitudes.size(), 622u);
    EXPECT_EQ(log.attitudes.front().timeUtcUs, 1710773350434000);
    EXPECT_EQ(log.attitudes.front().qw, double(0.9999901652336121f));
    EXPECT_EQ(log.attitudes.front().qz, -0.00045386640704236925);
}

// The old version (1e-7 degrees and millimetres as integers), whose boot clock starts at zero: every sample
// on UTC by the fixes' time_utc_usec - timestamp.
TEST(ULogReader, FlightLogFromOldGpsMessagesOnUtc) {
    SPECTRAMAP_REQUIRE_SHARED_FILE("px4_ulog/sample_logging_tagged_and_default_params.ulg");
    const fs::path ulg = ulogDir() / "sample_logging_tagged_and_default_params.ulg";
    const ULogData data = readULogFile(ulg);
    const ULogTopic& gps = *data.topic("vehicle_gps_position");
    const std::vector<std::size_t> fixed = fixedRows(gps);
    const FlightLog log = readFlightLog(ulg.string());
    ASSERT_EQ(log.positions.size(), fixed.size());
    ASSERT_EQ(fixed.size(), 30u);
    const std::size_t row = fixed.back();  // the reference's last row, 189
    EXPECT_EQ(row, 189u);
    const auto& last = log.positions.back();
    EXPECT_NEAR(double(last.timeUtcUs - 1651221937990000), 0, 2000);  // median offset, ms jitter
    EXPECT_DOUBLE_EQ(last.latitudeDeg, 47.3977420);
    EXPECT_DOUBLE_EQ(last.longitudeDeg, 8.5455939);
    EXPECT_DOUBLE_EQ(last.altitudeMslM, 487.996);
    ASSERT_EQ(log.attitudes.size(), 1730u);
    // The last attitude at boot 11052000 us, the last fix at boot 11044000 us: 8 ms apart on UTC too.
    EXPECT_EQ(log.attitudes.back().timeUtcUs - last.timeUtcUs, 8000);
}

TEST(ULogReader, TruncatedFileNamesTheByte) {
    SPECTRAMAP_REQUIRE_SHARED_FILE("px4_ulog/sample_px4_events.ulg");
    const std::string bytes = readUserFile(ulogDir() / "sample_px4_events.ulg");
    const std::string cut = bytes.substr(0, 5000);
    try {
        (void)parseULog(cut, "/x/cut.ulg");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/x/cut.ulg: truncated at byte 5000"), std::string::npos)
            << e.what();
    }
    // Cut inside the header too.
    EXPECT_THROW((void)parseULog(bytes.substr(0, 10), "/x/h.ulg"), Error);
}

// Cut inside the data (a power loss, a full card): the flight up to the cut is read, with a warning naming
// the byte; the positions are a prefix of the whole log's.
TEST(ULogReader, ALogCutInsideItsDataKeepsWhatCameBefore) {
    SPECTRAMAP_REQUIRE_SHARED_FILE("px4_ulog/sample_px4_events.ulg");
    const std::string bytes = readUserFile(ulogDir() / "sample_px4_events.ulg");
    const FlightLog whole = readFlightLogBytes(bytes, "/x/whole.ulg");
    const std::string cut = bytes.substr(0, bytes.size() * 3 / 4 + 1);
    const FlightLog partial = readFlightLogBytes(cut, "/x/cut.ulg");
    ASSERT_FALSE(partial.positions.empty());
    EXPECT_LT(partial.positions.size(), whole.positions.size());
    for (std::size_t i = 0; i < partial.positions.size(); ++i)
        EXPECT_EQ(partial.positions[i].timeUtcUs, whole.positions[i].timeUtcUs);
    const std::string expected = "cut short at byte " + std::to_string(cut.size()) + ": ";
    EXPECT_TRUE(std::any_of(partial.warnings.begin(), partial.warnings.end(),
                            [&](const std::string& w) { return w.rfind(expected, 0) == 0; }))
        << "no warning starting \"" << expected << "\"";
}

// A ULog whose timestamps are float fields (a corrupt or hand-made log): values that are NaN, huge or
// negative are dropped as impossible times, never cast blindly; the finite ones are read.
std::string floatTimedGpsLog(const std::vector<double>& bootTimesUs) {
    std::string out("ULog\x01\x12\x35\x01", 8);
    const auto put = [](std::string& s, auto v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); };
    const auto message = [&](char type, const std::string& body) {
        put(out, static_cast<std::uint16_t>(body.size()));
        out += type;
        out += body;
    };
    put(out, std::uint64_t{0});
    message('F',
            "sensor_gps:double timestamp;double time_utc_usec;double latitude_deg;double longitude_deg;"
            "double altitude_msl_m;uint8_t fix_type;");
    std::string subscribe(1, '\0');
    put(subscribe, std::uint16_t{0});
    message('A', subscribe + "sensor_gps");
    for (std::size_t i = 0; i < bootTimesUs.size(); ++i) {
        std::string body;
        put(body, std::uint16_t{0});
        put(body, bootTimesUs[i]);
        put(body, 1.7e15 + 1e6 * static_cast<double>(i));  // UTC
        put(body, 30.6 + 1e-5 * static_cast<double>(i));
        put(body, -96.3);
        put(body, 100.0);
        put(body, std::uint8_t{3});
        message('D', body);
    }
    return out;
}

TEST(ULogReader, FloatTimestampsOutsideTheIntegerRangeAreDroppedNotCast) {
    const std::vector<double> boot{1e6, std::nan(""), 1e300, -1e300, 2e6, 1e19, 3e6};
    const FlightLog log = readULogFlightLog(floatTimedGpsLog(boot), "/x/float-times.ulg");
    ASSERT_EQ(log.positions.size(), 3u);
    EXPECT_NEAR(log.positions.front().latitudeDeg, 30.6, 1e-9);
    EXPECT_NEAR(log.positions.back().latitudeDeg, 30.6 + 6e-5, 1e-9);
}

TEST(ULogReader, NoFloatTimeInRangeSaysThereIsNoUtcFix) {
    try {
        (void)readULogFlightLog(floatTimedGpsLog({std::nan(""), 1e300}), "/x/no-times.ulg");
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/x/no-times.ulg"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace spectramap
