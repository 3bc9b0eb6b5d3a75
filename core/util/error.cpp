#include "util/error.h"

#include "util/fileerror.h"

namespace spectramap {

FileError::FileError(const std::filesystem::path& path, const std::string& problem)
    : Error(path.string() + ": " + problem), path_(path), problem_(problem) {}

FileError::~FileError() = default;

void throwFileError(const std::filesystem::path& path, const std::string& problem) {
    throw FileError(path, problem);
}

std::string problemWithout(const std::exception& e, const std::filesystem::path& path) {
    const auto* fileError = dynamic_cast<const FileError*>(&e);
    if (fileError && fileError->path().lexically_normal() == path.lexically_normal())
        return fileError->problem();
    return e.what();
}

}  // namespace spectramap
