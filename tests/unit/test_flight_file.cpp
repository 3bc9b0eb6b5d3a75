// The flight file: round trip, folder lookup, and one test per validation rule (each error names the file).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "errors.h"
#include "source/flight.h"
#include "testdata.h"
#include "util/error.h"

namespace fs = std::filesystem;
using namespace spectramap;

namespace {

Flight sampleFlight(const fs::path& folder) {
    Flight flight;
    flight.name = "test \"flight\"";
    flight.camera.model = "Cubert Ultris X20 Plus";
    flight.camera.widthPx = 410;
    flight.camera.heightPx = 410;
    flight.camera.bands = 164;
    flight.camera.fovDeg = 35;
    flight.truth = "truth.tif";
    flight.library = "library.json";
    const std::int64_t start = *parseUtcTime("2024-04-18T16:30:00.250Z");
    for (int i = 0; i < 3; ++i) {
        FlightFrame frame;
        frame.id = 10 + i;
        frame.cube = fs::path("frames") / ("f" + std::to_string(i) + ".img");
        frame.timeUtcMs = start + i * 3531;
        frame.pose = {30.63 + i * 1.234567e-4, -96.48 - i * 1e-7, 130.25, 40.0, i * 90.0 + 0.1, 35.0};
        flight.frames.push_back(frame);
    }
    fs::create_directories(folder / "frames");
    for (const auto& frame : flight.frames) std::ofstream(folder / frame.cube) << "x";
    return flight;
}

void writeText(const fs::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

// Loads a flight whose JSON was written without validation, expecting an Error that names the file and
// contains every fragment.
void expectLoadError(const fs::path& file, std::initializer_list<std::string> fragments) {
    try {
        loadFlight(file);
        FAIL() << "loading " << file << " should have failed";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(file.string()), std::string::npos) << message;
        for (const auto& fragment : fragments)
            EXPECT_NE(message.find(fragment), std::string::npos) << message;
    }
}

}  // namespace

TEST(FlightFile, RoundTripIsExact) {
    test::TempDir dir;
    Flight flight = sampleFlight(dir.path());
    flight.camera.fovXDeg = 35.5;
    flight.camera.fovYDeg = 28.25;
    const fs::path file = dir / "flight.json";
    saveFlight(flight, file);
    const Flight loaded = loadFlight(file);
    EXPECT_EQ(loaded.file, file);
    EXPECT_EQ(loaded.name, flight.name);
    EXPECT_EQ(loaded.camera.model, flight.camera.model);
    EXPECT_EQ(loaded.camera.widthPx, 410);
    EXPECT_EQ(loaded.camera.heightPx, 410);
    EXPECT_EQ(loaded.camera.bands, 164);
    EXPECT_EQ(loaded.camera.fovDeg, 35);
    EXPECT_EQ(loaded.camera.fovXDeg, 35.5);
    EXPECT_EQ(loaded.camera.fovYDeg, 28.25);
    EXPECT_EQ(loaded.truth, flight.truth);
    EXPECT_EQ(loaded.library, flight.library);
    ASSERT_EQ(loaded.frames.size(), flight.frames.size());
    for (std::size_t i = 0; i < flight.frames.size(); ++i) {
        const auto& a = flight.frames[i];
        const auto& b = loaded.frames[i];
        EXPECT_EQ(b.id, a.id);
        EXPECT_EQ(b.cube, a.cube);
        EXPECT_EQ(b.timeUtcMs, a.timeUtcMs);
        // Shortest round-trip number formatting: bit-exact, not just close.
        EXPECT_EQ(b.pose.latitudeDeg, a.pose.latitudeDeg);
        EXPECT_EQ(b.pose.longitudeDeg, a.pose.longitudeDeg);
        EXPECT_EQ(b.pose.altitudeM, a.pose.altitudeM);
        EXPECT_EQ(b.pose.heightAglM, a.pose.heightAglM);
        EXPECT_EQ(b.pose.headingDeg, a.pose.headingDeg);
        EXPECT_EQ(b.pose.fovDeg, a.pose.fovDeg);
        EXPECT_EQ(loaded.cubePath(b), dir.path() / a.cube);
    }
    EXPECT_EQ(loaded.resolve(loaded.truth), dir / "truth.tif");
    // Saving what was loaded gives the same bytes.
    EXPECT_EQ(flightToJson(loaded), flightToJson(flight));
}

// The camera's bands to leave out travel in the flight (version 2); a list that does not parse names the
// field.
TEST(FlightFile, TheCamerasBandSelectionRoundTrips) {
    test::TempDir dir;
    Flight flight = sampleFlight(dir.path());
    flight.camera.bandSelection.excludeNm = {{350, 400}, {960, 1000}};
    flight.camera.bandSelection.useBands = {{1, 160}};
    const fs::path file = dir / "flight.json";
    saveFlight(flight, file);
    const Flight loaded = loadFlight(file);
    EXPECT_EQ(loaded.camera.bandSelection, flight.camera.bandSelection);
    EXPECT_TRUE(test::contains(flightToJson(loaded), "\"version\": 2"));
    EXPECT_TRUE(test::contains(flightToJson(loaded), "\"excludeNm\": \"350-400,960-1000\""));
    std::string text = flightToJson(flight);
    text.replace(text.find("350-400,960-1000"), 16, "400-350");
    writeText(file, text);
    expectLoadError(file, {"camera", "\"excludeNm\": \"400-350\" is no wavelength range"});
}

TEST(FlightFile, DocumentedLayout) {
    test::TempDir dir;
    const std::string json = flightToJson(sampleFlight(dir.path()));
    EXPECT_EQ(json.rfind("{\n  \"format\": \"spectramap-flight\",\n  \"version\": 1,", 0), 0u) << json;
    for (const char* key :
         {"\"camera\"", "\"widthPx\"", "\"frames\"", "\"timeUtc\": \"2024-04-18T16:30:00.250Z\"",
          "\"heightAglM\"", "\"headingDeg\"", "\"truth\": \"truth.tif\""})
        EXPECT_NE(json.find(key), std::string::npos) << key;
}

TEST(FlightFile, LoadsFromTheFolder) {
    test::TempDir dir;
    saveFlight(sampleFlight(dir.path()), dir / "flight.json");
    const Flight loaded = loadFlight(dir.path());
    EXPECT_EQ(loaded.file, dir / "flight.json");
    EXPECT_EQ(loaded.frames.size(), 3u);

    test::TempDir empty;
    try {
        loadFlight(empty.path());
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("flight.json"), std::string::npos) << e.what();
    }
    EXPECT_THROW(loadFlight(empty / "nothing.json"), Error);
}

TEST(FlightFile, FrameFovDefaultsToTheCamera) {
    test::TempDir dir;
    std::string json = flightToJson(sampleFlight(dir.path()));
    const std::string fov = ",\n      \"fovDeg\": 35\n";
    for (auto at = json.find(fov); at != std::string::npos; at = json.find(fov))
        json.replace(at, fov.size(), "\n");
    writeText(dir / "flight.json", json);
    const Flight loaded = loadFlight(dir / "flight.json");
    for (const auto& frame : loaded.frames) EXPECT_EQ(frame.pose.fovDeg, 35);
}

TEST(FlightFile, RejectsBadLatitude) {
    test::TempDir dir;
    Flight flight = sampleFlight(dir.path());
    flight.frames[1].pose.latitudeDeg = 90.5;
    writeText(dir / "flight.json", flightToJson(flight));
    expectLoadError(dir / "flight.json", {"frame 11", "latitudeDeg", "90.5"});
    EXPECT_THROW(saveFlight(flight, dir / "other.json"), Error);
    EXPECT_FALSE(fs::exists(dir / "other.json"));
}

TEST(FlightFile, RejectsBadLongitude) {
    test::TempDir dir;
    Flight flight = sampleFlight(dir.path());
    flight.frames[0].pose.longitudeDeg = -180.01;
    writeText(dir / "flight.json", flightToJson(flight));
    expectLoadError(dir / "flight.json", {"frame 10", "longitudeDeg"});
}

TEST(FlightFile, RejectsNonPositiveHeight) {
    for (const double height : {-40.0, 0.0}) {
        test::TempDir dir;
        Flight flight = sampleFlight(dir.path());
        flight.frames[2].pose.heightAglM = height;
        writeText(dir / "flight.json", flightToJson(flight));
        expectLoadError(dir / "flight.json", {"frame 12", "heightAglM"});
    }
}

TEST(FlightFile, RejectsFovOutsideZeroTo180) {
    for (const double fov : {0.0, 180.0, -5.0}) {
        test::TempDir dir;
        Flight flight = sampleFlight(dir.path());
        flight.frames[0].pose.fovDeg = fov;
        writeText(dir / "flight.json", flightToJson(flight));
        expectLoadError(dir / "flight.json", {"frame 10", "fovDeg"});
    }
    test::TempDir dir;
    Flight flight = sampleFlight(dir.path());
    flight.camera.fovDeg = 180;
    writeText(dir / "flight.json", flightToJson(flight));
    expectLoadError(dir / "flight.json", {"camera", "fovDeg"});
}

TEST(FlightFile, RejectsFramesOutOfTimeOrder) {
    test::TempDir dir;
    Flight flight = sampleFlight(dir.path());
    flight.frames[2].timeUtcMs = flight.frames[0].timeUtcMs - 1;
    writeText(dir / "flight.json", flightToJson(flight));
    expectLoadError(dir / "flight.json", {"frame 12", "frame 11", "time order"});
    // Equal times are allowed (non-decreasing).
    flight.frames[2].timeUtcMs = flight.frames[1].timeUtcMs;
    writeText(dir / "flight.json", flightToJson(flight));
    EXPECT_NO_THROW(loadFlight(dir / "flight.json"));
}

TEST(FlightFile, RejectsDuplicateIds) {
    test::TempDir dir;
    Flight flight = sampleFlight(dir.path());
    flight.frames[2].id = flight.frames[0].id;
    writeText(dir / "flight.json", flightToJson(flight));
    expectLoadError(dir / "flight.json", {"frame 10", "id"});
}

TEST(FlightFile, RejectsMissingCube) {
    test::TempDir dir;
    Flight flight = sampleFlight(dir.path());
    fs::remove(dir.path() / flight.frames[1].cube);
    // Saving does not require the cubes (they may be written later) ...
    saveFlight(flight, dir / "flight.json");
    // ... loading does.
    expectLoadError(dir / "flight.json", {"frame 11", "frames/f1.img", "does not exist"});
}

// Frames in a camera session (version 2): "cube" names the session, "sessionFrame" the measurement; written,
// read back, the session file required like a cube; a session frame on a cube file, a session without the
// frame index and a negative index are refused naming the frame.
TEST(FlightFile, SessionFramesRoundTripAndAreChecked) {
    test::TempDir dir;
    Flight flight = sampleFlight(dir.path());
    for (std::size_t i = 0; i < flight.frames.size(); ++i) {
        flight.frames[i].cube = "flight.cu3s";
        flight.frames[i].sessionFrame = static_cast<int>(2 * i);
    }
    EXPECT_EQ(flightSchemaVersionNeeded(flight), 2);
    saveFlight(flight, dir / "flight.json");
    EXPECT_NE(flightToJson(flight).find("\"sessionFrame\": 4"), std::string::npos);
    expectLoadError(dir / "flight.json", {"frame 10", "flight.cu3s", "does not exist"});
    std::ofstream(dir / "flight.cu3s") << "x";
    const Flight loaded = loadFlight(dir / "flight.json");
    ASSERT_EQ(loaded.frames.size(), 3u);
    EXPECT_EQ(loaded.frames[2].sessionFrame, 4);
    EXPECT_EQ(loaded.cubePath(loaded.frames[2]), dir / "flight.cu3s");

    Flight onCube = sampleFlight(dir.path());
    onCube.frames[1].sessionFrame = 3;
    writeText(dir / "oncube.json", flightToJson(onCube));
    expectLoadError(dir / "oncube.json", {"frame 11", "sessionFrame", "frames/f1.img", "not a session file"});
    Flight noIndex = flight;
    noIndex.frames[0].sessionFrame.reset();
    writeText(dir / "noindex.json", flightToJson(noIndex));
    expectLoadError(dir / "noindex.json", {"frame 10", "is a session file", "\"sessionFrame\""});
    Flight negative = flight;
    negative.frames[1].sessionFrame = -1;
    writeText(dir / "negative.json", flightToJson(negative));
    expectLoadError(dir / "negative.json", {"frame 11", "sessionFrame must be >= 0"});
}

TEST(FlightFile, RejectsMalformedFiles) {
    test::TempDir dir;
    const Flight flight = sampleFlight(dir.path());
    const std::string good = flightToJson(flight);
    const fs::path file = dir / "flight.json";

    writeText(file, good.substr(0, good.size() / 2));
    expectLoadError(file, {"not valid JSON", "line"});

    std::string json = good;
    json.replace(json.find("spectramap-flight"), 17, "something-else");
    writeText(file, json);
    expectLoadError(file, {"not a flight file"});

    json = good;
    json.replace(json.find("\"version\": 1"), 12, "\"version\": 3");
    writeText(file, json);
    expectLoadError(file, {"version 3", "newer"});

    json = good;
    json.replace(json.find("\"heightAglM\": 40"), 16, "\"heightAglM\": \"40\"");
    writeText(file, json);
    expectLoadError(file, {"frame 10", "heightAglM", "must be a number"});

    json = good;
    json.replace(json.find("\"widthPx\": 410"), 14, "\"widthPx\": 410.5");
    writeText(file, json);
    expectLoadError(file, {"camera", "widthPx", "whole number"});

    json = good;
    const auto at = json.find("      \"latitudeDeg\"");
    json.erase(at, json.find('\n', at) - at + 1);
    writeText(file, json);
    expectLoadError(file, {"frame 10", "\"latitudeDeg\" is missing"});

    json = good;
    json.replace(json.find("16:30:00.250Z"), 13, "16:30:00.250");
    writeText(file, json);
    expectLoadError(file, {"frame 10", "timeUtc", "zone"});
}

TEST(FlightFile, UtcTimes) {
    EXPECT_EQ(formatUtcTime(0), "1970-01-01T00:00:00.000Z");
    EXPECT_EQ(parseUtcTime("1970-01-01T00:00:01Z"), 1000);
    EXPECT_EQ(parseUtcTime("1970-01-01T01:00:00+01:00"), 0);
    EXPECT_EQ(parseUtcTime("2024-04-18T16:30:00.125Z"), parseUtcTime("2024-04-18T11:30:00.125-05:00"));
    EXPECT_FALSE(parseUtcTime("2024-04-18T16:30:00"));  // no zone
    EXPECT_FALSE(parseUtcTime("yesterday"));
    const std::int64_t t = *parseUtcTime("2024-04-18T16:30:03.531Z");
    EXPECT_EQ(formatUtcTime(t), "2024-04-18T16:30:03.531Z");
}

TEST(FlightFile, FootprintSide) {
    EXPECT_NEAR(footprintSideM(40, 35), 25.2239, 1e-3);
    EXPECT_NEAR(footprintSideM(10, 90), 20.0, 1e-9);
}
