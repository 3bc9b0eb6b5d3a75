#include "util/gdalsupport.h"

#include <cpl_conv.h>
#include <cpl_error.h>
#include <ogrsf_frmts.h>
#include <sys/resource.h>
#include <sys/statvfs.h>

#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

#include "util/error.h"
#include "util/stagingregistry.h"

namespace spectramap::gdal {

namespace {
bool isOutOfSpace(int error) {
    return error == ENOSPC || error == EFBIG || error == EDQUOT;
}
// The system error of a write that ran out of space, seen when GDAL reported a failure (errno is gone by the
// time the error reaches our code).
thread_local int outOfSpaceError = 0;

void CPL_STDCALL quietHandler(CPLErr severity, CPLErrorNum, const char*) {
    if (severity >= CE_Failure && isOutOfSpace(errno)) outOfSpaceError = errno;
}
}  // namespace

void ensureInitialised() {
    static std::once_flag once;
    std::call_once(once, [] {
        GDALAllRegister();
        // Defence in depth behind the driver lists and the refusal of /vsi paths (inputfile.h): no file GDAL
        // opens for Spectramap reaches the network, whatever a driver would like to fetch.
        CPLSetConfigOption("CPL_VSIL_CURL_ALLOWED_EXTENSIONS", ".spectramap-no-network");
        CPLSetConfigOption("GDAL_HTTP_MAX_RETRY", "0");
        CPLSetConfigOption("GDAL_HTTP_TIMEOUT", "1");
        CPLSetConfigOption("GDAL_HTTP_CONNECTTIMEOUT", "1");
        // A VRT read on purpose (--allow-vrt) runs no Python pixel function.
        CPLSetConfigOption("GDAL_VRT_ENABLE_PYTHON", "NO");
        // Side files (ENVI header, .aux.xml, ...) are then probed by name, the names the readers checked.
        CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", "TRUE");
        // Errors are surfaced through exceptions with CPLGetLastErrorMsg(); no printing to stderr from a
        // library.
        CPLSetErrorHandler(quietHandler);
    });
}

namespace {

// The file each dataset of create() was made as: writers may set the description (ENVI puts it in the
// header), so that is no name to read the file back by.
std::mutex createdMutex;
std::map<const GDALDataset*, std::string> createdFiles;

// ENOSPC or EFBIG when the file's disk is full or a file beside it reached the file size limit: some
// drivers fail only later, on a read or a seek, with errno long gone.
int outOfSpaceCause(const std::string& file) {
    if (file.empty() || file.rfind("/vsimem/", 0) == 0) return 0;
    const std::filesystem::path dir = std::filesystem::path(file).parent_path();
    struct statvfs disk {};
    if (::statvfs(dir.c_str(), &disk) == 0 && disk.f_bavail * disk.f_frsize < 64 * 1024) return ENOSPC;
    rlimit limit{};
    if (::getrlimit(RLIMIT_FSIZE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return 0;
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
        if (entry.is_regular_file(ec) && entry.file_size(ec) >= limit.rlim_cur) return EFBIG;
    return 0;
}

int currentOutOfSpaceCause() {
    const int systemError = outOfSpaceError ? outOfSpaceError : errno;
    if (isOutOfSpace(systemError)) return systemError;
    std::lock_guard lock(createdMutex);
    for (const auto& [ds, file] : createdFiles)
        if (const int cause = outOfSpaceCause(file)) return cause;
    return 0;
}

std::string describe(const std::string& fallback, int systemError) {
    const char* message = CPLGetLastErrorMsg();
    std::string text = message && *message ? message : fallback;
    // Some drivers quote whole SQL scripts (GeoPackage on a full disk); the start says what failed.
    constexpr std::size_t kMaxLength = 300;
    if (text.size() > kMaxLength) text = text.substr(0, kMaxLength) + "...";
    if (isOutOfSpace(systemError) && text.find(std::strerror(systemError)) == std::string::npos)
        text += std::string(" (") + std::strerror(systemError) + ")";
    return text;
}

}  // namespace

std::string lastError(const std::string& fallback) {
    // A full disk (or file size limit) shows in GDAL's messages as a driver detail ("TIFFRewriteDirectory:
    // Error fetching directory link"); the system's reason says what to do about it.
    return describe(fallback, currentOutOfSpaceCause());
}

namespace {

// What a written dataset should hold when it is read back.
struct WrittenShape {
    std::string file, driver;
    std::vector<std::pair<std::string, GIntBig>> layers;  // count -1: the driver cannot tell before closing
    int width = 0, height = 0, bands = 0;
};

void rememberCreated(const GDALDataset* ds, const std::string& file) {
    std::lock_guard lock(createdMutex);
    createdFiles[ds] = file;
}

std::string forgetCreated(const GDALDataset* ds) {
    std::lock_guard lock(createdMutex);
    auto it = createdFiles.find(ds);
    if (it == createdFiles.end()) return ds->GetDescription();
    std::string file = std::move(it->second);
    createdFiles.erase(it);
    return file;
}

WrittenShape shapeOf(GDALDataset* ds) {
    WrittenShape shape;
    shape.file = forgetCreated(ds);
    shape.driver = ds->GetDriver() ? ds->GetDriver()->GetDescription() : "";
    for (int i = 0; i < ds->GetLayerCount(); ++i) {
        OGRLayer* layer = ds->GetLayer(i);
        // Streaming writers (GeoJSON, KML) cannot count what they wrote; their read-back must parse.
        const bool countable = layer->TestCapability(OLCFastFeatureCount);
        shape.layers.emplace_back(layer->GetName(), countable ? layer->GetFeatureCount(FALSE) : -1);
    }
    shape.width = ds->GetRasterXSize();
    shape.height = ds->GetRasterYSize();
    shape.bands = ds->GetRasterCount();
    return shape;
}

// Opens a dataset just written and reads it, as the next program will: GDAL's streaming drivers (GeoJSON,
// KML) ignore failed writes, so a full disk shows only as a file that does not parse or lacks features.
void verifyReadBack(const WrittenShape& shape, const std::filesystem::path& reportedPath, int writeErrno) {
    if (shape.file.empty() || shape.driver == "MEM" || shape.file.rfind("/vsimem/", 0) == 0) return;
    const bool vector = !shape.layers.empty() || shape.bands == 0;
    const char* drivers[] = {shape.driver.c_str(), nullptr};
    CPLErrorReset();
    DatasetPtr ds(static_cast<GDALDataset*>(
        GDALOpenEx(shape.file.c_str(), (vector ? GDAL_OF_VECTOR : GDAL_OF_RASTER) | GDAL_OF_READONLY, drivers,
                   nullptr, nullptr)));
    const std::string incomplete =
        "the written file is incomplete (" +
        std::string(isOutOfSpace(writeErrno) ? std::strerror(writeErrno) : "disk full?") + ")";
    const auto gdalSays = [] {
        const char* message = CPLGetLastErrorMsg();
        return std::string(message && *message ? std::string(": ") + message : "");
    };
    if (!ds) throwFileError(reportedPath, incomplete + ", it cannot be read back" + gdalSays());
    if (vector) {
        for (const auto& [name, count] : shape.layers) {
            OGRLayer* layer = ds->GetLayerByName(name.c_str());
            // One-layer formats name the layer they read after the file (GeoJSON without a name).
            if (!layer && shape.layers.size() == 1 && ds->GetLayerCount() == 1) layer = ds->GetLayer(0);
            if (!layer) throwFileError(reportedPath, incomplete + ": the layer " + name + " is missing");
            const GIntBig found = layer->GetFeatureCount(TRUE);
            if (CPLGetLastErrorType() >= CE_Failure) throwFileError(reportedPath, incomplete + gdalSays());
            if (count >= 0 && found != count)
                throwFileError(reportedPath, incomplete + ": the layer " + name + " holds " +
                                                 std::to_string(found) + " of " + std::to_string(count) +
                                                 " features");
        }
        return;
    }
    if (ds->GetRasterXSize() != shape.width || ds->GetRasterYSize() != shape.height ||
        ds->GetRasterCount() != shape.bands)
        throwFileError(reportedPath, incomplete + ": its size reads back differently");
    // The last pixel of the last band: a file cut short fails here.
    double last = 0;
    if (shape.bands > 0 && ds->GetRasterBand(shape.bands)
                                   ->RasterIO(GF_Read, shape.width - 1, shape.height - 1, 1, 1, &last, 1, 1,
                                              GDT_Float64, 0, 0) != CE_None)
        throwFileError(reportedPath, incomplete + gdalSays());
}

}  // namespace

void closeUnchecked(GDALDataset* ds) {
    if (!ds) return;
    forgetCreated(ds);
    GDALClose(ds);
}

void closeWritten(GDALDataset* ds, const std::filesystem::path& reportedPath) {
    const WrittenShape shape = shapeOf(ds);
    CPLErrorReset();
    errno = 0;
    outOfSpaceError = 0;
    GDALClose(ds);
    int writeErrno = outOfSpaceError ? outOfSpaceError : errno;
    if (!isOutOfSpace(writeErrno)) writeErrno = outOfSpaceCause(shape.file);
    if (CPLGetLastErrorType() >= CE_Failure)
        throwFileError(reportedPath, describe("finishing the file failed (disk full?)", writeErrno));
    verifyReadBack(shape, reportedPath, writeErrno);
}

void closeWritten(DatasetPtr& ds, const std::filesystem::path& reportedPath) {
    closeWritten(ds.release(), reportedPath);
}

DatasetPtr openReadOnly(const std::filesystem::path& path, const std::vector<std::string>& drivers) {
    ensureInitialised();
    std::vector<const char*> names;
    for (const auto& name : drivers) names.push_back(name.c_str());
    names.push_back(nullptr);
    CPLErrorReset();
    return DatasetPtr(static_cast<GDALDataset*>(
        GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, names.data(), nullptr, nullptr)));
}

bool identifiedAs(const std::filesystem::path& path, const char* driverName) {
    ensureInitialised();
    const char* const only[] = {driverName, nullptr};
    CPLErrorReset();
    return GDALIdentifyDriverEx(path.c_str(), GDAL_OF_RASTER, only, nullptr) != nullptr;
}

DatasetPtr create(const std::string& driverName, const std::filesystem::path& path, int width, int height,
                  int bands, GDALDataType type, const std::vector<std::string>& options) {
    ensureInitialised();
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName(driverName.c_str());
    if (!driver) throwFileError(userPathOf(path), "GDAL has no " + driverName + " driver");
    std::vector<char*> optionPointers;
    for (const auto& option : options) optionPointers.push_back(const_cast<char*>(option.c_str()));
    optionPointers.push_back(nullptr);
    CPLErrorReset();
    GDALDataset* ds = driver->Create(path.c_str(), width, height, bands, type, optionPointers.data());
    if (!ds) throwFileError(userPathOf(path), lastError("cannot create the file"));
    rememberCreated(ds, path.string());
    return DatasetPtr(ds);
}

}  // namespace spectramap::gdal
