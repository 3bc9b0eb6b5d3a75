// User files open that file and nothing else: no VRT (which can point GDAL at any file), no /vsi path (no
// network), no FIFO or device (which would block open() for ever), ENVI header values only as the format
// defines them, and file names used as their native bytes (also when they are not UTF-8).
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>

#include "cube/cubereader.h"
#include "cube/cubewriter.h"
#include "cube/labelraster.h"
#include "cube/userraster.h"
#include "enviwriter.h"
#include "errors.h"
#include "source/flight.h"
#include "source/telemetrycsv.h"
#include "spectral/import/libraryimport.h"
#include "spectral/libraryjson.h"
#include "testdata.h"

namespace fs = std::filesystem;
using namespace spectramap;
using namespace spectramap::test;

namespace {

void expectErrorWith(const std::string& message, std::initializer_list<std::string> parts) {
    for (const std::string& part : parts) EXPECT_TRUE(contains(message, part));
}

// A 2 x 2 x 2 byte cube in ENVI (x.img + x.hdr) with wavelengths, written without GDAL.
void writeSmallCube(const fs::path& data) {
    writeRaw(data, std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 7, 8});
    writeText(fs::path(data).replace_extension(".hdr"),
              enviHeader(2, 2, 2, 1, "bip", "wavelength = {500, 600}\nwavelength units = nm\n"));
}

void makeFifo(const fs::path& path) {
    ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0) << path;
}

// Should a reader open a FIFO after all, this opens the other end so the test fails instead of hanging.
class FifoUnblocker {
  public:
    explicit FifoUnblocker(std::vector<fs::path> fifos)
        : fifos_(std::move(fifos)), thread_([this] {
              while (!stop_) {
                  std::this_thread::sleep_for(std::chrono::milliseconds(200));
                  for (const fs::path& fifo : fifos_) {
                      const int fd =
                          ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);  // only succeeds with a reader
                      if (fd >= 0) ::close(fd);
                  }
              }
          }) {}
    ~FifoUnblocker() {
        stop_ = true;
        thread_.join();
    }

  private:
    std::vector<fs::path> fifos_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
};

// A flight of one 2 x 2 x 2 frame whose "cube" is the given text.
void writeOneFrameFlight(const fs::path& file, int id, const std::string& cube) {
    writeText(file, R"({"format": "spectramap-flight", "version": 1,
                        "camera": {"widthPx": 2, "heightPx": 2, "bands": 2, "fovDeg": 30},
                        "frames": [{"id": )" +
                        std::to_string(id) + R"(, "cube": ")" + cube +
                        R"(", "timeUtc": "2024-04-18T16:30:00Z", "latitudeDeg": 30, "longitudeDeg": -96,
                                    "altitudeM": 100, "heightAglM": 40, "headingDeg": 0}]})");
}

std::string vrtOverRawFile(const fs::path& source) {
    return "<VRTDataset rasterXSize=\"8\" rasterYSize=\"1\">\n"
           "  <VRTRasterBand dataType=\"Byte\" band=\"1\" subClass=\"VRTRawRasterBand\">\n"
           "    <SourceFilename relativetoVRT=\"0\">" +
           source.string() +
           "</SourceFilename>\n"
           "    <ImageOffset>0</ImageOffset><PixelOffset>1</PixelOffset><LineOffset>8</LineOffset>\n"
           "  </VRTRasterBand>\n</VRTDataset>\n";
}

}  // namespace

TEST(UserFiles, AVrtOverAnyFileIsRefused) {
    TempDir dir;
    const fs::path vrt = dir / "passwd.vrt";
    writeText(vrt, vrtOverRawFile("/etc/passwd"));
    for (const std::string& message : {errorOf([&] { readCube(vrt); }), errorOf([&] { readCubeInfo(vrt); }),
                                       errorOf([&] { readLabelRaster(vrt); })})
        expectErrorWith(message, {vrt.string(), "VRT", "not accepted"});
}

TEST(UserFiles, AVrtWrappingARealCubeIsRefused) {
    TempDir dir;
    writeSmallCube(dir / "real.img");
    ASSERT_EQ(readCube(dir / "real.img").bands(), 2);
    const fs::path vrt = dir / "wrap.vrt";
    writeText(
        vrt,
        "<VRTDataset rasterXSize=\"2\" rasterYSize=\"2\">\n"
        "  <VRTRasterBand dataType=\"Byte\" band=\"1\"><SimpleSource><SourceFilename relativeToVRT=\"1\">"
        "real.img</SourceFilename><SourceBand>1</SourceBand></SimpleSource></VRTRasterBand>\n"
        "</VRTDataset>\n");
    expectErrorWith(errorOf([&] { readCube(vrt); }), {"wrap.vrt", "VRT", "not accepted"});
}

// A VRT on purpose (--allow-vrt): one over a local cube is read; one over any other file, a /vsi path or a
// FIFO stays refused, naming the VRT and its source. Off again, the same VRT is refused.
TEST(UserFiles, AVrtIsReadOnlyWhenAllowedAndOnlyOverUserRasters) {
    TempDir dir;
    writeSmallCube(dir / "real.img");
    const fs::path vrt = dir / "wrap.vrt";
    writeText(
        vrt,
        "<VRTDataset rasterXSize=\"2\" rasterYSize=\"2\">\n"
        "  <VRTRasterBand dataType=\"Byte\" band=\"1\"><SimpleSource><SourceFilename relativeToVRT=\"1\">"
        "real.img</SourceFilename><SourceBand>2</SourceBand></SimpleSource></VRTRasterBand>\n"
        "</VRTDataset>\n");
    const fs::path passwd = dir / "passwd.vrt";
    writeText(passwd, vrtOverRawFile("/etc/passwd"));
    const fs::path vsi = dir / "vsi.vrt";
    writeText(vsi, vrtOverRawFile("/vsicurl/http://127.0.0.1:9/x.tif"));
    makeFifo(dir / "fifo.img");
    const fs::path fifo = dir / "fifo.vrt";
    writeText(fifo, vrtOverRawFile(dir / "fifo.img"));
    const fs::path self = dir / "self.vrt";
    writeText(self, vrtOverRawFile(self));
    const FifoUnblocker unblocker({dir / "fifo.img"});

    setUserVrtAllowed(true);
    const Cube cube = readCube(vrt);
    EXPECT_EQ(cube.bands(), 1);
    EXPECT_EQ(cube.width(), 2);
    expectErrorWith(errorOf([&] { readCube(passwd); }),
                    {"passwd.vrt: a source of this VRT is refused: /etc/passwd: not a raster format"});
    expectErrorWith(errorOf([&] { readCube(vsi); }), {"vsi.vrt: a source of this VRT is refused", "/vsi"});
    expectErrorWith(errorOf([&] { readLabelRaster(fifo); }), {"fifo.img: is a FIFO"});
    expectErrorWith(errorOf([&] { readCubeInfo(self); }), {"self.vrt", "nested more than 8 deep"});
    setUserVrtAllowed(false);
    expectErrorWith(errorOf([&] { readCube(vrt); }), {"wrap.vrt", "VRT", "not accepted", "--allow-vrt"});
}

// A VRT declares its size in a few lines of text: one that claims 40 GB over a 2 x 2 cube is refused before
// anything is allocated, with the size and the bytes its files hold (the GeoTIFF bound, over every file read).
TEST(UserFiles, AnAllowedVrtDeclaringFarMoreThanItsFilesIsRefused) {
    TempDir dir;
    writeSmallCube(dir / "real.img");
    const fs::path vrt = dir / "huge.vrt";
    std::string bands;
    for (int b = 1; b <= 4; ++b)
        bands += "  <VRTRasterBand dataType=\"Float32\" band=\"" + std::to_string(b) +
                 "\"><SimpleSource><SourceFilename relativeToVRT=\"1\">real.img</SourceFilename>"
                 "<SourceBand>1</SourceBand></SimpleSource></VRTRasterBand>\n";
    writeText(vrt, "<VRTDataset rasterXSize=\"50000\" rasterYSize=\"50000\">\n" + bands + "</VRTDataset>\n");
    setUserVrtAllowed(true);
    const std::string cubeError = errorOf([&] { readCube(vrt); });
    const std::string infoError = errorOf([&] { readCubeInfo(vrt); });
    setUserVrtAllowed(false);
    for (const std::string& message : {cubeError, infoError})
        expectErrorWith(message, {"huge.vrt", "the VRT declares 50000 x 50000 pixels x 4 bands (40 GB)",
                                  "bytes of files", "damaged or crafted"});
}

TEST(UserFiles, VsiPathsAreRefusedWithoutANetworkAttempt) {
    // A listening socket: a reader that tried the URL would leave a connection in its queue.
    const int listener = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK, 0);
    ASSERT_GE(listener, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    ASSERT_EQ(::listen(listener, 8), 0);
    socklen_t length = sizeof address;
    ASSERT_EQ(::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length), 0);
    const std::string url = "/vsicurl/http://127.0.0.1:" + std::to_string(ntohs(address.sin_port));
    const std::vector<std::string> messages{errorOf([&] { readCube(url + "/x.tif"); }),
                                            errorOf([&] { readCubeInfo(url + "/x.img"); }),
                                            errorOf([&] { readLabelRaster(url + "/t.tif"); }),
                                            errorOf([&] { importLibrary(url + "/l.json"); }),
                                            errorOf([&] { loadLibraryJson(url + "/l.json"); }),
                                            errorOf([&] { loadFlight(url + "/flight.json"); }),
                                            errorOf([&] { loadTelemetryCsv(url + "/telemetry.csv"); }),
                                            errorOf([&] { readCube(url + "/x.mat"); })};
    for (const std::string& message : messages) expectErrorWith(message, {url, "/vsi", "not accepted"});
    EXPECT_LT(::accept(listener, nullptr, nullptr), 0) << "a reader connected to " << url;
    ::close(listener);
}

TEST(UserFiles, AFlightRefersToCubesOnlyByPath) {
    TempDir dir;
    writeOneFrameFlight(dir / "flight.json", 0, "/vsicurl/http://127.0.0.1:9/x.tif");
    expectErrorWith(errorOf([&] { loadFlight(dir.path()); }),
                    {"flight.json", "frame 0", "\"cube\" must be a path to a local file", "/vsi"});
}

TEST(UserFiles, FifosAndFoldersAreRefusedBeforeAnythingOpensThem) {
    TempDir dir;
    // A FIFO as the data file, and as the header of a real data file.
    makeFifo(dir / "data.img");
    writeText(dir / "data.hdr", enviHeader(2, 2, 2, 1, "bip"));
    writeRaw(dir / "header.img", std::vector<std::uint8_t>(8));
    makeFifo(dir / "header.hdr");
    for (const char* name : {"lib.json", "flight.json", "telemetry.csv", "truth.tif", "scene.mat", "lib.sli"})
        makeFifo(dir / name);
    writeText(dir / "lib.hdr", enviHeader(3, 1, 1, 4, "bsq", "wavelength = {1, 2, 3}\n"));
    const FifoUnblocker unblocker({dir / "data.img", dir / "header.hdr", dir / "lib.json",
                                   dir / "flight.json", dir / "telemetry.csv", dir / "truth.tif",
                                   dir / "scene.mat", dir / "lib.sli", dir / "side.img.aux.xml"});
    const std::string fifo = "is a FIFO (named pipe), not a regular file";
    expectErrorWith(errorOf([&] { readCube(dir / "data.hdr"); }), {"data.img", fifo});
    expectErrorWith(errorOf([&] { readCubeInfo(dir / "data.img"); }), {"data.img", fifo});
    expectErrorWith(errorOf([&] { readCube(dir / "header.img"); }), {"header.hdr", fifo});
    expectErrorWith(errorOf([&] { readCube(dir / "header.hdr"); }), {"header.hdr", fifo});
    expectErrorWith(errorOf([&] { loadLibraryJson(dir / "lib.json"); }), {"lib.json", fifo});
    expectErrorWith(errorOf([&] { importLibrary(dir / "lib.json"); }), {"lib.json", fifo});
    expectErrorWith(errorOf([&] { importLibrary(dir / "lib.hdr"); }), {"lib.sli", fifo});
    expectErrorWith(errorOf([&] { loadFlight(dir / "flight.json"); }), {"flight.json", fifo});
    expectErrorWith(errorOf([&] { loadFlight(dir.path()); }), {"flight.json", fifo});
    expectErrorWith(errorOf([&] { loadTelemetryCsv(dir / "telemetry.csv"); }), {"telemetry.csv", fifo});
    expectErrorWith(errorOf([&] { readLabelRaster(dir / "truth.tif"); }), {"truth.tif", fifo});
    expectErrorWith(errorOf([&] { readCube(dir / "scene.mat"); }), {"scene.mat", fifo});

    // A FIFO among the side files GDAL opens itself.
    writeSmallCube(dir / "side.img");
    makeFifo(dir / "side.img.aux.xml");
    expectErrorWith(errorOf([&] { readCube(dir / "side.img"); }), {"side.img.aux.xml", fifo});

    // A folder where the header should be: said so, not "24 bytes".
    writeRaw(dir / "folder.img", std::vector<std::uint8_t>(24));
    fs::create_directories(dir / "folder.hdr");
    expectErrorWith(errorOf([&] { readCube(dir / "folder.img"); }),
                    {"folder.hdr", "is a folder, not a regular file"});
}

TEST(UserFiles, AFlightFrameThatIsAFifoIsNamed) {
    TempDir dir;
    makeFifo(dir / "f.img");
    writeOneFrameFlight(dir / "flight.json", 4, "f.img");
    expectErrorWith(errorOf([&] { loadFlight(dir.path()); }), {"frame 4", "f.img", "is a FIFO"});
}

// One header field at a time set to a value the ENVI format does not define; the data file fits the rest.
struct BadHeaderField {
    std::string field, badLine;
    std::size_t dataBytes;
    std::vector<std::string> expected;
};

class EnviHeaderOutsideTheFormat : public ::testing::TestWithParam<BadHeaderField> {};

TEST_P(EnviHeaderOutsideTheFormat, IsRefusedNamingFileFieldValueAndAllowedValues) {
    const BadHeaderField& bad = GetParam();
    TempDir dir;
    std::string header = enviHeader(2, 2, 2, 1, "bip");
    const std::size_t at = header.find("\n" + bad.field + " =");
    ASSERT_NE(at, std::string::npos);
    header.replace(at + 1, header.find('\n', at + 1) - at - 1, bad.badLine);
    writeText(dir / "x.hdr", header);
    writeRaw(dir / "x.img", std::vector<std::uint8_t>(bad.dataBytes));
    for (const std::string& message :
         {errorOf([&] { readCube(dir / "x.img"); }), errorOf([&] { readCubeInfo(dir / "x.hdr"); }),
          errorOf([&] { readLabelRaster(dir / "x.img"); })}) {
        EXPECT_TRUE(contains(message, (dir / "x.hdr").string()));
        for (const std::string& part : bad.expected) EXPECT_TRUE(contains(message, part));
    }
}

INSTANTIATE_TEST_SUITE_P(
    UserFiles, EnviHeaderOutsideTheFormat,
    ::testing::Values(
        BadHeaderField{"interleave", "interleave = xyz", 8, {"\"interleave\" is \"xyz\"", "bsq, bil or bip"}},
        BadHeaderField{"data type",
                       "data type = 7",
                       8,
                       {"\"data type\" is \"7\"", "1, 2, 3, 4, 5, 6, 9, 12, 13, 14, 15",
                        "Spectramap reads 1, 2, 3, 4, 5, 12, 13, 14, 15"}},
        BadHeaderField{"data type", "data type = 9", 128, {"\"data type\" is \"9\"", "complex"}},
        BadHeaderField{
            "byte order", "byte order = 3", 8, {"\"byte order\" is \"3\"", "0 (little-endian) or 1"}},
        BadHeaderField{
            "header offset", "header offset = -4", 8, {"\"header offset\" is \"-4\"", "0 or more"}},
        BadHeaderField{"header offset", "header offset = ten", 8, {"\"header offset\" is \"ten\""}},
        // 2^32 + 1: cut to 32 bits it is 1, and the 4 bytes of a 1 x 2 x 2 cube would have been read.
        BadHeaderField{"samples",
                       "samples = 4294967297",
                       4,
                       {"\"samples\" is \"4294967297\"", "a whole number from 1 to 2147483647"}},
        BadHeaderField{"lines", "lines = 0", 0, {"\"lines\" is \"0\""}},
        BadHeaderField{"bands", "bands = 2.5", 8, {"\"bands\" is \"2.5\""}},
        BadHeaderField{"samples", "samples = 2\nsamples = 4", 8, {"\"samples\" is given twice"}},
        BadHeaderField{"data type", "; no data type", 8, {"the header has no \"data type\" field"}}),
    [](const ::testing::TestParamInfo<BadHeaderField>& info) {
        std::string name = info.param.field + "_" + std::to_string(info.index);
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        return name;
    });

TEST(UserFiles, TheHeaderOffsetCountsInTheDataSize) {
    TempDir dir;
    std::string header = enviHeader(2, 2, 2, 1, "bip");
    header.replace(header.find("header offset = 0"), 17, "header offset = 16");
    writeText(dir / "o.hdr", header);
    writeRaw(dir / "o.img", std::vector<std::uint8_t>(16 + 8));
    EXPECT_EQ(readCube(dir / "o.img").bands(), 2);
    writeRaw(dir / "o.img", std::vector<std::uint8_t>(8));
    expectErrorWith(errorOf([&] { readCube(dir / "o.img"); }),
                    {"o.img", "holds 8 bytes", "(o.hdr)", "after a header offset of 16 = 24 bytes"});
}

TEST(UserFiles, AHeaderWithoutItsDataFileSaysWhatWasLookedFor) {
    TempDir dir;
    writeText(dir / "alone.hdr", enviHeader(2, 2, 2, 1, "bip"));
    expectErrorWith(errorOf([&] { readCube(dir / "alone.hdr"); }),
                    {"alone.hdr", "no data file beside this ENVI header", "alone.img"});
}

TEST(UserFiles, NamesThatAreNotUtf8AreUsedAsTheirBytes) {
    TempDir dir;
    const fs::path folder = dir / "vol\xe9";  // Latin-1 "volé": not valid UTF-8
    fs::create_directories(folder);
    writeSmallCube(folder / "caf\xe9.img");
    EXPECT_EQ(readCube(folder / "caf\xe9.img").bands(), 2);
    EXPECT_EQ(readCubeInfo(folder / "caf\xe9.hdr").width, 2);
    writeText(
        folder / "flight.json",
        "{\"format\": \"spectramap-flight\", \"version\": 1, \"camera\": {\"widthPx\": 2, \"heightPx\": 2,"
        " \"bands\": 2, \"fovDeg\": 30}, \"frames\": []}");
    EXPECT_EQ(loadFlight(folder).camera.bands, 2);
    writeText(folder / "telemetry.csv",
              "cube,time_utc,latitude_deg,longitude_deg,altitude_m,height_agl_m,heading_deg,fov_deg\n"
              "caf\xe9.img,2024-04-18T16:30:00Z,30.6,-96.4,130,40,0,35\n");
    EXPECT_EQ(loadTelemetryCsv(folder / "telemetry.csv").frames.size(), 1u);
    writeText(folder / "lib\xe9.json",
              R"({"format": "spectramap-library", "version": 1, "classes": [{"id": 1, "name": "grass",)"
              R"( "colour": "#20a020", "spectra": [{"wavelengthsNm": [500, 600], "values": [0.1, 0.2]}]}]})");
    EXPECT_EQ(loadLibraryJson(folder / "lib\xe9.json").size(), 1u);
}
