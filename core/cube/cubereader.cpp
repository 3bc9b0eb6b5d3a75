#include "cube/cubereader.h"

#include <algorithm>

#include "cube/gdalcubereader.h"
#include "cube/matcubereader.h"
#include "cube/userraster.h"

namespace spectramap {

namespace {
bool isMatFile(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    return ext == ".mat";
}

}  // namespace

Cube readCube(const std::filesystem::path& path, const CubeReadOptions& options) {
    if (isMatFile(path)) return readCubeFromMat(path, options.matVariable);
    return readCubeWithGdal(userRasterDataFile(path));
}

CubeInfo readCubeInfo(const std::filesystem::path& path, const CubeReadOptions& options) {
    if (isMatFile(path)) return readCubeInfoFromMat(path, options.matVariable);
    return readCubeInfoWithGdal(userRasterDataFile(path));
}

}  // namespace spectramap
