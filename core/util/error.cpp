#include "util/error.h"

#include "util/fileerror.h"

namespace spectramap {

FileError::FileError(const std::filesystem::path& path, const std::string& problem)
    : Error(path.string() + ": " + problem), path_(path), problem_(problem) {}

FileError::~FileError() = default;

void throwFileError(const std::filesystem::path& path, const std::string& problem) {
    throw FileError(path, problem);
}

std::string problemAfter(const std::string& message, const std::string& subject) {
    const std::string prefix = subject + ": ";
    return !subject.empty() && message.compare(0, prefix.size(), prefix) == 0 ? message.substr(prefix.size())
                                                                              : message;
}

std::string problemWithout(const std::exception& e, const std::filesystem::path& path) {
    const auto* fileError = dynamic_cast<const FileError*>(&e);
    if (fileError && fileError->path().lexically_normal() == path.lexically_normal())
        return fileError->problem();
    return problemAfter(e.what(), path.string());
}

}  // namespace spectramap
