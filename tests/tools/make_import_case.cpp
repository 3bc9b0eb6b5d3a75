// make_import_case OUT: what a field team brings home, for the CLI tests of `flight import`: the demo flight
// (12 frames of 16 x 16 px, 8 bands) in OUT/demo, its cubes with a camera record (camera time 2.5 s behind
// GPS, the camera's GPS) in OUT/frames/telemetry.csv and the drone's PX4 log through the frames' poses in
// OUT/log.ulg (tests/support/importcase.h). With --session also OUT/flight.cu3s, the same frames as a session
// of the fake Cuvis SDK, its last frame 60 s after the log (tests/support/importsession.h).
#include <cstdio>
#include <filesystem>
#include <string>

#include "demo/demoflight.h"
#include "importcase.h"
#include "importsession.h"
#include "util/error.h"

int main(int argc, char** argv) {
    const bool session = argc == 3 && std::string(argv[2]) == "--session";
    if (argc != 2 && !session) {
        std::fprintf(stderr, "usage: make_import_case OUT [--session]\n");
        return 2;
    }
    try {
        const std::filesystem::path out = argv[1];
        const spectramap::DemoFlightResult demo =
            spectramap::generateDemoFlight(spectramap::test::importCaseDemoOptions(), out / "demo");
        if (session)
            spectramap::test::writeImportSession(demo.flight, out, {3}, 60);
        else
            spectramap::test::writeImportCase(demo.flight, out);
        std::printf("wrote %s\n", (out / "log.ulg").string().c_str());
    } catch (const spectramap::Error& e) {
        std::fprintf(stderr, "make_import_case: %s\n", e.what());
        return 1;
    }
    return 0;
}
