#include "util/uservector.h"

#include "util/error.h"
#include "util/inputfile.h"

namespace spectramap {

namespace {

// The name of the first of drivers that recognises the file from its first bytes, empty when none does.
std::string identifiedVectorDriver(const std::filesystem::path& path,
                                   const std::vector<std::string>& drivers) {
    for (const std::string& driver : drivers) {
        const char* const only[] = {driver.c_str(), nullptr};
        CPLErrorReset();
        if (GDALIdentifyDriverEx(path.c_str(), GDAL_OF_VECTOR, only, nullptr)) return driver;
    }
    return {};
}

}  // namespace

gdal::DatasetPtr openUserVector(const std::filesystem::path& path, const std::vector<std::string>& drivers,
                                const std::string& expected) {
    gdal::ensureInitialised();
    requireRegularFile(path);
    std::vector<const char*> names;
    for (const std::string& name : drivers) names.push_back(name.c_str());
    names.push_back(nullptr);
    CPLErrorReset();
    gdal::DatasetPtr ds(static_cast<GDALDataset*>(
        GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, names.data(), nullptr, nullptr)));
    if (ds) return ds;
    const std::string reason = gdal::lastError("");
    if (!identifiedVectorDriver(path, {"OGR_VRT"}).empty())
        throwFileError(
            path,
            "is an OGR virtual vector file (VRT), which is not accepted: a VRT can make Spectramap "
            "read any other file or fetch one over the network; give " +
                expected);
    if (const std::string other = identifiedVectorDriver(path, kWrittenVectorDrivers); !other.empty())
        throwFileError(path, "is a " + other + " file, not " + expected);
    throwFileError(path, "cannot be opened as " + expected + (reason.empty() ? "" : " (" + reason + ")"));
}

}  // namespace spectramap
