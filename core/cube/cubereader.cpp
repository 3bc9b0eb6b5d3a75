#include "cube/cubereader.h"

#include <algorithm>

#include "cube/gdalcubereader.h"
#include "cube/matcubereader.h"

namespace spectramap {

namespace {
bool isMatFile(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    return ext == ".mat";
}

// Users pick "scene.hdr" as often as the data file; GDAL wants the data file.
std::filesystem::path dataFileFor(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext != ".hdr") return path;
    for (const char* candidate : {".img", ".dat", ".raw", ".bsq", ".bil", ".bip", ".sli", ""}) {
        auto data = path;
        data.replace_extension(candidate);
        std::error_code ec;
        if (std::filesystem::is_regular_file(data, ec)) return data;
    }
    return path;
}
}  // namespace

Cube readCube(const std::filesystem::path& path, const CubeReadOptions& options) {
    if (isMatFile(path)) return readCubeFromMat(path, options.matVariable);
    return readCubeWithGdal(dataFileFor(path));
}

CubeInfo readCubeInfo(const std::filesystem::path& path, const CubeReadOptions& options) {
    if (isMatFile(path)) return readCubeInfoFromMat(path, options.matVariable);
    return readCubeInfoWithGdal(dataFileFor(path));
}

}  // namespace spectramap
