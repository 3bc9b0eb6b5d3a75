// throwFileError keeps the file and the problem apart (FileError), so a caller that names the file in its own
// context takes the problem alone and the file is named once.
#include <gtest/gtest.h>

#include <stdexcept>

#include "util/error.h"
#include "util/fileerror.h"

namespace spectramap {
namespace {

FileError caught(const std::filesystem::path& path, const std::string& problem) {
    try {
        throwFileError(path, problem);
    } catch (const FileError& e) {
        return e;
    }
    throw std::logic_error("throwFileError did not throw a FileError");
}

TEST(FileError, KeepsTheFileAndTheProblemApart) {
    const FileError e = caught("frames/frame_000.img", "the data file holds 100 bytes");
    EXPECT_STREQ(e.what(), "frames/frame_000.img: the data file holds 100 bytes");
    EXPECT_EQ(e.path(), "frames/frame_000.img");
    EXPECT_EQ(e.problem(), "the data file holds 100 bytes");
}

TEST(FileError, ProblemWithoutTheFileItNames) {
    const FileError e = caught("frames/./frame_000.img", "truncated");
    EXPECT_EQ(problemWithout(e, "frames/frame_000.img"), "truncated") << "the same file, spelt otherwise";
    EXPECT_EQ(problemWithout(e, "frames/frame_001.img"), "frames/./frame_000.img: truncated")
        << "another file: the whole message";
    EXPECT_EQ(problemWithout(Error("no source plugin with id 'sources.cuvis'"), "flight.cu3s"),
              "no source plugin with id 'sources.cuvis'");
    EXPECT_EQ(problemWithout(std::runtime_error("out of memory"), "flight.cu3s"), "out of memory");
    EXPECT_EQ(problemWithout(Error("flight.cu3s: a gap"), "flight.cu3s"), "a gap")
        << "a plain Error written as throwFileError writes it";
}

TEST(FileError, ProblemAfterASubject) {
    EXPECT_EQ(problemAfter("frame 3: no pose", "frame 3"), "no pose");
    EXPECT_EQ(problemAfter("frame 30: no pose", "frame 3"), "frame 30: no pose");
    EXPECT_EQ(problemAfter("no pose", ""), "no pose");
}

}  // namespace
}  // namespace spectramap
