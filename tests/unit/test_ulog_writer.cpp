// The ULog writer read back by the reader, and the reader on hand-built ULogs: nested types, arrays,
// padding, unknown message types, malformed definitions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "errors.h"
#include "flightlog/cameramounting.h"
#include "flightlog/flightlogreader.h"
#include "flightlog/ulogreader.h"
#include "flightlog/ulogwriter.h"
#include "testdata.h"
#include "util/error.h"

namespace spectramap {
namespace {

FlightLog sampleLog() {
    FlightLog log;
    for (int i = 0; i < 50; ++i) {
        LogPositionSample p;
        p.timeUtcUs = 1713457800000000 + i * 200000;
        p.latitudeDeg = 52.5 + i * 1e-5;
        p.longitudeDeg = 13.4 - i * 2e-5;
        p.altitudeMslM = 80.25 + i * 0.1;
        p.groundSpeedMps = 5.0;
        p.courseDeg = 120.0;
        log.positions.push_back(p);
        for (int k = 0; k < 4; ++k) {
            const double yaw = (i * 4 + k) * 0.01;
            log.attitudes.push_back(
                {p.timeUtcUs + k * 50000 - 20000, std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)});
        }
    }
    return log;
}

TEST(ULogWriter, RoundTripKeepsEverySample) {
    const FlightLog written = sampleLog();
    test::TempDir dir;
    writeULog(written, dir / "log.ulg");
    const FlightLog read = readFlightLog((dir / "log.ulg").string());
    EXPECT_EQ(read.format, "PX4 ULog");
    EXPECT_TRUE(read.warnings.empty());
    ASSERT_EQ(read.positions.size(), written.positions.size());
    for (std::size_t i = 0; i < read.positions.size(); ++i) {
        EXPECT_EQ(read.positions[i].timeUtcUs, written.positions[i].timeUtcUs);
        EXPECT_EQ(read.positions[i].latitudeDeg, written.positions[i].latitudeDeg);  // doubles: exact
        EXPECT_EQ(read.positions[i].longitudeDeg, written.positions[i].longitudeDeg);
        EXPECT_EQ(read.positions[i].altitudeMslM, written.positions[i].altitudeMslM);
        EXPECT_NEAR(*read.positions[i].courseDeg, 120, 1e-4);  // float radians
        EXPECT_NEAR(*read.positions[i].groundSpeedMps, 5, 1e-6);
    }
    ASSERT_EQ(read.attitudes.size(), written.attitudes.size());
    for (std::size_t i = 0; i < read.attitudes.size(); ++i) {
        EXPECT_EQ(read.attitudes[i].timeUtcUs, written.attitudes[i].timeUtcUs);
        EXPECT_NEAR(read.attitudes[i].qw, written.attitudes[i].qw, 1e-7);  // float32 storage
        EXPECT_NEAR(read.attitudes[i].qz, written.attitudes[i].qz, 1e-7);
    }
    // The GPS messages leave their trailing padding out, as PX4's logger does: the reader fills it.
    const ULogData data = parseULog(ulogBytes(written), "mem.ulg");
    EXPECT_EQ(data.topic("sensor_gps")->rowSize, 56u);
    EXPECT_EQ(data.info.at("sys_name"), "Spectramap");
}

// A ULog assembled message by message.
class ULogBuilder {
  public:
    ULogBuilder() { bytes_ = std::string("ULog\x01\x12\x35\x01", 8) + std::string(8, '\0'); }
    ULogBuilder& message(char type, const std::string& body) {
        const auto size = static_cast<std::uint16_t>(body.size());
        bytes_.append(reinterpret_cast<const char*>(&size), 2);
        bytes_ += type;
        bytes_ += body;
        return *this;
    }
    ULogBuilder& subscribe(std::uint16_t id, const std::string& name, int multiId = 0) {
        std::string body(1, static_cast<char>(multiId));
        body.append(reinterpret_cast<const char*>(&id), 2);
        return message('A', body + name);
    }
    ULogBuilder& data(std::uint16_t id, const std::string& payload) {
        return message('D', std::string(reinterpret_cast<const char*>(&id), 2) + payload);
    }
    const std::string& bytes() const { return bytes_; }

  private:
    std::string bytes_;
};

template <typename T>
std::string raw(T value) {
    return std::string(reinterpret_cast<const char*>(&value), sizeof value);
}

TEST(ULogReader, NestedTypesArraysAndPadding) {
    ULogBuilder b;
    b.message('F', "vec:float x;float y;")
        .message('F',
                 "probe:uint64_t timestamp;vec[2] v;int16_t k;uint8_t[2] _padding0;vec w;int8_t[3] "
                 "c;uint8_t[5] _padding1;")
        .subscribe(3, "probe", 1)
        .message('X', "a new message type")  // unknown: skipped with a warning
        .data(3, raw<std::uint64_t>(7) + raw(1.5f) + raw(2.5f) + raw(3.5f) + raw(4.5f) +
                     raw<std::int16_t>(-3) + std::string(2, '\0') + raw(5.5f) + raw(6.5f) +
                     std::string("\x01\xfe\x03", 3));
    const ULogData data = parseULog(b.bytes(), "mem.ulg");
    const ULogTopic* probe = data.topic("probe", 1);
    ASSERT_NE(probe, nullptr);
    EXPECT_EQ(probe->rowSize, 8u + 16 + 2 + 2 + 8 + 3 + 5);
    ASSERT_EQ(probe->rowCount(), 1u);
    std::string names;
    for (const ULogField& f : probe->fields()) names += f.name + ";";
    EXPECT_EQ(names, "timestamp;v[0].x;v[0].y;v[1].x;v[1].y;k;w.x;w.y;c[0];c[1];c[2];");
    EXPECT_EQ(probe->number(0, *probe->field("v[1].y")), 4.5);
    EXPECT_EQ(probe->number(0, *probe->field("k")), -3);
    EXPECT_EQ(probe->number(0, *probe->field("w.y")), 6.5);
    EXPECT_EQ(probe->number(0, *probe->field("c[1]")), -2);
    ASSERT_EQ(data.warnings.size(), 1u);
    EXPECT_EQ(data.warnings[0], "1 message(s) of unknown type (X) skipped");
}

// A gimbal's attitude (gimbal_device_attitude_status) as Euler angles; its yaw only when in the earth frame.
TEST(ULogReader, GimbalAttitude) {
    const FlightLog written = sampleLog();
    ULogBuilder extra;
    const AttitudeQuaternion q = attitudeFromEuler(30, -60, 5);
    const auto row = [&](std::uint64_t bootUs, std::uint16_t flags) {
        return raw(bootUs) + raw(float(q.w)) + raw(float(q.x)) + raw(float(q.y)) + raw(float(q.z)) +
               raw(flags);
    };
    extra.message('F', "gimbal_device_attitude_status:uint64_t timestamp;float[4] q;uint16_t device_flags;")
        .subscribe(7, "gimbal_device_attitude_status")
        .data(7, row(2000000, 2048))  // YAW_IN_EARTH_FRAME
        .data(7, row(3000000, 0));    // yaw relative to the vehicle: not a heading
    const FlightLog log = readFlightLogBytes(ulogBytes(written) + extra.bytes().substr(16), "mem.ulg");
    ASSERT_EQ(log.gimbal.size(), 2u);
    // The writer's boot clock starts 1 s before the first sample.
    EXPECT_EQ(log.gimbal[0].timeUtcUs, written.attitudes.front().timeUtcUs + 1000000);
    EXPECT_NEAR(log.gimbal[0].pitchDeg, -60, 1e-4);
    EXPECT_NEAR(log.gimbal[0].rollDeg, 5, 1e-4);
    ASSERT_TRUE(log.gimbal[0].yawDeg);
    EXPECT_NEAR(*log.gimbal[0].yawDeg, 30, 1e-4);
    EXPECT_FALSE(log.gimbal[1].yawDeg);
}

void expectError(const std::string& bytes, const std::string& message) {
    EXPECT_TRUE(test::contains(test::errorOf([&] { (void)parseULog(bytes, "/x/bad.ulg"); }), message));
}

TEST(ULogReader, MalformedDefinitionsAreErrors) {
    expectError("not a log at all", "/x/bad.ulg: is not a PX4 ULog");
    expectError(ULogBuilder().message('F', "probe uint64_t timestamp;").bytes(), "has no \"name:\"");
    expectError(ULogBuilder().message('F', "probe:uint64_t;").bytes(),
                "field \"uint64_t\" is not \"type name\"");
    expectError(ULogBuilder().message('F', "probe:float[x] a;").bytes(), "has a bad array size");
    expectError(ULogBuilder().message('F', "probe:float[0] a;").bytes(), "has a bad array size");
    expectError(ULogBuilder().subscribe(1, "nothing").bytes(),
                "subscription to nothing, which has no format");
    expectError(ULogBuilder().message('F', "a:b x;").message('F', "b:a y;").subscribe(1, "a").bytes(),
                "nests more than 16 deep");
    // An empty format nested 65535 times, 16 deep, would lay out for ever: refused.
    expectError(ULogBuilder().message('F', "e:").message('F', "p:e[65535] x;").subscribe(1, "p").bytes(),
                "format e has no fields");
    expectError(ULogBuilder().message('F', "big:double[9000] a;").subscribe(1, "big").bytes(),
                "larger than any message can be");
    expectError(ULogBuilder().message('F', "p:uint64_t timestamp;").subscribe(1, "p").data(1, "abc").bytes(),
                "data for p holds 3 bytes, its format 8");
    std::string flags(40, '\0');
    flags[8] = 0x02;  // an incompatible flag this reader does not know
    expectError(ULogBuilder().message('B', flags).bytes(), "incompatible flag bits");
}

// A log written at power loss ends with a torn message; with DATA_APPENDED the appended part is read on.
TEST(ULogReader, AppendedDataSkipsTheTornMessage) {
    ULogBuilder b;
    b.message('F', "p:uint64_t timestamp;").subscribe(1, "p").data(1, raw<std::uint64_t>(1));
    std::string bytes = b.bytes();
    bytes += std::string("\x0a\x00", 2);  // the start of a torn message
    const std::uint64_t appendAt = bytes.size();
    ULogBuilder tail;
    tail.data(1, raw<std::uint64_t>(2));
    bytes += tail.bytes().substr(16);
    std::string flags(40, '\0');
    flags[8] = 0x01;
    std::memcpy(&flags[16], &appendAt, 8);
    const std::string head = ULogBuilder().message('B', flags).bytes();
    // The flag message goes first, after the header; every offset moves by its size.
    const std::uint64_t shifted = appendAt + head.size() - 16;
    std::memcpy(&flags[16], &shifted, 8);
    const std::string full = ULogBuilder().message('B', flags).bytes() + bytes.substr(16);
    const ULogData data = parseULog(full, "mem.ulg");
    ASSERT_EQ(data.topic("p")->rowCount(), 2u);
    EXPECT_EQ(data.topic("p")->number(1, *data.topic("p")->field("timestamp")), 2);
}

}  // namespace
}  // namespace spectramap
