// The one flight import for both forms of frames (pipeline/sessionimport.h): a folder goes to the telemetry
// import, a .cu3s to the session plugin, any other file is refused; the errors name the path and the plugin.
// (A session read through the fake-SDK plugin: gui.import-flight and cuvis.cli.session-import*.)
#include <gtest/gtest.h>

#include <fstream>

#include "errors.h"
#include "pipeline/sessionimport.h"
#include "plugin/pluginregistry.h"
#include "testdata.h"

namespace spectramap {
namespace {

namespace fs = std::filesystem;

TEST(SessionImport, TheSuffixMakesASessionAnotherFileIsNoFrames) {
    const test::TempDir dir;
    const fs::path log = dir.path() / "log.ulg";
    std::ofstream(log) << "not frames\n";
    EXPECT_EQ(framesInputKind(dir.path()), FramesInputKind::Folder);
    EXPECT_EQ(framesInputKind(dir.path() / "missing"),
              FramesInputKind::Folder);  // the import says what lacks
    EXPECT_EQ(framesInputKind(dir.path() / "flight.cu3s"), FramesInputKind::Session);  // need not exist
    EXPECT_EQ(framesInputKind(log), FramesInputKind::NotFrames);
    // The default flight file goes into the folder, or beside the session.
    EXPECT_EQ(framesFolder(dir.path()), dir.path());
    EXPECT_EQ(framesFolder(dir.path() / "flight.cu3s"), dir.path());
}

TEST(SessionImport, ErrorsNameThePathAndTheSessionPlugin) {
    const test::TempDir dir;
    const fs::path log = dir.path() / "log.ulg";
    std::ofstream(log) << "not frames\n";
    const PluginRegistry none{std::vector<fs::path>{}};
    const FlightImportOptions options;
    const std::string notFrames = test::errorOf([&] { importFramesFlight(none, log, {}, log, options); });
    EXPECT_TRUE(test::contains(notFrames, log.string() + ": " + notFramesProblem()));
    EXPECT_TRUE(test::contains(notFramesProblem(),
                               "neither a folder of frames (with telemetry.csv) nor a camera "
                               "session file (.cu3s)"));
    const fs::path session = dir.path() / "flight.cu3s";
    const std::string noPlugin = test::errorOf([&] { importFramesFlight(none, session, {}, log, options); });
    EXPECT_TRUE(
        test::contains(noPlugin, session.string() + ": reading its camera record through sources.cuvis"));
    EXPECT_TRUE(test::contains(noPlugin, "no source plugin with id 'sources.cuvis'"));
    // A folder is the telemetry import's: its error, no plugin asked.
    const std::string folder = test::errorOf([&] { importFramesFlight(none, dir.path(), {}, log, options); });
    EXPECT_TRUE(test::contains(folder, "telemetry.csv"));
}

}  // namespace
}  // namespace spectramap
