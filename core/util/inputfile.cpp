#include "util/inputfile.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "util/error.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

// What a non-regular file is, for the message.
const char* kindOf(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISSOCK(mode)) return "a socket";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    return "not a plain file";
}

// stat() follows links and never opens the file, so it cannot block on a FIFO.
bool checkFile(const fs::path& path, bool mayBeAbsent) {
    if (isGdalVirtualPath(path))
        throwFileError(path,
                       "GDAL virtual file system paths (/vsi...) are not accepted for user files; give a "
                       "local file");
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0) {
        const int error = errno;
        if (error == ENOENT || error == ENOTDIR) {
            if (mayBeAbsent) return false;
            throwFileError(path, "no such file");
        }
        throwFileError(path, std::string("cannot be read: ") + std::strerror(error));
    }
    if (!S_ISREG(info.st_mode))
        throwFileError(path, std::string("is ") + kindOf(info.st_mode) + ", not a regular file");
    return true;
}

}  // namespace

bool isGdalVirtualPath(const fs::path& path) {
    return path.native().rfind("/vsi", 0) == 0;
}

void requireRegularFile(const fs::path& path) {
    checkFile(path, false);
}

bool regularFileIfPresent(const fs::path& path) {
    return checkFile(path, true);
}

std::string readUserFile(const fs::path& path) {
    requireRegularFile(path);
    std::ifstream in(path, std::ios::binary);
    if (!in) throwFileError(path, std::string("cannot be opened: ") + std::strerror(errno));
    std::ostringstream buffer;
    buffer << in.rdbuf();
    if (in.bad()) throwFileError(path, "cannot be read");
    return buffer.str();
}

}  // namespace spectramap
