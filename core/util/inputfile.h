#pragma once
// The one gate every reader of a user file passes first: the path must name an existing regular file (a FIFO
// or device would block open() for ever, a folder gives misleading messages further on), and GDAL's virtual
// file systems (/vsicurl/, /vsizip/, ...) are refused so a user path never reaches the network or an archive.
#include <filesystem>
#include <string>

namespace spectramap {

// Whether GDAL would read the path through one of its virtual file systems (/vsicurl/, /vsizip/, ...).
bool isGdalVirtualPath(const std::filesystem::path& path);
// Throws Error("<path>: no such file" / "is a FIFO, not a regular file" / "is a folder, not a regular file"
// / "... /vsi paths are not accepted ...") unless path is a regular file (or a symbolic link to one).
void requireRegularFile(const std::filesystem::path& path);
// requireRegularFile for a file that may be absent (a sidecar such as an ENVI header): false when nothing
// is there, true for a regular file, an Error for anything else.
bool regularFileIfPresent(const std::filesystem::path& path);
// The whole file, read after requireRegularFile; Error naming the file when it cannot be read.
std::string readUserFile(const std::filesystem::path& path);

}  // namespace spectramap
