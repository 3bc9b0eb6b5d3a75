#include "cube/cubewriter.h"

#include <cctype>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include <cpl_conv.h>

#include "util/atomicfile.h"
#include "util/error.h"
#include "util/gdalsupport.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

GDALDataType gdalTypeOf(SampleType type) {
    switch (type) {
        case SampleType::UInt8:
            return GDT_Byte;
        case SampleType::UInt16:
            return GDT_UInt16;
        case SampleType::Int16:
            return GDT_Int16;
        case SampleType::Float32:
            return GDT_Float32;
    }
    return GDT_Float32;
}

std::string formatNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.10g", value);
    return buffer;
}

std::string enviList(const std::vector<double>& values) {
    std::string out = "{";
    for (std::size_t i = 0; i < values.size(); ++i) out += (i ? ", " : " ") + formatNumber(values[i]);
    return out + " }";
}

void checkWritable(const Cube& cube, const fs::path& path) {
    if (cube.empty()) throwFileError(path, "refusing to write an empty cube");
}

void writeSamples(GDALDataset& ds, const Cube& cube, const fs::path& path) {
    const GSpacing sampleBytes = static_cast<GSpacing>(bytesPerSample(cube.sampleType()));
    CPLErrorReset();
    const CPLErr err = ds.RasterIO(
        GF_Write, 0, 0, cube.width(), cube.height(), const_cast<std::byte*>(cube.bytes()), cube.width(),
        cube.height(), gdalTypeOf(cube.sampleType()), cube.bands(), nullptr, sampleBytes * cube.bands(),
        sampleBytes * cube.bands() * cube.width(), sampleBytes, nullptr);
    if (err != CE_None) throwFileError(path, gdal::lastError("writing the samples failed (disk full?)"));
}

void writeGeoReference(GDALDataset& ds, const GeoReference& geo) {
    if (geo.hasGeoTransform) {
        double transform[6];
        std::copy(geo.geoTransform.begin(), geo.geoTransform.end(), transform);
        ds.SetGeoTransform(transform);
    }
    if (!geo.projectionWkt.empty()) ds.SetProjection(geo.projectionWkt.c_str());
}

}  // namespace

void writeCubeEnvi(const Cube& cube, const fs::path& path) {
    checkWritable(cube, path);
    StagedOutput staged(path);
    // Everything lives in the .hdr: no .aux.xml sidecar (it would also carry the temporary name).
    CPLSetThreadLocalConfigOption("GDAL_PAM_ENABLED", "NO");
    struct RestorePam {
        ~RestorePam() { CPLSetThreadLocalConfigOption("GDAL_PAM_ENABLED", nullptr); }
    } restorePam;
    {
        auto ds = gdal::create("ENVI", staged.tempPath(), cube.width(), cube.height(), cube.bands(),
                               gdalTypeOf(cube.sampleType()), {"INTERLEAVE=BIP"});
        const CubeMetadata& meta = cube.metadata();
        // GDAL writes the dataset description (by default the file name, here the temporary one) to the
        // header.
        ds->SetDescription(meta.description.empty() ? "Spectramap cube" : meta.description.c_str());
        if (cube.hasWavelengths()) {
            ds->SetMetadataItem("wavelength", enviList(meta.wavelengthsNm).c_str(), "ENVI");
            ds->SetMetadataItem("wavelength_units", "Nanometers", "ENVI");
        }
        if (static_cast<int>(meta.fwhmNm.size()) == cube.bands())
            ds->SetMetadataItem("fwhm", enviList(meta.fwhmNm).c_str(), "ENVI");
        // What the values measure, where the cube says (valueunit.h reads them back): a reflectance cube
        // stored as integers needs its scale factor.
        for (const auto& [key, value] : meta.sourceFields) {
            std::string name = key;
            for (char& c : name) c = c == ' ' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (name == "reflectance_scale_factor" || name == "data_units")
                ds->SetMetadataItem(name.c_str(), value.c_str(), "ENVI");
        }
        if (meta.dataIgnoreValue)  // GDAL writes the bands' nodata value as "data ignore value"
            for (int b = 1; b <= cube.bands(); ++b)
                ds->GetRasterBand(b)->SetNoDataValue(*meta.dataIgnoreValue);
        if (static_cast<int>(meta.bandNames.size()) == cube.bands())
            for (int b = 0; b < cube.bands(); ++b)
                ds->GetRasterBand(b + 1)->SetDescription(meta.bandNames[b].c_str());
        writeGeoReference(*ds, meta.geo);
        writeSamples(*ds, cube, path);
        gdal::closeWritten(ds, path);
    }
    staged.commit();
}

void writeCubeGeoTiff(const Cube& cube, const fs::path& path) {
    checkWritable(cube, path);
    StagedOutput staged(path);
    {
        std::vector<std::string> options{"INTERLEAVE=PIXEL", "COMPRESS=DEFLATE", "TILED=YES",
                                         "BIGTIFF=IF_SAFER"};
        if (cube.sampleType() == SampleType::Float32) options.push_back("PREDICTOR=3");
        auto ds = gdal::create("GTiff", staged.tempPath(), cube.width(), cube.height(), cube.bands(),
                               gdalTypeOf(cube.sampleType()), options);
        const CubeMetadata& meta = cube.metadata();
        for (int b = 0; b < cube.bands(); ++b) {
            GDALRasterBand* band = ds->GetRasterBand(b + 1);
            if (cube.hasWavelengths()) {
                band->SetMetadataItem("wavelength", formatNumber(meta.wavelengthsNm[b]).c_str());
                band->SetMetadataItem("wavelength_units", "nm");
            }
            if (static_cast<int>(meta.fwhmNm.size()) == cube.bands())
                band->SetMetadataItem("fwhm", formatNumber(meta.fwhmNm[b]).c_str());
            if (static_cast<int>(meta.bandNames.size()) == cube.bands())
                band->SetDescription(meta.bandNames[b].c_str());
            if (meta.dataIgnoreValue) band->SetNoDataValue(*meta.dataIgnoreValue);
        }
        if (!meta.description.empty()) ds->SetMetadataItem("description", meta.description.c_str());
        writeGeoReference(*ds, meta.geo);
        writeSamples(*ds, cube, path);
        gdal::closeWritten(ds, path);
    }
    staged.commit();
}

void writeCube(const Cube& cube, const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (ext == ".tif" || ext == ".tiff")
        writeCubeGeoTiff(cube, path);
    else
        writeCubeEnvi(cube, path);
}

}  // namespace spectramap
