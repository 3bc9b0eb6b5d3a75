// A label raster's georeference as vectorize uses it: pixel area from the geotransform in a projected CRS
// (through its linear unit), at the raster's centre for a geographic CRS, and none without a geotransform.
#include <gtest/gtest.h>

#include <cmath>

#include "export/mapexport.h"
#include "geo/rastergeoreference.h"
#include "util/error.h"

using namespace spectramap;

TEST(RasterGeoreference, NoGeotransformMeansNone) {
    GeoReference geo;
    geo.projectionWkt = wktForEpsg(32614);  // a CRS alone places no pixel
    EXPECT_FALSE(rasterGeoreference(geo, 10, 10).has_value());
}

TEST(RasterGeoreference, ProjectedPixelAreaComesFromTheGeotransform) {
    GeoReference geo;
    geo.hasGeoTransform = true;
    geo.geoTransform = {740000, 0.05, 0, 3390000, 0, -0.05};
    geo.projectionWkt = wktForEpsg(32614);
    const auto g = rasterGeoreference(geo, 100, 80);
    ASSERT_TRUE(g);
    EXPECT_EQ(g->crs, RasterCrsKind::Projected);
    EXPECT_NEAR(g->pixelAreaM2, 0.0025, 1e-15);
    EXPECT_DOUBLE_EQ(g->xOf(100, 80), 740005);
    EXPECT_DOUBLE_EQ(g->yOf(100, 80), 3389996);
    EXPECT_EQ(crsLabel(geo.projectionWkt), "EPSG:32614");
    // A CRS in US survey feet: 0.05 ft pixels are 0.01524 m.
    geo.projectionWkt = wktForEpsg(2277);  // NAD83 / Texas Central (ftUS)
    EXPECT_NEAR(rasterGeoreference(geo, 100, 80)->pixelAreaM2, std::pow(0.05 * 1200.0 / 3937.0, 2), 1e-12);
}

TEST(RasterGeoreference, GeographicPixelAreaIsTakenAtTheCentre) {
    GeoReference geo;
    geo.hasGeoTransform = true;
    // 1e-5 degree pixels, the raster centred on 30.63 N (the demo site).
    geo.geoTransform = {-96.48 - 50e-5, 1e-5, 0, 30.63 + 50e-5, 0, -1e-5};
    geo.projectionWkt = wktForEpsg(4326);
    const auto g = rasterGeoreference(geo, 100, 100);
    ASSERT_TRUE(g);
    EXPECT_EQ(g->crs, RasterCrsKind::Geographic);
    // WGS 84 at 30.63 deg (the usual series for a degree): 110 863 m of latitude, 95 870 m of longitude.
    EXPECT_NEAR(g->pixelAreaM2, 110863.0 * 95870.0 * 1e-10, 2e-4);
}

TEST(RasterGeoreference, PixelsWithoutAreaAreAnError) {
    GeoReference geo;
    geo.hasGeoTransform = true;
    geo.geoTransform = {0, 1, 0, 0, 0, 0};
    EXPECT_THROW(rasterGeoreference(geo, 10, 10), Error);
}
