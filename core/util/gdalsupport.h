#pragma once
// Small glue between GDAL's C API and our error handling (private to core).
#include <gdal_priv.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace spectramap::gdal {

// Registers the drivers once and routes GDAL's own error printing into a buffer (we report errors ourselves).
void ensureInitialised();
// The last GDAL error message, or fallback if there is none.
std::string lastError(const std::string& fallback);

// Closes without checks (an aborted write: its staged file is removed anyway).
void closeUnchecked(GDALDataset* ds);
struct DatasetCloser {
    void operator()(GDALDataset* ds) const { closeUnchecked(ds); }
};
using DatasetPtr = std::unique_ptr<GDALDataset, DatasetCloser>;

// Closes (flushes) a dataset being written; GDAL 3.6's GDALClose returns nothing, so errors are read back,
// and then the file is opened and read as the next program will (see verifyReadBack).
void closeWritten(DatasetPtr& ds, const std::filesystem::path& reportedPath);
void closeWritten(GDALDataset* ds, const std::filesystem::path& reportedPath);

// Opens a local file for reading with only the named drivers (no VRT, no network driver unless named);
// nullptr when none of them opens it (GDAL's reason in lastError). The caller checks the path first
// (requireRegularFile).
DatasetPtr openReadOnly(const std::filesystem::path& path, const std::vector<std::string>& drivers);
// Whether the named driver recognises the file from its first bytes (no dataset is opened).
bool identifiedAs(const std::filesystem::path& path, const char* driverName);
// Creates a dataset with a driver; throws Error naming the path.
DatasetPtr create(const std::string& driverName, const std::filesystem::path& path, int width, int height,
                  int bands, GDALDataType type, const std::vector<std::string>& options = {});

}  // namespace spectramap::gdal
