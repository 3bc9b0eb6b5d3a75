#include "util/gdalsupport.h"

#include <cpl_conv.h>
#include <cpl_error.h>

#include <cerrno>
#include <cstring>
#include <mutex>
#include <vector>

#include "util/error.h"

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
        // Side files (ENVI header, .aux.xml, ...) are then probed by name, the names the readers checked.
        CPLSetConfigOption("GDAL_DISABLE_READDIR_ON_OPEN", "TRUE");
        // Errors are surfaced through exceptions with CPLGetLastErrorMsg(); no printing to stderr from a
        // library.
        CPLSetErrorHandler(quietHandler);
    });
}

std::string lastError(const std::string& fallback) {
    // A full disk (or file size limit) shows in GDAL's messages as a driver detail ("TIFFRewriteDirectory:
    // Error fetching directory link"); the system's reason says what to do about it.
    const int systemError = outOfSpaceError ? outOfSpaceError : errno;
    const bool outOfSpace = isOutOfSpace(systemError);
    const char* message = CPLGetLastErrorMsg();
    std::string text = message && *message ? message : fallback;
    // Some drivers quote whole SQL scripts (GeoPackage on a full disk); the start says what failed.
    constexpr std::size_t kMaxLength = 300;
    if (text.size() > kMaxLength) text = text.substr(0, kMaxLength) + "...";
    if (outOfSpace && text.find(std::strerror(systemError)) == std::string::npos)
        text += std::string(" (") + std::strerror(systemError) + ")";
    return text;
}

void closeWritten(GDALDataset* ds, const std::filesystem::path& reportedPath) {
    CPLErrorReset();
    errno = 0;
    outOfSpaceError = 0;
    GDALClose(ds);
    if (CPLGetLastErrorType() >= CE_Failure)
        throwFileError(reportedPath, lastError("finishing the file failed (disk full?)"));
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
    if (!driver) throwFileError(path, "GDAL has no " + driverName + " driver");
    std::vector<char*> optionPointers;
    for (const auto& option : options) optionPointers.push_back(const_cast<char*>(option.c_str()));
    optionPointers.push_back(nullptr);
    CPLErrorReset();
    GDALDataset* ds = driver->Create(path.c_str(), width, height, bands, type, optionPointers.data());
    if (!ds) throwFileError(path, lastError("cannot create the file"));
    return DatasetPtr(ds);
}

}  // namespace spectramap::gdal
