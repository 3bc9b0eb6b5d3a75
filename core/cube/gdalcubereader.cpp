#include "cube/gdalcubereader.h"

#include <cpl_string.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "cube/enviheaderfields.h"
#include "cube/userraster.h"
#include "util/error.h"
#include "util/gdalsupport.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

struct TypeMapping {
    SampleType cubeType;
    GDALDataType readType;  // what we ask GDAL to deliver
    bool converted;
};

TypeMapping mapType(GDALDataType stored, const fs::path& path) {
    switch (stored) {
        case GDT_Byte:
            return {SampleType::UInt8, GDT_Byte, false};
        case GDT_UInt16:
            return {SampleType::UInt16, GDT_UInt16, false};
        case GDT_Int16:
            return {SampleType::Int16, GDT_Int16, false};
        case GDT_Float32:
            return {SampleType::Float32, GDT_Float32, false};
        case GDT_UInt32:
        case GDT_Int32:
        case GDT_Float64:
        case GDT_Int64:
        case GDT_UInt64:
            return {SampleType::Float32, GDT_Float32, true};
        default:
            break;
    }
    throwFileError(path, std::string("unsupported sample type ") + GDALGetDataTypeName(stored) +
                             " (complex or unknown); cubes hold uint8, uint16, int16 or float32");
}

std::string enviField(GDALDataset& ds, const char* key) {
    const char* value = ds.GetMetadataItem(key, "ENVI");
    return value ? value : "";
}

std::string interleaveOf(GDALDataset& ds) {
    const std::string envi = enviField(ds, "interleave");
    if (!envi.empty()) {
        std::string upper = envi;
        std::transform(upper.begin(), upper.end(), upper.begin(), ::toupper);
        return upper;
    }
    const char* structure = ds.GetMetadataItem("INTERLEAVE", "IMAGE_STRUCTURE");
    if (!structure) return ds.GetRasterCount() == 1 ? "BSQ" : "";
    const std::string value = structure;
    if (value == "PIXEL") return "BIP";
    if (value == "LINE") return "BIL";
    if (value == "BAND") return "BSQ";
    return value;
}

void readEnviMetadata(GDALDataset& ds, const fs::path& path, CubeMetadata& meta) {
    char** fields = ds.GetMetadata("ENVI");
    for (int i = 0; fields && fields[i]; ++i) {
        char* key = nullptr;
        const char* value = CPLParseNameValue(fields[i], &key);
        if (key) meta.sourceFields[key] = value ? value : "";
        CPLFree(key);
    }
    const std::string unitText = enviField(ds, "wavelength_units");
    std::string note;
    double factor = 1.0;
    if (const auto text = enviField(ds, "wavelength"); !text.empty()) {
        meta.wavelengthsNm = parseEnviNumberList(text, path, "wavelength");
        factor = wavelengthFactorToNm(meta.wavelengthsNm, unitText, path, &note);
        for (double& w : meta.wavelengthsNm) w *= factor;
    }
    if (!note.empty()) meta.warnings.push_back(note);
    if (const auto text = enviField(ds, "fwhm"); !text.empty()) {
        meta.fwhmNm = parseEnviNumberList(text, path, "fwhm");
        for (double& w : meta.fwhmNm) w *= factor;  // FWHM is given in the wavelength unit
    }
    if (const auto text = enviField(ds, "band_names"); !text.empty()) meta.bandNames = splitEnviList(text);
    if (const auto text = enviField(ds, "data_ignore_value"); !text.empty()) {
        const auto values = parseEnviNumberList(text, path, "data ignore value");
        if (!values.empty()) meta.dataIgnoreValue = values.front();
    }
    if (const auto text = enviField(ds, "description"); !text.empty()) {
        std::string d = text;
        if (!d.empty() && d.front() == '{') d.erase(0, 1);
        if (!d.empty() && d.back() == '}') d.pop_back();
        meta.description = d;
    }
}

// GeoTIFF and others: GDAL's band metadata items "wavelength", "fwhm" and "wavelength_units".
void readBandMetadata(GDALDataset& ds, const fs::path& path, CubeMetadata& meta) {
    const int bands = ds.GetRasterCount();
    std::vector<double> wavelengths, fwhm;
    std::string unit;
    for (int b = 1; b <= bands; ++b) {
        GDALRasterBand* band = ds.GetRasterBand(b);
        const char* wl = band->GetMetadataItem("wavelength");
        if (!wl) wl = band->GetMetadataItem("WAVELENGTH");
        if (wl) wavelengths.push_back(std::atof(wl));
        const char* fw = band->GetMetadataItem("fwhm");
        if (!fw) fw = band->GetMetadataItem("FWHM");
        if (fw) fwhm.push_back(std::atof(fw));
        const char* u = band->GetMetadataItem("wavelength_units");
        if (!u) u = band->GetMetadataItem("WAVELENGTH_UNITS");
        if (u) unit = u;
        const char* description = band->GetDescription();
        meta.bandNames.push_back(description ? description : "");
    }
    if (std::all_of(meta.bandNames.begin(), meta.bandNames.end(), [](const auto& n) { return n.empty(); }))
        meta.bandNames.clear();
    if (!wavelengths.empty()) {
        if (static_cast<int>(wavelengths.size()) != bands)
            throwFileError(path, "only " + std::to_string(wavelengths.size()) + " of " +
                                     std::to_string(bands) + " bands carry a wavelength");
        std::string note;
        const double factor = wavelengthFactorToNm(wavelengths, unit, path, &note);
        if (!note.empty()) meta.warnings.push_back(note);
        for (double& w : wavelengths) w *= factor;
        meta.wavelengthsNm = std::move(wavelengths);
        if (static_cast<int>(fwhm.size()) == bands) {
            for (double& w : fwhm) w *= factor;
            meta.fwhmNm = std::move(fwhm);
        }
    }
    int hasNoData = 0;
    const double noData = ds.GetRasterBand(1)->GetNoDataValue(&hasNoData);
    if (hasNoData) meta.dataIgnoreValue = noData;
    char** fields = ds.GetMetadata();
    for (int i = 0; fields && fields[i]; ++i) {
        char* key = nullptr;
        const char* value = CPLParseNameValue(fields[i], &key);
        if (key) meta.sourceFields[key] = value ? value : "";
        CPLFree(key);
    }
    if (const char* d = ds.GetMetadataItem("description")) meta.description = d;
}

void validateSpectralAxis(const CubeMetadata& meta, int bands, const fs::path& path) {
    if (!meta.wavelengthsNm.empty() && static_cast<int>(meta.wavelengthsNm.size()) != bands)
        throwFileError(path, "the header lists " + std::to_string(meta.wavelengthsNm.size()) +
                                 " wavelengths for " + std::to_string(bands) + " bands");
    if (!meta.bandNames.empty() && static_cast<int>(meta.bandNames.size()) != bands)
        throwFileError(path, "the header lists " + std::to_string(meta.bandNames.size()) +
                                 " band names for " + std::to_string(bands) + " bands");
    if (!meta.fwhmNm.empty() && static_cast<int>(meta.fwhmNm.size()) != bands)
        throwFileError(path, "the header lists " + std::to_string(meta.fwhmNm.size()) + " FWHM values for " +
                                 std::to_string(bands) + " bands");
    for (double w : meta.wavelengthsNm)
        if (!(w > 0)) throwFileError(path, "wavelength " + std::to_string(w) + " is not positive");
}

// A GeoTIFF's or a VRT's size is a number in its header, not bounded by its bytes as an ENVI file's is (the
// header check compares those): a small compressed file, or a VRT of a few lines, may declare terabytes, and
// reading it would allocate them. The bound is every file the dataset reads (a VRT's sources included):
// hyperspectral samples compress a few times at most; more than kMaxCompression times those bytes, beyond
// 1 GiB, is a damaged or crafted file.
void checkDeclaredSize(GDALDataset& ds, const fs::path& path, const std::string& kind) {
    constexpr double kMaxCompression = 100, kAlwaysBytes = 1024.0 * 1024 * 1024;
    const double declaredBytes = double(ds.GetRasterXSize()) * ds.GetRasterYSize() * ds.GetRasterCount() *
                                 GDALGetDataTypeSizeBytes(ds.GetRasterBand(1)->GetRasterDataType());
    if (declaredBytes <= kAlwaysBytes) return;
    double fileBytes = 0;
    const CPLStringList files(ds.GetFileList());
    for (int i = 0; i < files.size(); ++i) {
        std::error_code ec;
        const auto size = fs::file_size(files[i], ec);
        if (!ec) fileBytes += double(size);
    }
    if (declaredBytes <= kMaxCompression * fileBytes) return;
    char text[280];
    std::snprintf(text, sizeof text,
                  "the %s declares %d x %d pixels x %d bands (%.3g GB) in %.0f bytes of files, more than %.0f "
                  "times their size: a damaged or crafted file",
                  kind.c_str(), ds.GetRasterXSize(), ds.GetRasterYSize(), ds.GetRasterCount(),
                  declaredBytes / 1e9, fileBytes, kMaxCompression);
    throwFileError(path, text);
}

CubeInfo describe(const UserRaster& raster, const fs::path& path) {
    GDALDataset& ds = *raster.dataset;
    CubeInfo info;
    info.width = ds.GetRasterXSize();
    info.height = ds.GetRasterYSize();
    info.bands = ds.GetRasterCount();
    if (info.bands <= 0) throwFileError(path, "the raster has 0 bands");
    if (info.width <= 0 || info.height <= 0) throwFileError(path, "the raster has no pixels");
    const std::string driver = ds.GetDriver() ? ds.GetDriver()->GetDescription() : "";
    if (!raster.envi && driver == "GTiff") checkDeclaredSize(ds, path, "GeoTIFF");
    if (!raster.envi && driver == "VRT") checkDeclaredSize(ds, path, "VRT");
    const GDALDataType stored = ds.GetRasterBand(1)->GetRasterDataType();
    for (int b = 2; b <= info.bands; ++b)
        if (ds.GetRasterBand(b)->GetRasterDataType() != stored)
            throwFileError(path, "bands have different sample types; a cube needs one type");
    const TypeMapping mapping = mapType(stored, path);
    info.sampleType = mapping.cubeType;
    CubeMetadata& meta = info.metadata;
    meta.sourcePath = path.string();
    meta.sourceFormat = ds.GetDriver() ? ds.GetDriver()->GetDescription() : "";
    meta.sourceInterleave = interleaveOf(ds);
    if (mapping.converted) meta.sourceSampleType = GDALGetDataTypeName(stored);
    if (raster.envi) {
        readEnviMetadata(ds, path, meta);
    } else {
        readBandMetadata(ds, path, meta);
    }
    validateSpectralAxis(meta, info.bands, path);
    if (meta.wavelengthsNm.size() > 1 &&
        !std::is_sorted(meta.wavelengthsNm.begin(), meta.wavelengthsNm.end(), std::less_equal<double>()))
        meta.warnings.push_back(
            "wavelengths are not increasing (overlapping spectrometers?); bands keep file order");
    double transform[6];
    if (ds.GetGeoTransform(transform) == CE_None) {
        std::copy(transform, transform + 6, meta.geo.geoTransform.begin());
        meta.geo.hasGeoTransform = true;
    }
    if (const char* wkt = ds.GetProjectionRef(); wkt && *wkt) meta.geo.projectionWkt = wkt;
    return info;
}

}  // namespace

CubeInfo readCubeInfoWithGdal(const fs::path& path) {
    return describe(openUserRaster(path), path);
}

namespace {

// The ENVI data file when it already holds exactly the bytes of our buffer (BIP, native byte order, no type
// conversion): then one sequential read replaces GDAL's per-band block cache, which for a 164-band frame is
// both slow and as large as the cube again.
std::optional<std::uintmax_t> directlyReadableEnvi(const UserRaster& raster, const CubeInfo& info,
                                                   bool converted) {
    if (!raster.envi || info.metadata.sourceInterleave != "BIP" || converted) return std::nullopt;
    const bool littleEndianFile = raster.envi->byteOrder == 0;
    if (littleEndianFile != (CPL_IS_LSB == 1)) return std::nullopt;
    return raster.envi->headerOffsetBytes;
}

void readRawInto(const fs::path& file, std::uintmax_t offset, std::byte* buffer, std::size_t bytes) {
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file.c_str(), "rb"), &std::fclose);
    if (!in) throwFileError(file, "cannot open the data file");
    if (std::fseek(in.get(), static_cast<long>(offset), SEEK_SET) != 0 ||
        std::fread(buffer, 1, bytes, in.get()) != bytes)
        throwFileError(file, "reading the samples failed (file shorter than its header says?)");
}

}  // namespace

Cube readCubeWithGdal(const fs::path& path) {
    const UserRaster raster = openUserRaster(path);
    GDALDataset* ds = raster.dataset.get();
    CubeInfo info = describe(raster, path);
    const GDALDataType stored = ds->GetRasterBand(1)->GetRasterDataType();
    const TypeMapping mapping = mapType(stored, path);
    // The samples go into a pooled buffer when one of this size is free (cubebufferpool.h): a frame after
    // frame loop reads into the last frame's memory.
    Cube cube(info.height, info.width, info.bands, info.sampleType, false);
    if (const auto offset = directlyReadableEnvi(raster, info, mapping.converted)) {
        readRawInto(path, *offset, cube.bytes(), cube.byteSize());
        cube.metadata() = std::move(info.metadata);
        return cube;
    }
    const GSpacing sampleBytes = static_cast<GSpacing>(bytesPerSample(info.sampleType));
    const GSpacing lineBytes = sampleBytes * info.bands * info.width;
    // Straight into the BIP buffer (GDAL de-interleaves BSQ/BIL on the way), in row chunks with the block
    // cache flushed after each, so memory stays near the cube's own size.
    const int rowsPerChunk = std::max(1, static_cast<int>((64 << 20) / std::max<GSpacing>(1, lineBytes)));
    for (int row = 0; row < info.height; row += rowsPerChunk) {
        const int rows = std::min(rowsPerChunk, info.height - row);
        CPLErrorReset();
        const CPLErr err = ds->RasterIO(GF_Read, 0, row, info.width, rows, cube.bytes() + row * lineBytes,
                                        info.width, rows, mapping.readType, info.bands, nullptr,
                                        sampleBytes * info.bands, lineBytes, sampleBytes, nullptr);
        if (err != CE_None) throwFileError(path, gdal::lastError("reading the samples failed"));
        ds->FlushCache();
    }
    cube.metadata() = std::move(info.metadata);
    return cube;
}

}  // namespace spectramap
