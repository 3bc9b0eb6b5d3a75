#include <gtest/gtest.h>

#include <gdal_priv.h>
#include <gdal_rat.h>

#include <cstdint>
#include <filesystem>

#include "cube/labelraster.h"
#include "testdata.h"
#include "util/error.h"

using namespace spectramap;
using namespace spectramap::test;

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

TEST(LabelRaster, RefusesMultiBandAndFloatRasters) {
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
