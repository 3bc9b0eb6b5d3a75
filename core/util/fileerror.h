#pragma once
// The Error that throwFileError throws: "<path>: <problem>", with the parts kept, so a caller whose own
// message names the file already ("frame 3 (flight.cu3s #3): ...") takes the problem alone and the file is
// named once.
#include <exception>
#include <filesystem>
#include <string>

#include "util/error.h"

namespace spectramap {

class FileError : public Error {
  public:
    FileError(const std::filesystem::path& path, const std::string& problem);
    // Out of line: one type_info for the host and every plugin, so a plugin's FileError is still one here.
    ~FileError() override;
    const std::filesystem::path& path() const { return path_; }
    const std::string& problem() const { return problem_; }

  private:
    std::filesystem::path path_;
    std::string problem_;
};

// What e says without naming `path`: the problem of a FileError about that file (however the path is spelt),
// a message beginning "<path>: " without it (a plain Error written that way), else the whole message.
std::string problemWithout(const std::exception& e, const std::filesystem::path& path);
// message without the "<subject>: " it may begin with ("frame 3: ...", "flight.cu3s #3: ...").
std::string problemAfter(const std::string& message, const std::string& subject);

}  // namespace spectramap
