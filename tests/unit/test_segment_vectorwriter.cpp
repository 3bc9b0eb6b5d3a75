// GeoPackage output of region polygons, read back through OGR.
#include <gtest/gtest.h>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <memory>

#include "labelart.h"
#include "segment/boundaryapproximation.h"
#include "segment/regionvectorwriter.h"
#include "testdata.h"

using namespace spectramap;
using namespace spectramap::test;

TEST(PolygonOutput, GeoPackageHoldsOneValidFeaturePerRegion) {
    TempDir dir;
    const RegionMap map = regionsOf(blobbyLabels(40, 30, 3, 5));
    ApproximationOptions approx;
    approx.tolerancePx = 1.5;
    const std::vector<Region> regions = approximateRegions(map, approx);
    RegionVectorOptions options;
    options.categories = {{0, "grass", {0, 200, 0}}, {1, "road", {90, 90, 90}}, {2, "water", {0, 0, 255}}};
    options.pixelAreaM2 = 0.25;
    const auto path = dir / "polygons.gpkg";
    writeRegionsGeoPackage(path, regions, options);

    GDALAllRegister();
    std::unique_ptr<GDALDataset> ds(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR));
    ASSERT_TRUE(ds);
    OGRLayer* layer = ds->GetLayerByName("regions");
    ASSERT_NE(layer, nullptr);
    EXPECT_EQ(layer->GetFeatureCount(), static_cast<GIntBig>(regions.size()));
    double total = 0;
    for (auto& feature : *layer) {
        const int id = feature->GetFieldAsInteger("region_id");
        ASSERT_GE(id, 0);
        ASSERT_LT(id, static_cast<int>(regions.size()));
        EXPECT_EQ(feature->GetFieldAsInteger("class_id"), regions[id].classId);
        EXPECT_EQ(std::string(feature->GetFieldAsString("class_name")),
                  options.categories[regions[id].classId].name);
        EXPECT_EQ(feature->GetFieldAsInteger64("pixel_area"), regions[id].pixelArea);
        EXPECT_DOUBLE_EQ(feature->GetFieldAsDouble("area_m2"), 0.25 * regions[id].pixelArea);
        EXPECT_EQ(feature->GetFieldAsInteger("parent_id"), regions[id].parentId);
        const OGRGeometry* g = feature->GetGeometryRef();
        ASSERT_NE(g, nullptr);
        EXPECT_TRUE(g->IsValid());
        total += g->toPolygon()->get_Area();
    }
    EXPECT_NEAR(total, 40.0 * 30.0, 1e-6);  // a coverage of the frame
    // No temporary files are left next to the output.
    int files = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path()))
        files += entry.is_regular_file();
    EXPECT_EQ(files, 1);
}
