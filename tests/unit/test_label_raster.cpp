#include <gtest/gtest.h>

#include <gdal_priv.h>
#include <gdal_rat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <vector>

#include "cube/labelraster.h"
#include "errors.h"
#include "evaluate/classmatching.h"
#include "evaluate/truthnames.h"
#include "testdata.h"
#include "util/error.h"

using namespace spectramap;
using namespace spectramap::test;
using spectramap::test::contains;
using spectramap::test::errorOf;

namespace {
LabelRaster sampleRaster(int maxLabel) {
    LabelRaster raster;
    raster.width = 5;
    raster.height = 4;
    raster.labels.resize(20);
    for (int i = 0; i < 20; ++i)
        raster.labels[i] = static_cast<std::uint16_t>(i % 3 == 0 ? 0 : (i % 2 ? 1 : maxLabel));
    raster.categories = {{1, "grass", {10, 200, 30}}, {maxLabel, "water", {0, 90, 250}}};
    raster.geo.hasGeoTransform = true;
    raster.geo.geoTransform = {741000.0, 0.1, 0, 3390000.0, 0, -0.1};
    return raster;
}
// A width x (values / width) single-band raster of `type` holding `values`, with a no-data value if given.
void writeRaster(const std::filesystem::path& path, GDALDataType type, int width,
                 const std::vector<double>& values, const double* noData = nullptr) {
    GDALAllRegister();
    const int height = static_cast<int>(values.size()) / width;
    GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
    GDALDataset* ds = gtiff->Create(path.c_str(), width, height, 1, type, nullptr);
    ASSERT_NE(ds, nullptr);
    if (noData) ds->GetRasterBand(1)->SetNoDataValue(*noData);
    ASSERT_EQ(
        ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, width, height, const_cast<double*>(values.data()),
                                       width, height, GDT_Float64, 0, 0),
        CE_None);
    GDALClose(ds);
}

}  // namespace

class LabelRasterRoundTrip : public ::testing::TestWithParam<std::tuple<int, std::string>> {};

TEST_P(LabelRasterRoundTrip, LabelsNamesColoursAndGeoTransformSurvive) {
    const auto [maxLabel, extension] = GetParam();
    TempDir dir;
    const LabelRaster raster = sampleRaster(maxLabel);
    writeLabelRaster(raster, dir / ("labels" + extension));
    const LabelRaster back = readLabelRaster(dir / ("labels" + extension));
    EXPECT_EQ(back.labels, raster.labels);
    ASSERT_NE(back.category(1), nullptr);
    EXPECT_EQ(back.category(1)->name, "grass");
    ASSERT_NE(back.category(maxLabel), nullptr);
    EXPECT_EQ(back.category(maxLabel)->name, "water");
    if (maxLabel < 256) {
        EXPECT_EQ(back.category(maxLabel)->colour, (Rgb8{0, 90, 250}));
    }
    EXPECT_TRUE(back.geo.hasGeoTransform);
    EXPECT_DOUBLE_EQ(back.geo.geoTransform[0], 741000.0);
    EXPECT_DOUBLE_EQ(back.geo.geoTransform[5], -0.1);
}

INSTANTIATE_TEST_SUITE_P(ByteAndWide, LabelRasterRoundTrip,
                         ::testing::Values(std::tuple{2, std::string(".tif")},
                                           std::tuple{300, std::string(".tif")},
                                           std::tuple{2, std::string(".img")}));

// GTiff keeps category names in the .aux.xml sidecar; a truth.tif copied or mailed alone must keep them.
TEST(LabelRaster, GeoTiffNamesSurviveWithoutTheSidecar) {
    TempDir dir;
    writeLabelRaster(sampleRaster(2), dir / "truth.tif");
    std::filesystem::create_directory(dir / "copy");
    std::filesystem::copy_file(dir / "truth.tif", dir / "copy" / "truth.tif");
    ASSERT_FALSE(std::filesystem::exists(dir / "copy" / "truth.tif.aux.xml"));
    const LabelRaster back = readLabelRaster(dir / "copy" / "truth.tif");
    ASSERT_EQ(back.categories.size(), 2u);
    EXPECT_EQ(back.category(1)->name, "grass");
    EXPECT_EQ(back.category(2)->name, "water");
    EXPECT_EQ(back.category(2)->colour, (Rgb8{0, 90, 250}));  // the colour table is inside the TIFF
}

// Thematic rasters from GIS tools name their classes in a raster attribute table, not as category names.
TEST(LabelRaster, ReadsClassNamesFromARasterAttributeTable) {
    TempDir dir;
    const std::filesystem::path path = dir / "thematic.tif";
    GDALAllRegister();
    {
        GDALDriver* gtiff = GetGDALDriverManager()->GetDriverByName("GTiff");
        GDALDataset* ds = gtiff->Create(path.c_str(), 3, 1, 1, GDT_Byte, nullptr);
        ASSERT_NE(ds, nullptr);
        std::uint8_t labels[3] = {4, 9, 0};
        ASSERT_EQ(ds->GetRasterBand(1)->RasterIO(GF_Write, 0, 0, 3, 1, labels, 3, 1, GDT_Byte, 0, 0),
                  CE_None);
        GDALDefaultRasterAttributeTable rat;
        rat.CreateColumn("Value", GFT_Integer, GFU_MinMax);
        rat.CreateColumn("Class_Name", GFT_String, GFU_Name);
        rat.SetRowCount(2);
        rat.SetValue(0, 0, 4);
        rat.SetValue(0, 1, "water");
        rat.SetValue(1, 0, 9);
        rat.SetValue(1, 1, "grass");
        ASSERT_EQ(ds->GetRasterBand(1)->SetDefaultRAT(&rat), CE_None);
        GDALClose(ds);
    }
    const LabelRaster back = readLabelRaster(path);
    ASSERT_EQ(back.categories.size(), 2u);
    ASSERT_NE(back.category(4), nullptr);
    EXPECT_EQ(back.category(4)->name, "water");
    ASSERT_NE(back.category(9), nullptr);
    EXPECT_EQ(back.category(9)->name, "grass");
}

TEST(LabelRaster, ReadsEnviClassificationGroundTruth) {
    SPECTRAMAP_REQUIRE_SHARED_FILE("salinas_a/salinas_a_gt.hdr");
    const LabelRaster truth = readLabelRaster(sharedDataDir() / "salinas_a/salinas_a_gt.hdr");
    EXPECT_EQ(truth.width, 86);
    EXPECT_EQ(truth.height, 83);
    ASSERT_NE(truth.category(1), nullptr);
    EXPECT_EQ(truth.category(1)->name, "Brocoli_green_weeds_1");
    ASSERT_NE(truth.category(6), nullptr);
    EXPECT_EQ(truth.category(6)->name, "Lettuce_romaine_7wk");
    EXPECT_EQ(truth.category(1)->colour, (Rgb8{255, 0, 0}));
    const int maxLabel = *std::max_element(truth.labels.begin(), truth.labels.end());
    EXPECT_EQ(maxLabel, 6);
}

TEST(LabelRaster, RefusesMultiBandRasters) {
    SPECTRAMAP_REQUIRE_SHARED_FILE("samson/samson.img");
    try {
        readLabelRaster(sharedDataDir() / "samson/samson.img");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("one band"), std::string::npos) << e.what();
    }
}

TEST(LabelRaster, RefusesLabelsThatDoNotMatchTheSize) {
    TempDir dir;
    LabelRaster raster = sampleRaster(2);
    raster.labels.pop_back();
    EXPECT_THROW(writeLabelRaster(raster, dir / "bad.tif"), Error);
    EXPECT_FALSE(std::filesystem::exists(dir / "bad.tif"));
}

// Labels written as floats (EnMAP-Box, numpy, many GIS tools): read as the whole numbers they hold, NaN and
// the no-data value as unlabelled.
class FloatLabelRaster : public ::testing::TestWithParam<GDALDataType> {};

TEST_P(FloatLabelRaster, WholeNumbersAreReadNaNAndNoDataAreUnlabelled) {
    TempDir dir;
    const double noData = -32768;
    writeRaster(dir / "float.tif", GetParam(), 3, {0, 1, 2, 5, NAN, -32768, 65535, 3, 1}, &noData);
    const LabelRaster back = readLabelRaster(dir / "float.tif");
    EXPECT_EQ(back.width, 3);
    EXPECT_EQ(back.height, 3);
    EXPECT_EQ(back.labels, (std::vector<std::uint16_t>{0, 1, 2, 5, 0, 0, 65535, 3, 1}));
    EXPECT_EQ(back.noDataPixels, 2u);
    EXPECT_TRUE(back.categories.empty());
}

// Not a whole number, negative, too large: the file, the pixel (x, y) and the value as stored.
TEST_P(FloatLabelRaster, ValuesThatAreNoLabelNameThePixel) {
    TempDir dir;
    writeRaster(dir / "half.tif", GetParam(), 3, {0, 1, 2, 1, 1, 1.5});
    std::string message = errorOf([&] { readLabelRaster(dir / "half.tif"); });
    EXPECT_TRUE(contains(message, "half.tif: pixel (2, 1) holds 1.5, not a whole number")) << message;
    writeRaster(dir / "negative.tif", GetParam(), 2, {0, -1});
    message = errorOf([&] { readLabelRaster(dir / "negative.tif"); });
    EXPECT_TRUE(contains(message, "negative.tif: pixel (1, 0) holds -1, outside the label range 0-65535"))
        << message;
    writeRaster(dir / "large.tif", GetParam(), 1, {3, 70000});
    message = errorOf([&] { readLabelRaster(dir / "large.tif"); });
    EXPECT_TRUE(contains(message, "large.tif: pixel (0, 1) holds 70000, outside the label range")) << message;
    writeRaster(dir / "inf.tif", GetParam(), 1, {INFINITY});
    message = errorOf([&] { readLabelRaster(dir / "inf.tif"); });
    EXPECT_TRUE(contains(message, "inf.tif: pixel (0, 0) holds inf")) << message;
}

INSTANTIATE_TEST_SUITE_P(Float32AndFloat64, FloatLabelRaster, ::testing::Values(GDT_Float32, GDT_Float64));

// A Float32 0.1 prints as 0.1, not as the double it widens to.
TEST(LabelRaster, Float32ValueIsNamedAsStored) {
    TempDir dir;
    writeRaster(dir / "tenth.tif", GDT_Float32, 1, {0.1});
    const std::string message = errorOf([&] { readLabelRaster(dir / "tenth.tif"); });
    EXPECT_TRUE(contains(message, "holds 0.1, not a whole number")) << message;
}

// Integer rasters: a negative value names its pixel too, and the no-data value is unlabelled.
TEST(LabelRaster, IntegerRasterOutOfRangeNamesThePixelAndNoDataIsUnlabelled) {
    TempDir dir;
    writeRaster(dir / "int.tif", GDT_Int32, 2, {1, 2, 3, -5});
    const std::string message = errorOf([&] { readLabelRaster(dir / "int.tif"); });
    EXPECT_TRUE(contains(message, "int.tif: pixel (1, 1) holds -5, outside the label range 0-65535"))
        << message;
    const double noData = 255;
    writeRaster(dir / "byte.tif", GDT_Byte, 2, {1, 255, 3, 4}, &noData);
    const LabelRaster back = readLabelRaster(dir / "byte.tif");
    EXPECT_EQ(back.labels, (std::vector<std::uint16_t>{1, 0, 3, 4}));
    EXPECT_EQ(back.noDataPixels, 1u);
}

// The EnMAP Potsdam labels as shipped: float32, ids 0-4 in this tile, no category names.
TEST(LabelRaster, ReadsEnmapFloatLabels) {
    SPECTRAMAP_REQUIRE_SHARED_FILE("enmap_potsdam/labels/enmap_potsdam_tile_160_160.tif");
    const LabelRaster truth =
        readLabelRaster(sharedDataDir() / "enmap_potsdam/labels/enmap_potsdam_tile_160_160.tif");
    EXPECT_EQ(truth.width, 32);
    EXPECT_EQ(truth.height, 32);
    EXPECT_TRUE(truth.categories.empty());
    EXPECT_EQ(std::count_if(truth.labels.begin(), truth.labels.end(), [](auto v) { return v != 0; }), 160);
    EXPECT_EQ(*std::max_element(truth.labels.begin(), truth.labels.end()), 4);
}

TEST(TruthNames, ReadsIdNameLinesWithAnOptionalHeader) {
    TempDir dir;
    std::ofstream(dir / "names.csv") << "id,name\r\n1,water\n\n 2 , \"grass, wet\" \n0,unlabelled\n4,roof\n";
    const std::map<int, std::string> names = readTruthNames(dir / "names.csv");
    EXPECT_EQ(names, (std::map<int, std::string>{{1, "water"}, {2, "grass, wet"}, {4, "roof"}}));
    std::ofstream(dir / "bare.csv") << "3,soil\n";
    EXPECT_EQ(readTruthNames(dir / "bare.csv"), (std::map<int, std::string>{{3, "soil"}}));
}

TEST(TruthNames, BadLinesNameTheFileAndLine) {
    TempDir dir;
    const auto errorFor = [&](const std::string& text) {
        std::ofstream(dir / "bad.csv") << text;
        return errorOf([&] { readTruthNames(dir / "bad.csv"); });
    };
    std::string message = errorFor("id,name\n1,water\nx,grass\n");
    EXPECT_TRUE(contains(message, "bad.csv: line 3 (\"x,grass\"): wants id,name")) << message;
    message = errorFor("1,water\n1.5,grass\n");
    EXPECT_TRUE(contains(message, "line 2 (\"1.5,grass\")")) << message;
    message = errorFor("1,water\n70000,grass\n");
    EXPECT_TRUE(contains(message, "line 2")) << message;
    message = errorFor("1,water\n2\n");
    EXPECT_TRUE(contains(message, "line 2 (\"2\"): wants id,name: the name is missing")) << message;
    message = errorFor("1,water\n1,grass\n");
    EXPECT_TRUE(contains(message, "line 2 (\"1,grass\"): id 1 is named twice")) << message;
    message = errorFor("id,name\n");
    EXPECT_TRUE(contains(message, "names no class")) << message;
}

// Named by the file, a truth with bare ids matches a classification's classes by name.
TEST(TruthNames, NamedTruthMatchesByName) {
    LabelRaster truth;
    truth.width = 3;
    truth.height = 1;
    truth.labels = {1, 2, 0};
    applyTruthNames(truth, {{1, "water"}, {2, "grass"}});
    ASSERT_EQ(truth.categories.size(), 2u);
    EXPECT_EQ(truth.category(2)->name, "grass");
    LabelRaster predicted;
    predicted.width = 3;
    predicted.height = 1;
    predicted.labels = {2, 1, 1};
    predicted.categories = {{1, "Grass", {}}, {2, "Water", {}}};
    const ClassMatching m = matchClasses(predicted, truth);
    EXPECT_EQ(m.matchedBy, MatchedBy::Name);
    EXPECT_EQ(m.truthValueOf.at(1), 2);
    EXPECT_EQ(m.truthValueOf.at(2), 1);
}
