#include "cube/labelraster.h"

#include <gdal_rat.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>

#include "cube/userraster.h"
#include "util/atomicfile.h"
#include "util/error.h"
#include "util/gdalsupport.h"
#include "util/rastersize.h"

namespace fs = std::filesystem;

namespace spectramap {

namespace {

constexpr const char* kClassNameKey = "SPECTRAMAP_CLASS_NAME_";

// The names writeLabelRaster embeds in a GeoTIFF's band metadata, for a file whose .aux.xml is gone.
std::map<int, std::string> embeddedClassNames(GDALRasterBand& band) {
    std::map<int, std::string> names;
    const std::string prefix = kClassNameKey;
    for (char** item = band.GetMetadata(); item && *item; ++item) {
        const std::string entry = *item;
        const auto equals = entry.find('=');
        if (equals == std::string::npos || entry.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = entry.substr(prefix.size(), equals - prefix.size());
        if (digits.empty() || digits.size() > 5 ||
            !std::all_of(digits.begin(), digits.end(), [](unsigned char ch) { return std::isdigit(ch); }))
            continue;
        const int value = std::stoi(digits);
        if (value <= 65535 && equals + 1 < entry.size()) names[value] = entry.substr(equals + 1);
    }
    return names;
}

// Class names in a raster attribute table (thematic rasters from GIS tools): the name column (GFU_Name, else
// one called "class_name", "class" or "name") against the value column (GFU_MinMax / GFU_Min, else "value"),
// or the row number where there is none.
std::map<int, std::string> attributeTableNames(GDALRasterBand& band) {
    std::map<int, std::string> names;
    const GDALRasterAttributeTable* rat = band.GetDefaultRAT();
    if (!rat || rat->GetRowCount() <= 0) return names;
    const auto columnNamed = [&](std::initializer_list<const char*> wanted) {
        for (int c = 0; c < rat->GetColumnCount(); ++c)
            for (const char* w : wanted)
                if (EQUAL(rat->GetNameOfCol(c), w)) return c;
        return -1;
    };
    int nameColumn = rat->GetColOfUsage(GFU_Name);
    if (nameColumn < 0) nameColumn = columnNamed({"class_name", "classname", "class", "name"});
    if (nameColumn < 0 || rat->GetTypeOfCol(nameColumn) != GFT_String) return names;
    int valueColumn = rat->GetColOfUsage(GFU_MinMax);
    if (valueColumn < 0) valueColumn = rat->GetColOfUsage(GFU_Min);
    if (valueColumn < 0) valueColumn = columnNamed({"value"});
    for (int row = 0; row < rat->GetRowCount(); ++row) {
        const int value = valueColumn < 0 ? row : rat->GetValueAsInt(row, valueColumn);
        const char* name = rat->GetValueAsString(row, nameColumn);
        if (value >= 0 && value <= 65535 && name && *name) names[value] = name;
    }
    return names;
}

// A raster value as the file holds it: a Float32 1.1 prints as 1.1, not 1.100000023841858.
std::string labelValueText(double value, bool float32) {
    char text[40];
    const auto end = float32 ? std::to_chars(text, text + sizeof text, static_cast<float>(value)).ptr
                             : std::to_chars(text, text + sizeof text, value).ptr;
    return std::string(text, end);
}

}  // namespace

const LabelCategory* LabelRaster::category(int value) const {
    auto it = std::find_if(categories.begin(), categories.end(),
                           [value](const auto& c) { return c.value == value; });
    return it == categories.end() ? nullptr : &*it;
}

void writeLabelRaster(const LabelRaster& raster, const fs::path& path) {
    if (raster.width <= 0 || raster.height <= 0 ||
        raster.labels.size() != static_cast<std::size_t>(raster.width) * raster.height)
        throwFileError(path, "refusing to write a label raster whose size does not match its labels");
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    const bool geoTiff = ext == ".tif" || ext == ".tiff";
    int maxValue = 0;
    for (auto v : raster.labels) maxValue = std::max<int>(maxValue, v);
    for (const auto& c : raster.categories) maxValue = std::max(maxValue, c.value);
    const bool byteLabels = maxValue < 256;
    const GDALDataType type = byteLabels ? GDT_Byte : GDT_UInt16;

    StagedOutput staged(path);
    {
        std::vector<std::string> options;
        if (geoTiff) options = {"COMPRESS=DEFLATE", "TILED=YES"};
        auto ds = gdal::create(geoTiff ? "GTiff" : "ENVI", staged.tempPath(), raster.width, raster.height, 1,
                               type, options);
        GDALRasterBand* band = ds->GetRasterBand(1);
        // Category names and colour table are indexed by label value; gaps get empty names and black.
        std::vector<std::string> names(maxValue + 1);
        GDALColorTable colours;
        for (int v = 0; v <= maxValue; ++v) {
            const GDALColorEntry black{0, 0, 0, 255};
            colours.SetColorEntry(v, &black);
        }
        for (const auto& c : raster.categories) {
            if (c.value < 0) continue;
            names[c.value] = c.name;
            const GDALColorEntry entry{c.colour.r, c.colour.g, c.colour.b, 255};
            colours.SetColorEntry(c.value, &entry);
        }
        std::vector<char*> namePointers;
        for (auto& n : names) namePointers.push_back(n.data());
        namePointers.push_back(nullptr);
        band->SetCategoryNames(namePointers.data());
        // GTiff keeps category names in the .aux.xml sidecar only, which a copied or mailed truth.tif
        // loses; band metadata lives inside the TIFF (GDAL_METADATA tag), so the names travel with it.
        if (geoTiff)
            for (const auto& c : raster.categories)
                if (c.value >= 0 && !c.name.empty())
                    band->SetMetadataItem((kClassNameKey + std::to_string(c.value)).c_str(), c.name.c_str());
        if (byteLabels || geoTiff) band->SetColorTable(&colours);
        if (raster.geo.hasGeoTransform) {
            double transform[6];
            std::copy(raster.geo.geoTransform.begin(), raster.geo.geoTransform.end(), transform);
            ds->SetGeoTransform(transform);
        }
        if (!raster.geo.projectionWkt.empty()) ds->SetProjection(raster.geo.projectionWkt.c_str());
        CPLErrorReset();
        if (band->RasterIO(GF_Write, 0, 0, raster.width, raster.height,
                           const_cast<std::uint16_t*>(raster.labels.data()), raster.width, raster.height,
                           GDT_UInt16, 0, 0, nullptr) != CE_None)
            throwFileError(path, gdal::lastError("writing the labels failed (disk full?)"));
        gdal::closeWritten(ds, path);
    }
    staged.commit();
}

LabelRaster readLabelRaster(const fs::path& inputPath) {
    const fs::path path = userRasterDataFile(inputPath);
    const UserRaster opened = openUserRaster(path);
    GDALDataset* ds = opened.dataset.get();
    if (ds->GetRasterCount() != 1)
        throwFileError(path,
                       "a label raster has one band, this file has " + std::to_string(ds->GetRasterCount()));
    GDALRasterBand* band = ds->GetRasterBand(1);
    const GDALDataType type = band->GetRasterDataType();
    const bool floatLabels = type == GDT_Float32 || type == GDT_Float64;
    if (type != GDT_Byte && type != GDT_UInt16 && type != GDT_Int16 && type != GDT_UInt32 &&
        type != GDT_Int32 && !floatLabels)
        throwFileError(path, std::string("labels must be integers (or whole numbers stored as floats), this "
                                         "raster holds ") +
                                 GDALGetDataTypeName(type));
    LabelRaster raster;
    raster.width = ds->GetRasterXSize();
    raster.height = ds->GetRasterYSize();
    try {  // a compressed GeoTIFF may declare any size
        checkRasterCells(raster.width, raster.height, "the label raster");
    } catch (const Error& e) {
        throwFileError(path, e.what());
    }
    // Float64 holds every value of every accepted type exactly.
    std::vector<double> cells(static_cast<std::size_t>(raster.width) * raster.height);
    CPLErrorReset();
    if (band->RasterIO(GF_Read, 0, 0, raster.width, raster.height, cells.data(), raster.width, raster.height,
                       GDT_Float64, 0, 0, nullptr) != CE_None)
        throwFileError(path, gdal::lastError("reading the labels failed"));
    int hasNoData = 0;
    const double noData = band->GetNoDataValue(&hasNoData);
    raster.labels.resize(cells.size());
    for (std::size_t i = 0; i < cells.size(); ++i) {
        const double v = cells[i];
        // Tools that write labels as floats mark unlabelled pixels with NaN or the raster's no-data value.
        if (std::isnan(v) || (hasNoData && v == noData)) {
            raster.labels[i] = 0;
            ++raster.noDataPixels;
            continue;
        }
        if (v == std::floor(v) && v >= 0 && v <= 65535) {
            raster.labels[i] = static_cast<std::uint16_t>(v);
            continue;
        }
        const std::string where = "pixel (" + std::to_string(i % raster.width) + ", " +
                                  std::to_string(i / raster.width) + ") holds " +
                                  labelValueText(v, type == GDT_Float32);
        throwFileError(path, where + (v == std::floor(v) ? ", outside the label range 0-65535"
                                                         : ", not a whole number: labels are class ids "
                                                           "0-65535 (0 = unlabelled)"));
    }
    // GTiff loads its .aux.xml (where category names live) lazily: ask for the colour table first.
    ds->GetMetadata();
    const GDALColorTable* colours = band->GetColorTable();
    std::map<int, std::string> names;
    if (char** list = band->GetCategoryNames())
        for (int v = 0; list[v]; ++v)
            if (*list[v]) names[v] = list[v];
    if (names.empty()) names = embeddedClassNames(*band);
    if (names.empty()) names = attributeTableNames(*band);
    for (const auto& [v, name] : names) {
        LabelCategory c;
        c.value = v;
        c.name = name;
        if (colours && v < colours->GetColorEntryCount()) {
            const GDALColorEntry* e = colours->GetColorEntry(v);
            c.colour = Rgb8{static_cast<std::uint8_t>(e->c1), static_cast<std::uint8_t>(e->c2),
                            static_cast<std::uint8_t>(e->c3)};
        }
        raster.categories.push_back(std::move(c));
    }
    double transform[6];
    if (ds->GetGeoTransform(transform) == CE_None) {
        std::copy(transform, transform + 6, raster.geo.geoTransform.begin());
        raster.geo.hasGeoTransform = true;
    }
    if (const char* wkt = ds->GetProjectionRef(); wkt && *wkt) raster.geo.projectionWkt = wkt;
    return raster;
}

}  // namespace spectramap
