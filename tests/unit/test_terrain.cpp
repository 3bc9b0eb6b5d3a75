// Terrain: DEM reading (GeoTIFFs written here with GDAL, in UTM and in EPSG:4326, with no-data), bilinear
// heights, the ray march against analytic surfaces (a 10 degree plane, a Gaussian hill, a step bank), the
// georeferencer over a terrain, and the whole pipeline on a DEM flat at the demo's take-off elevation.
#include <gtest/gtest.h>

#include <gdal_priv.h>
#include <ogr_geometry.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "demo/demoscene.h"
#include "geo/cameramodel.h"
#include "geo/framegeoreferencer.h"
#include "geo/terrain.h"
#include "geo/terrainray.h"
#include "map/semanticmap.h"
#include "pipeline/flightprocessor.h"
#include "smalldemoflight.h"
#include "source/flight.h"
#include "testdata.h"
#include "util/error.h"

using namespace spectramap;

namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kMm = 1e-3;

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const Error& e) {
        return e.what();
    }
    return "no error";
}

// A single-band Float32 GeoTIFF: value(x, y) at each cell centre, x/y in the CRS (epsg 0: no CRS).
void writeDem(const std::filesystem::path& path, int width, int height, const std::array<double, 6>& gt,
              int epsg, const std::function<double(double, double)>& value,
              std::optional<double> noData = std::nullopt, bool withGeoTransform = true) {
    GDALAllRegister();
    GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
    GDALDataset* ds = driver->Create(path.c_str(), width, height, 1, GDT_Float32, nullptr);
    ASSERT_TRUE(ds);
    if (withGeoTransform) {
        double t[6];
        std::copy(gt.begin(), gt.end(), t);
        ds->SetGeoTransform(t);
    }
    if (epsg) {
        OGRSpatialReference srs;
        srs.importFromEPSG(epsg);
        ds->SetSpatialRef(&srs);
    }
    GDALRasterBand* band = ds->GetRasterBand(1);
    if (noData) band->SetNoDataValue(*noData);
    std::vector<float> row(width);
    for (int r = 0; r < height; ++r) {
        for (int c = 0; c < width; ++c) {
            const double cx = c + 0.5, cy = r + 0.5;
            row[c] =
                static_cast<float>(value(gt[0] + cx * gt[1] + cy * gt[2], gt[3] + cx * gt[4] + cy * gt[5]));
        }
        ASSERT_EQ(band->RasterIO(GF_Write, 0, r, width, 1, row.data(), width, 1, GDT_Float32, 0, 0), CE_None);
    }
    GDALClose(ds);
}

const UtmZone kZone14{14, true};
constexpr double kE0 = 756000, kN0 = 3392000;  // near the demo site (UTM 14N)

// Analytic terrains for the ray march (the DEM's bilinear reading is tested on its own).
class FunctionTerrain final : public Terrain {
  public:
    FunctionTerrain(std::function<std::optional<double>(double, double)> f, double lo, double hi,
                    double stepM)
        : f_(std::move(f)), lo_(lo), hi_(hi), step_(stepM) {}
    std::optional<double> heightMslM(const UtmPoint& p) const override { return f_(p.eastingM, p.northingM); }
    double minHeightMslM() const override { return lo_; }
    double maxHeightMslM() const override { return hi_; }
    double marchStepM() const override { return step_; }
    std::string description() const override { return "test terrain"; }

  private:
    std::function<std::optional<double>(double, double)> f_;
    double lo_, hi_, step_;
};

TerrainRay rayFrom(double altitudeM, double offNadirDeg, double azimuthDeg) {
    TerrainRay ray;
    ray.origin = {0, 0};
    ray.originMslM = altitudeM;
    ray.east = std::sin(offNadirDeg * kDeg) * std::sin(azimuthDeg * kDeg);
    ray.north = std::sin(offNadirDeg * kDeg) * std::cos(azimuthDeg * kDeg);
    ray.up = -std::cos(offNadirDeg * kDeg);
    return ray;
}

// Metres from p to the nearest point of the segment a-b.
double offSegmentM(const UtmPoint& p, const UtmPoint& a, const UtmPoint& b) {
    const double dx = b.eastingM - a.eastingM, dy = b.northingM - a.northingM;
    const double t = std::clamp(
        ((p.eastingM - a.eastingM) * dx + (p.northingM - a.northingM) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    return std::hypot(a.eastingM + t * dx - p.eastingM, a.northingM + t * dy - p.northingM);
}

}  // namespace

TEST(Terrain, UtmDemIsBilinearBetweenCellCentres) {
    test::TempDir dir;
    // A plane is reproduced exactly by bilinear interpolation; 1 m cells.
    const auto plane = [](double x, double y) { return 100 + 0.1 * (x - kE0) + 0.05 * (y - kN0); };
    writeDem(dir / "plane.tif", 40, 30, {kE0, 1, 0, kN0 + 30, 0, -1}, 32614, plane);
    const DemTerrain dem(dir / "plane.tif", kZone14);
    EXPECT_EQ(dem.widthCells(), 40);
    EXPECT_NEAR(dem.cellSizeM(), 1.0, 1e-9);
    EXPECT_NEAR(dem.marchStepM(), 0.5, 1e-9);
    for (const auto& [e, n] : {std::pair{3.3, 4.7}, {20.0, 15.0}, {0.6, 29.4}, {39.4, 0.51}}) {
        const auto h = dem.heightMslM({kE0 + e, kN0 + n});
        ASSERT_TRUE(h) << e << "," << n;
        EXPECT_NEAR(*h, plane(kE0 + e, kN0 + n), 1e-4) << e << "," << n;
    }
    // In the outer half cell the edge value is held; outside the raster there is no height.
    EXPECT_NEAR(*dem.heightMslM({kE0 + 0.2, kN0 + 10.5}), plane(kE0 + 0.5, kN0 + 10.5), 1e-4);
    EXPECT_FALSE(dem.heightMslM({kE0 - 0.01, kN0 + 10}));
    EXPECT_FALSE(dem.heightMslM({kE0 + 10, kN0 + 30.01}));
    EXPECT_NEAR(dem.minHeightMslM(), plane(kE0 + 0.5, kN0 + 0.5), 1e-4);
    EXPECT_NEAR(dem.maxHeightMslM(), plane(kE0 + 39.5, kN0 + 29.5), 1e-4);
}

TEST(Terrain, BilinearByHand) {
    test::TempDir dir;
    // 2 x 2 cells of 10 m: 0 10 / 20 30 (top row first).
    const double values[2][2] = {{0, 10}, {20, 30}};
    writeDem(dir / "hand.tif", 2, 2, {kE0, 10, 0, kN0 + 20, 0, -10}, 32614,
             [&](double x, double y) { return values[int((kN0 + 20 - y) / 10)][int((x - kE0) / 10)]; });
    const DemTerrain dem(dir / "hand.tif", kZone14);
    EXPECT_NEAR(*dem.heightMslM({kE0 + 10, kN0 + 10}), 15, 1e-9);  // between all four centres
    // A quarter of the way from the top-left centre (5, 15) to the right, three quarters down.
    EXPECT_NEAR(*dem.heightMslM({kE0 + 7.5, kN0 + 7.5}), 0.25 * 10 + 0.75 * 20, 1e-9);
}

TEST(Terrain, GeographicDemIsQueriedInTheZone) {
    test::TempDir dir;
    // EPSG:4326 around the demo site, heights linear in longitude and latitude (so bilinear is exact).
    const double lon0 = -96.49, lat0 = 30.62, cellDeg = 1e-4;
    const auto linear = [&](double lon, double lat) { return 80 + 2e4 * (lon - lon0) + 1e4 * (lat - lat0); };
    writeDem(dir / "geo.tif", 200, 200, {lon0, cellDeg, 0, lat0 + 200 * cellDeg, 0, -cellDeg}, 4326, linear);
    const DemTerrain dem(dir / "geo.tif", kZone14);
    EXPECT_NEAR(dem.cellSizeM(), 9.58, 0.1);  // 1e-4 degrees of longitude at 30.6 degrees north
    for (const auto& [lat, lon] : {std::pair{30.625, -96.485}, {30.6301, -96.4777}, {30.6351, -96.4729}}) {
        const UtmPoint p = kZone14.forward(lat, lon);
        const auto h = dem.heightMslM(p);
        ASSERT_TRUE(h);
        // The transform's lattice (terrain.h) keeps the point to well under a millimetre: 0.2 mm of height.
        EXPECT_NEAR(*h, linear(lon, lat), 1e-4) << lat << "," << lon;
    }
}

TEST(Terrain, NoDataCellsHaveNoHeight) {
    test::TempDir dir;
    // -9999 in the cell (5, 5) of 1 m cells.
    writeDem(
        dir / "holes.tif", 10, 10, {kE0, 1, 0, kN0 + 10, 0, -1}, 32614,
        [](double x, double y) { return int(x - kE0) == 5 && int(kN0 + 10 - y) == 5 ? -9999.0 : 50.0; },
        -9999.0);
    const DemTerrain dem(dir / "holes.tif", kZone14);
    EXPECT_FALSE(dem.heightMslM({kE0 + 5.5, kN0 + 4.5}));            // the hole's centre
    EXPECT_FALSE(dem.heightMslM({kE0 + 6.2, kN0 + 4.5}));            // interpolating with it
    EXPECT_NEAR(*dem.heightMslM({kE0 + 7.5, kN0 + 4.5}), 50, 1e-9);  // next centre: its weight is 0
    EXPECT_NEAR(*dem.heightMslM({kE0 + 2, kN0 + 2}), 50, 1e-9);
    EXPECT_DOUBLE_EQ(dem.minHeightMslM(), 50);  // the no-data value is no height

    writeDem(
        dir / "empty.tif", 4, 4, {kE0, 1, 0, kN0 + 4, 0, -1}, 32614, [](double, double) { return -1.0; },
        -1.0);
    EXPECT_NE(messageOf([&] { DemTerrain(dir / "empty.tif", kZone14); }).find("no valid cell"),
              std::string::npos);
}

TEST(Terrain, RotatedGeotransformIsSupported) {
    test::TempDir dir;
    // Columns along a bearing of 30 degrees: the inverse geotransform places the points.
    const double c = std::cos(30 * kDeg), s = std::sin(30 * kDeg);
    const auto plane = [](double x, double y) { return 10 + 0.2 * (x - kE0) - 0.1 * (y - kN0); };
    writeDem(dir / "rot.tif", 50, 50, {kE0, c, s, kN0 + 60, s, -c}, 32614, plane);
    const DemTerrain dem(dir / "rot.tif", kZone14);
    const double col = 20.3, row = 31.7;
    const double x = kE0 + col * c + row * s, y = kN0 + 60 + col * s - row * c;
    EXPECT_NEAR(*dem.heightMslM({x, y}), plane(x, y), 1e-4);
}

TEST(Terrain, BadDemsAreNamedErrors) {
    test::TempDir dir;
    const std::filesystem::path text = dir / "notes.tif";
    std::ofstream(text) << "not a raster\n";
    std::string m = messageOf([&] { DemTerrain(text, kZone14); });
    EXPECT_NE(m.find("notes.tif"), std::string::npos) << m;
    EXPECT_NE(m.find("not a raster"), std::string::npos) << m;
    m = messageOf([&] { DemTerrain(dir / "missing.tif", kZone14); });
    EXPECT_NE(m.find("missing.tif: no such file"), std::string::npos) << m;
    writeDem(dir / "nocrs.tif", 4, 4, {kE0, 1, 0, kN0, 0, -1}, 0, [](double, double) { return 1.0; });
    m = messageOf([&] { DemTerrain(dir / "nocrs.tif", kZone14); });
    EXPECT_NE(m.find("nocrs.tif: the DEM has no CRS"), std::string::npos) << m;
    writeDem(
        dir / "nogt.tif", 4, 4, {}, 32614, [](double, double) { return 1.0; }, std::nullopt, false);
    m = messageOf([&] { DemTerrain(dir / "nogt.tif", kZone14); });
    EXPECT_NE(m.find("nogt.tif: the DEM has no geotransform"), std::string::npos) << m;
}

// A live camera has no frame before the map is started: the DEM's centre picks the zone.
TEST(Terrain, DemCentreZoneIsTheZoneUnderTheRastersCentre) {
    test::TempDir dir;
    const auto flat = [](double, double) { return 90.0; };
    // EPSG:4326 straddling 96 W (the 14/15 border at -96): the centre at -95.99 lies in zone 15.
    writeDem(dir / "geo.tif", 20, 20, {-96.01, 0.001, 0, 30.7, 0, -0.001}, 4326, flat);
    EXPECT_EQ(demCentreZone(dir / "geo.tif").epsg(), 32615);
    // A UTM DEM of zone 33 north, and one of zone 56 south (Sydney, EPSG:32756).
    writeDem(dir / "utm33.tif", 10, 10, {500000, 10, 0, 5000100, 0, -10}, 32633, flat);
    EXPECT_EQ(demCentreZone(dir / "utm33.tif").epsg(), 32633);
    writeDem(dir / "utm56s.tif", 10, 10, {334000, 10, 0, 6252100, 0, -10}, 32756, flat);
    EXPECT_EQ(demCentreZone(dir / "utm56s.tif").epsg(), 32756);
    // The same named errors as reading it.
    std::string m = messageOf([&] { demCentreZone(dir / "missing.tif"); });
    EXPECT_NE(m.find("missing.tif: no such file"), std::string::npos) << m;
    writeDem(dir / "nocrs.tif", 4, 4, {kE0, 1, 0, kN0, 0, -1}, 0, flat);
    m = messageOf([&] { demCentreZone(dir / "nocrs.tif"); });
    EXPECT_NE(m.find("nocrs.tif: the DEM has no CRS"), std::string::npos) << m;
}

TEST(TerrainRay, TiltedPlaneMatchesTheClosedForm) {
    // A plane rising 10 degrees towards the east: h = 100 + tan(10) E. Ray from (0, 0, 140).
    const double g = std::tan(10 * kDeg);
    const FunctionTerrain plane([&](double e, double) { return 100 + g * e; }, 100 - 20 * g, 100 + 20 * g,
                                0.25);
    for (const auto& [offNadir, azimuth] : {std::pair{0.0, 0.0}, {17.5, 90.0}, {17.5, 270.0}, {25.0, 45.0}}) {
        const TerrainRay ray = rayFrom(140, offNadir, azimuth);
        // 140 + up s = 100 + g east s.
        const double s = 40 / (g * ray.east - ray.up);
        const TerrainHit hit = intersectTerrain(plane, ray);
        EXPECT_NEAR(hit.rangeM, s, kMm) << offNadir << " " << azimuth;
        EXPECT_NEAR(hit.point.eastingM, ray.east * s, kMm);
        EXPECT_NEAR(hit.point.northingM, ray.north * s, kMm);
        EXPECT_NEAR(hit.heightMslM, 100 + g * hit.point.eastingM, kMm);
    }
}

TEST(TerrainRay, GaussianHillMatchesABruteForceMarch) {
    // A 6 m hill of 8 m sigma centred 10 m east of the nadir.
    const auto hill = [](double e, double n) {
        return 90 + 6 * std::exp(-((e - 10) * (e - 10) + n * n) / (2 * 64));
    };
    const FunctionTerrain terrain([&](double e, double n) { return hill(e, n); }, 90, 96, 0.25);
    for (double offNadir : {5.0, 12.0, 17.5, 30.0}) {
        const TerrainRay ray = rayFrom(130, offNadir, 80);
        // Brute force: 0.05 mm steps from the top of the hill down.
        double s = (130 - 96) / -ray.up, expected = -1;
        for (; s < 200; s += 5e-5)
            if (130 + ray.up * s <= hill(ray.east * s, ray.north * s)) {
                expected = s;
                break;
            }
        ASSERT_GT(expected, 0);
        const TerrainHit hit = intersectTerrain(terrain, ray);
        EXPECT_NEAR(hit.rangeM, expected, kMm) << offNadir;
    }
}

TEST(TerrainRay, StepBankIsMetAtItsWall) {
    // Ground at 90 m west of E = 10, a 3 m bank (93 m) from there on.
    const FunctionTerrain bank([](double e, double) { return e < 10 ? 90.0 : 93.0; }, 90, 93, 0.25);
    // A ray east that reaches E = 10 at 91.5 m: it meets the wall, not the top or the ground below.
    TerrainRay ray;
    ray.originMslM = 130;
    const double tanT = 10 / 38.5, norm = std::hypot(1.0, tanT);
    ray.east = tanT / norm;
    ray.up = -1 / norm;
    TerrainHit hit = intersectTerrain(bank, ray);
    EXPECT_NEAR(hit.point.eastingM, 10, kMm);
    EXPECT_NEAR(hit.heightMslM, 91.5, 0.01);
    // Steeper, before the wall: the lower ground; shallower: the top.
    ray = rayFrom(130, 10, 90);
    EXPECT_NEAR(intersectTerrain(bank, ray).point.eastingM, 40 * std::tan(10 * kDeg), kMm);
    ray = rayFrom(130, 30, 90);
    EXPECT_NEAR(intersectTerrain(bank, ray).point.eastingM, 37 * std::tan(30 * kDeg), kMm);
}

TEST(TerrainRay, RefusesWhatItCannotMeet) {
    const FunctionTerrain flat(
        [](double e, double n) -> std::optional<double> {
            if (std::hypot(e - 5, n) < 1) return std::nullopt;              // a no-data hole 5 m east
            if (std::abs(e) > 50 || std::abs(n) > 50) return std::nullopt;  // the DEM's edge
            return 90.0;
        },
        90, 90, 0.25);
    std::string m = messageOf([&] { intersectTerrain(flat, rayFrom(80, 0, 0)); });
    EXPECT_NE(m.find("the camera is below the terrain at E 0, N 0 (camera at 80 m, terrain at 90 m"),
              std::string::npos)
        << m;
    m = messageOf([&] { intersectTerrain(flat, rayFrom(130, 80, 0)); });  // 227 m north: off the DEM
    EXPECT_NE(m.find("does not meet the terrain inside the DEM"), std::string::npos) << m;
    m = messageOf([&] { intersectTerrain(flat, rayFrom(130, std::atan(5.0 / 40) / kDeg, 90)); });
    EXPECT_NE(m.find("at E 5, N 0, where the DEM has no height (outside it or a no-data hole)"),
              std::string::npos)
        << m;
    m = messageOf([&] { intersectTerrain(flat, rayFrom(130, -90, 0)); });  // level: never comes down
    EXPECT_NE(m.find("does not meet the terrain"), std::string::npos) << m;
    // Beside the hole the ground is met.
    EXPECT_NEAR(intersectTerrain(flat, rayFrom(130, 0, 0)).rangeM, 40, kMm);
}

TEST(TerrainGeoref, FlatTerrainGivesTheFlatGround) {
    const CameraModel camera = CameraModel::fromFov(200, 160, 35);
    CameraPose pose{30.63, -96.48, 40, 23, 4, -3, 130};
    const FrameGeoreferencer flat(camera, pose, kZone14);
    pose.heightAglM = 0;  // not read over a terrain
    const FrameGeoreferencer onTerrain(camera, pose, kZone14, HeadingReference::TrueNorth,
                                       std::make_shared<FlatTerrain>(90));
    for (double y : {0.0, 33.3, 80.0, 160.0})
        for (double x : {0.0, 57.5, 200.0}) {
            EXPECT_NEAR(onTerrain.toMap(x, y).eastingM, flat.toMap(x, y).eastingM, 1e-6);
            EXPECT_NEAR(onTerrain.toMap(x, y).northingM, flat.toMap(x, y).northingM, 1e-6);
        }
    EXPECT_NEAR(onTerrain.heightAglM(), 40, 1e-9);
    EXPECT_NEAR(onTerrain.gsdM(), flat.gsdM(), 1e-9);
    // Without its altitude a camera cannot be put over a terrain.
    pose.altitudeMslM.reset();
    EXPECT_NE(messageOf([&] {
                  FrameGeoreferencer(camera, pose, kZone14, HeadingReference::TrueNorth,
                                     std::make_shared<FlatTerrain>(90));
              }).find("altitude above sea level"),
              std::string::npos);
}

TEST(TerrainGeoref, NadirCameraOverABankAndATiltedPlane) {
    test::TempDir dir;
    const CameraModel camera = CameraModel::fromFov(200, 200, 35);
    const CameraPose pose{30.63, -96.48, 40, 0, 0, 0, 130};  // 40 m over the 90 m take-off ground
    const UtmPoint nadir = kZone14.forward(30.63, -96.48);
    const std::array<double, 6> gt{std::floor(nadir.eastingM) - 40,  0.5, 0,
                                   std::floor(nadir.northingM) + 40, 0,   -0.5};
    // The whole footprint on a bank 3 m above the take-off ground: 37 m below the camera, not 40.
    writeDem(dir / "bank.tif", 160, 160, gt, 32614, [](double, double) { return 93.0; });
    const FrameGeoreferencer flat(camera, pose, kZone14, HeadingReference::GridNorth);
    const FrameGeoreferencer bank(camera, pose, kZone14, HeadingReference::GridNorth,
                                  std::make_shared<DemTerrain>(dir / "bank.tif", kZone14));
    EXPECT_NEAR(bank.heightAglM(), 37, 1e-4);
    const auto side = [](const FrameGeoreferencer& g) {
        const auto c = g.footprint();
        return std::hypot(c[1].eastingM - c[0].eastingM, c[1].northingM - c[0].northingM);
    };
    EXPECT_NEAR(side(flat), 2 * 40 * std::tan(17.5 * kDeg), 1e-6);
    EXPECT_NEAR(side(bank), 2 * 37 * std::tan(17.5 * kDeg), kMm);
    EXPECT_NEAR(side(bank) / side(flat), 0.925, 1e-4);  // the footprint shrinks by 7.5 % (14 % in area)
    EXPECT_NEAR(bank.gsdM(), flat.gsdM() * 37 / 40, 1e-6);

    // A plane tilted 10 degrees up to the east through the take-off ground under the camera: each corner
    // where the ray meets it, against the closed form from the flat ray at 1 m.
    const double g = std::tan(10 * kDeg);
    writeDem(dir / "tilted.tif", 160, 160, gt, 32614,
             [&](double x, double) { return 90 + g * (x - nadir.eastingM); });
    const FrameGeoreferencer tilted(camera, pose, kZone14, HeadingReference::GridNorth,
                                    std::make_shared<DemTerrain>(dir / "tilted.tif", kZone14));
    CameraPose unit = pose;
    unit.heightAglM = 1;
    const FrameGeoreferencer perMetre(camera, unit, kZone14, HeadingReference::GridNorth);
    for (double y : {0.0, 100.0, 200.0})
        for (double x : {0.0, 50.0, 100.0, 200.0}) {
            const UtmPoint d = perMetre.toMap(x, y);
            const double de = d.eastingM - nadir.eastingM, dn = d.northingM - nadir.northingM;
            const double t = 40 / (1 + g * de);  // 130 - t = 90 + g t de
            const UtmPoint got = tilted.toMap(x, y);
            EXPECT_NEAR(got.eastingM, nadir.eastingM + t * de, kMm) << x << "," << y;
            EXPECT_NEAR(got.northingM, nadir.northingM + t * dn, kMm) << x << "," << y;
        }
    // The right edge is higher ground: nearer the camera, so the footprint is narrower there.
    const auto c = tilted.footprint();
    EXPECT_LT(c[1].northingM - c[2].northingM, c[0].northingM - c[3].northingM);
    // A DEM that does not reach the image corner: the error names the image point.
    writeDem(dir / "small.tif", 40, 40,
             {std::floor(nadir.eastingM) - 10, 0.5, 0, std::floor(nadir.northingM) + 10, 0, -0.5}, 32614,
             [](double, double) { return 90.0; });
    const FrameGeoreferencer small(camera, pose, kZone14, HeadingReference::GridNorth,
                                   std::make_shared<DemTerrain>(dir / "small.tif", kZone14));
    const std::string m = messageOf([&] { small.footprint(); });
    EXPECT_NE(m.find("image point 0.000000, 0.000000: the ray does not meet the terrain inside the DEM"),
              std::string::npos)
        << m;
}

// The outline marches each ray once: a corner ends one edge and starts the next, and is marched for one of
// them. Its terrain queries are those of the corners and the edges' densified points, each mapped once.
TEST(TerrainGeoref, TheGroundOutlineMarchesEachRayOnce) {
    const CameraModel camera = CameraModel::fromFov(40, 24, 35);
    const CameraPose pose{30.63, -96.48, 40, 10, 2, -1, 130};
    const UtmPoint nadir = kZone14.forward(30.63, -96.48);
    long long queries = 0;
    const auto hill = std::make_shared<FunctionTerrain>(
        [&](double e, double n) {
            ++queries;
            return 90 +
                   4 * std::exp(-(std::pow(e - nadir.eastingM, 2) + std::pow(n - nadir.northingM, 2)) / 50);
        },
        90, 94, 0.25);
    const FrameGeoreferencer georef(camera, pose, kZone14, HeadingReference::GridNorth, hill);
    queries = 0;
    const std::vector<UtmPoint> outline = georef.groundOutline();
    const long long outlineQueries = queries;
    ASSERT_GT(outline.size(), 4u) << "densified";

    queries = 0;
    const double w = camera.widthPx, h = camera.heightPx;
    const double corners[4][2] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
    for (int c = 0; c < 4; ++c) {
        const double* a = corners[c];
        const double* b = corners[(c + 1) % 4];
        georef.toMap(a[0], a[1]);
        const int pieces =
            static_cast<int>(std::ceil(std::hypot(b[0] - a[0], b[1] - a[1]) / kTerrainVertexSpacingPx));
        for (int k = 1; k < pieces; ++k) {
            const double f = double(k) / pieces;
            georef.toMap(a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]));
        }
    }
    EXPECT_EQ(outlineQueries, queries);
}

TEST(TerrainGeoref, EdgesAreDensifiedWhereTheGroundBends) {
    const CameraModel camera = CameraModel::fromFov(200, 200, 35);
    const CameraPose pose{30.63, -96.48, 40, 0, 0, 0, 130};
    const UtmPoint nadir = kZone14.forward(30.63, -96.48);
    std::vector<UtmPoint> path;
    // Flat ground, and a tilted plane (a pinhole maps lines of any plane to lines): the start alone.
    const FrameGeoreferencer flat(camera, pose, kZone14, HeadingReference::GridNorth,
                                  std::make_shared<FlatTerrain>(90));
    flat.appendGroundPath(path, 10, 20, 190, 150);
    EXPECT_EQ(path.size(), 1u);
    const double g = std::tan(10 * kDeg);
    const auto tiltedPlane = std::make_shared<FunctionTerrain>(
        [&](double e, double) { return 90 + g * (e - nadir.eastingM); }, 80, 100, 0.25);
    const FrameGeoreferencer tilted(camera, pose, kZone14, HeadingReference::GridNorth, tiltedPlane);
    path.clear();
    tilted.appendGroundPath(path, 10, 20, 190, 150);
    EXPECT_EQ(path.size(), 1u);
    // A hill: vertices kept, and every 8 px point of the edge within 0.1 mm of the path kept. (An edge
    // through the image centre would stay straight: its rays lie in one vertical plane.)
    const auto hill = std::make_shared<FunctionTerrain>(
        [&](double e, double n) {
            return 90 +
                   4 * std::exp(-(std::pow(e - nadir.eastingM, 2) + std::pow(n - nadir.northingM, 2)) / 50);
        },
        90, 94, 0.25);
    const FrameGeoreferencer hilly(camera, pose, kZone14, HeadingReference::GridNorth, hill);
    path.clear();
    hilly.appendGroundPath(path, 0, 60, 200, 60);
    EXPECT_GT(path.size(), 4u);
    EXPECT_LE(path.size(), 25u);  // 200 px / 8 px
    path.push_back(hilly.toMap(200, 60));
    for (int k = 0; k <= 25; ++k) {
        const UtmPoint p = hilly.toMap(8.0 * k, 60);
        double nearest = 1e9;
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
            nearest = std::min(nearest, offSegmentM(p, path[i], path[i + 1]));
        EXPECT_LT(nearest, 1.1 * kTerrainCollinearM) << k;
    }
}

// The frame's footprint is its image border on the ground: the 4 corners (exactly) where a line maps to a
// line, the ray intersections along the edges over a hill.
TEST(TerrainGeoref, GroundOutlineIsTheCornersOnFlatGroundAndFollowsTheRaysOverAHill) {
    const CameraModel camera = CameraModel::fromFov(200, 160, 35);
    const CameraPose pose{30.63, -96.48, 40, 23, 4, -3, 130};
    const UtmPoint nadir = kZone14.forward(30.63, -96.48);
    const FrameGeoreferencer flat(camera, pose, kZone14);
    const std::vector<UtmPoint> flatOutline = flat.groundOutline();
    const auto corners = flat.footprint();
    ASSERT_EQ(flatOutline.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(flatOutline[k].eastingM, corners[k].eastingM) << k;
        EXPECT_EQ(flatOutline[k].northingM, corners[k].northingM) << k;
    }
    const FrameGeoreferencer level(camera, pose, kZone14, HeadingReference::TrueNorth,
                                   std::make_shared<FlatTerrain>(90));
    const std::vector<UtmPoint> levelOutline = level.groundOutline();
    ASSERT_EQ(levelOutline.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_NEAR(levelOutline[k].eastingM, corners[k].eastingM, 1e-6) << k;
        EXPECT_NEAR(levelOutline[k].northingM, corners[k].northingM, 1e-6) << k;
    }

    // A hill beside the nadir, under the frame's right half: the outline is the rays' path along the whole
    // border (within 1 mm of each pixel's ray between its vertices), through the four corners, and bends
    // inward where the ground rises nearer the camera (no longer convex).
    const auto hill = std::make_shared<FunctionTerrain>(
        [&](double e, double n) {
            return 90 +
                   4 * std::exp(-(std::pow(e - nadir.eastingM - 10, 2) + std::pow(n - nadir.northingM, 2)) /
                                60);
        },
        90, 94, 0.25);
    const FrameGeoreferencer hilly(camera, pose, kZone14, HeadingReference::TrueNorth, hill);
    const std::vector<UtmPoint> outline = hilly.groundOutline();
    EXPECT_GT(outline.size(), 8u);
    EXPECT_LE(outline.size(), 4u + 2 * (200 + 160) / 8);
    const auto hillCorners = hilly.footprint();
    std::size_t next = 0;  // the corners in order
    for (const UtmPoint& p : outline)
        if (next < 4 && p.eastingM == hillCorners[next].eastingM &&
            p.northingM == hillCorners[next].northingM)
            ++next;
    EXPECT_EQ(next, 4u);
    EXPECT_FALSE(isConvex(outline));
    OGRPolygon ring;
    auto* r = new OGRLinearRing();
    for (const UtmPoint& p : outline) r->addPoint(p.eastingM, p.northingM);
    r->addPoint(outline.front().eastingM, outline.front().northingM);
    ring.addRingDirectly(r);
    EXPECT_TRUE(ring.IsValid());
    const auto offOutline = [&](const UtmPoint& p) {
        double nearest = 1e9;
        for (std::size_t i = 0; i < outline.size(); ++i)
            nearest = std::min(nearest, offSegmentM(p, outline[i], outline[(i + 1) % outline.size()]));
        return nearest;
    };
    // At the densified points (every 8 px) the ray's own point, to 0.1 mm; every pixel between, the chord
    // off the curve by a small fraction of the GSD (the polygons' edges take the same chords).
    double atVerticesM = 0, betweenM = 0;
    for (int x = 0; x <= 200; ++x) {
        const double offM = std::max(offOutline(hilly.toMap(x, 0)), offOutline(hilly.toMap(x, 160)));
        (x % 8 == 0 ? atVerticesM : betweenM) = std::max(x % 8 == 0 ? atVerticesM : betweenM, offM);
    }
    for (int y = 0; y <= 160; ++y) {
        const double offM = std::max(offOutline(hilly.toMap(0, y)), offOutline(hilly.toMap(200, y)));
        (y % 8 == 0 ? atVerticesM : betweenM) = std::max(y % 8 == 0 ? atVerticesM : betweenM, offM);
    }
    EXPECT_LT(atVerticesM, kMm);
    EXPECT_LT(betweenM, 0.05 * hilly.gsdM());
    // The corners alone would miss the bend by centimetres.
    double bendM = 0;
    for (int y = 0; y <= 160; ++y) {
        const UtmPoint p = hilly.toMap(200, y), &a = hillCorners[1], &b = hillCorners[2];
        const double dx = b.eastingM - a.eastingM, dy = b.northingM - a.northingM;
        bendM = std::max(bendM, std::abs(dx * (p.northingM - a.northingM) - dy * (p.eastingM - a.eastingM)) /
                                    std::hypot(dx, dy));
    }
    EXPECT_GT(bendM, 0.05);
}

namespace {

class TerrainProcess : public test::SmallDemoFlightSuite {};

// Metres of symmetric difference between the two maps' class areas, per class.
double symmetricDifferenceM2(const SemanticMap& a, const SemanticMap& b, int classId) {
    OGRMultiPolygon ua, ub;
    for (const auto& [id, f] : a.features())
        if (f.classId == classId) ua.addGeometry(&f.geometry);
    for (const auto& [id, f] : b.features())
        if (f.classId == classId) ub.addGeometry(&f.geometry);
    std::unique_ptr<OGRGeometry> d(ua.SymDifference(&ub));
    return d ? OGR_G_Area(OGRGeometry::ToHandle(d.get())) : 1e9;
}

}  // namespace

TEST_F(TerrainProcess, FlatDemAtTheTakeOffElevationMakesTheSameMap) {
    PipelineOptions options;
    options.segment.minAreaM2 = 0.1;
    const auto time = [&](const Flight& flight, double& ms) {
        const auto start = std::chrono::steady_clock::now();
        ProcessResult r = processFlight(flight, demo_->library, *registry_, options);
        ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        return r;
    };
    double flatMs = 0, demMs = 0;
    const ProcessResult flat = time(demo_->flight, flatMs);
    ASSERT_EQ(flat.failedFrames(), 0);
    // A DEM 1 m a cell at the demo's take-off ground (90 m) around every footprint, in the map's zone.
    double e0 = 1e12, e1 = -1e12, n0 = 1e12, n1 = -1e12;
    for (const MapFootprint& f : flat.map.footprints())
        for (const UtmPoint& p : f.outline) {
            e0 = std::min(e0, p.eastingM), e1 = std::max(e1, p.eastingM);
            n0 = std::min(n0, p.northingM), n1 = std::max(n1, p.northingM);
        }
    const int w = int(e1 - e0) + 20, h = int(n1 - n0) + 20;
    Flight onDem = demo_->flight;
    ASSERT_FALSE(onDem.file.empty());
    writeDem(onDem.file.parent_path() / "flat_dem.tif", w, h,
             {std::floor(e0) - 10, 1, 0, std::floor(n1) + 11, 0, -1}, 32614,
             [](double, double) { return DemoScene::kGroundElevationM; });
    onDem.dem = "flat_dem.tif";  // relative: to the flight file's folder
    const ProcessResult dem = time(onDem, demMs);
    ASSERT_EQ(dem.failedFrames(), 0);
    ASSERT_EQ(dem.map.footprints().size(), flat.map.footprints().size());
    for (std::size_t i = 0; i < flat.map.footprints().size(); ++i) {
        const MapFootprint &a = flat.map.footprints()[i], &b = dem.map.footprints()[i];
        EXPECT_NEAR(a.gsdM, b.gsdM, 1e-9);
        ASSERT_EQ(a.outline.size(), 4u);
        ASSERT_EQ(b.outline.size(), 4u);  // flat ground keeps the corners alone over a DEM too
        for (std::size_t k = 0; k < 4; ++k) {
            EXPECT_NEAR(a.outline[k].eastingM, b.outline[k].eastingM, kMm);
            EXPECT_NEAR(a.outline[k].northingM, b.outline[k].northingM, kMm);
        }
    }
    for (const FrameOutcome& f : dem.frames) EXPECT_NEAR(f.heightAglM, 40, 1e-4) << f.frameId;
    EXPECT_EQ(dem.map.features().size(), flat.map.features().size());
    const auto flatAreas = flat.map.classAreasM2(), demAreas = dem.map.classAreasM2();
    ASSERT_EQ(flatAreas.size(), demAreas.size());
    // The map snaps vertices to a 1 mm grid, so a vertex 1e-10 m away may land on the next node: the bound
    // is a millimetre along every boundary.
    for (const auto& [classId, areaM2] : flatAreas) {
        double perimeterM = 0;
        for (const auto& [id, f] : flat.map.features())
            if (f.classId == classId) {
                std::unique_ptr<OGRGeometry> boundary(f.geometry.Boundary());
                perimeterM += OGR_G_Length(OGRGeometry::ToHandle(boundary.get()));
            }
        EXPECT_NEAR(demAreas.at(classId), areaM2, kMm * perimeterM) << classId;
        EXPECT_LT(symmetricDifferenceM2(flat.map, dem.map, classId), kMm * perimeterM) << classId;
    }
    std::printf(
        "demo flight (6 frames of 48 x 48 px): %.1f ms flat, %.1f ms on the DEM; georeferencing "
        "%.2f ms flat, %.2f ms on the DEM\n",
        flatMs, demMs, flat.times.georeferencingMs, dem.times.georeferencingMs);

    // A DEM beside the flight: the first frame is named, with where its camera is.
    writeDem(onDem.file.parent_path() / "far_dem.tif", 10, 10, {e0 - 1000, 1, 0, n0, 0, -1}, 32614,
             [](double, double) { return 90.0; });
    onDem.dem = "far_dem.tif";
    const std::string m = messageOf([&] { processFlight(onDem, demo_->library, *registry_, options); });
    EXPECT_NE(m.find("frame 0 ("), std::string::npos) << m;
    EXPECT_NE(m.find("has no height under the camera"), std::string::npos) << m;

    // Over a DEM a frame without its altitude above sea level cannot be placed: named, not put on flat
    // ground.
    onDem.dem = "flat_dem.tif";
    onDem.frames[1].pose.altitudeM = std::numeric_limits<double>::quiet_NaN();
    const std::string noAltitude =
        messageOf([&] { processFlight(onDem, demo_->library, *registry_, options); });
    EXPECT_NE(noAltitude.find("frame 1 ("), std::string::npos) << noAltitude;
    EXPECT_NE(noAltitude.find("the frame has no altitudeM (above sea level), which the DEM needs"),
              std::string::npos)
        << noAltitude;
}

TEST(TerrainFlight, DemIsWrittenOnlyWhenSetAndResolvedAgainstTheFlight) {
    Flight flight;
    flight.camera = {"cam", 10, 10, 4, 35, {}, {}};
    EXPECT_EQ(flightToJson(flight).find("\"dem\""), std::string::npos);
    EXPECT_EQ(flightSchemaVersionNeeded(flight), 1);
    flight.dem = "terrain/dem.tif";
    const std::string json = flightToJson(flight);
    EXPECT_NE(json.find("\"dem\": \"terrain/dem.tif\""), std::string::npos) << json;
    EXPECT_EQ(flightSchemaVersionNeeded(flight), 2);
    const Flight read = flightFromJson(json, "/data/site/flight.json");
    EXPECT_EQ(read.dem, "terrain/dem.tif");
    EXPECT_EQ(read.resolve(read.dem), "/data/site/terrain/dem.tif");
    flight.dem = "/vsicurl/http://example.com/dem.tif";
    EXPECT_NE(messageOf([&] { validateFlight(flight, "x.json", false); }).find("\"dem\" must be a path"),
              std::string::npos);
}
