// The synthetic demo: material models, scene layout, flight plan, generated files and picked library.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <thread>

#include "cube/labelraster.h"
#include "demo/demoflight.h"
#include "demo/demoscene.h"
#include "demo/materialmodels.h"
#include "demoflightfixture.h"
#include "source/flight.h"
#include "spectral/libraryjson.h"
#include "testdata.h"
#include "util/error.h"

namespace fs = std::filesystem;
using namespace spectramap;

namespace {

std::string readBytes(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Every regular file under a folder, relative path -> bytes (headers included: nothing may name the folder).
std::map<std::string, std::string> folderContents(const fs::path& root) {
    std::map<std::string, std::string> files;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        if (!entry.is_regular_file()) continue;
        files[fs::relative(entry.path(), root).generic_string()] = readBytes(entry.path());
    }
    return files;
}

int nearestBand(const std::vector<double>& centresNm, double nm) {
    int best = 0;
    for (int b = 0; b < static_cast<int>(centresNm.size()); ++b)
        if (std::abs(centresNm[b] - nm) < std::abs(centresNm[best] - nm)) best = b;
    return best;
}

// Mean of a spectrum over bands within +-10 nm of nm (cuts the sensor noise).
double bandMean(const std::vector<double>& centresNm, const std::vector<double>& values, double nm) {
    double sum = 0;
    int n = 0;
    for (std::size_t b = 0; b < centresNm.size(); ++b)
        if (std::abs(centresNm[b] - nm) <= 10) sum += values[b], ++n;
    return sum / n;
}

// The axis-aligned footprint of a heading 0/180 frame, in local metres, computed from the flight file's pose.
struct Box {
    double west, east, south, north;
};
Box footprintFromPose(const FramePose& pose, const FlightCamera& camera) {
    const LocalPointM c = DemoScene::fromGeographic(pose.latitudeDeg, pose.longitudeDeg);
    const double across = footprintSideM(pose.heightAglM, pose.fovDeg);
    const double along = across * camera.heightPx / camera.widthPx;
    return {c.eastM - across / 2, c.eastM + across / 2, c.northM - along / 2, c.northM + along / 2};
}
double overlapFraction(const Box& a, const Box& b) {
    const double w = std::max(0.0, std::min(a.east, b.east) - std::max(a.west, b.west));
    const double h = std::max(0.0, std::min(a.north, b.north) - std::max(a.south, b.south));
    return w * h / ((a.east - a.west) * (a.north - a.south));
}

DemoFlightOptions defaultDemoOptions() {
    return {};
}
// One generated default flight shared by the tests that only read it (generation is the slow part).
class DemoFlightFiles : public test::GeneratedDemoFlight<defaultDemoOptions> {};

}  // namespace

// ---- material models
// ------------------------------------------------------------------------------------------

TEST(MaterialModels, IdsNamesAndLabels) {
    const auto& materials = demoMaterials();
    ASSERT_EQ(materials.size(), 7u);
    std::set<std::string> names, colours;
    for (std::size_t i = 0; i < materials.size(); ++i) {
        EXPECT_EQ(materials[i].classId, static_cast<int>(i) + 1);
        EXPECT_EQ(&demoMaterial(materials[i].classId), &materials[i]);
        names.insert(materials[i].name);
        colours.insert(toHex(materials[i].colour));
    }
    EXPECT_EQ(names.size(), 7u);
    EXPECT_EQ(colours.size(), 7u);
    EXPECT_EQ(demoMaterial(kDemoCrop).instanceLabel, "landscape/vegetation/crop");
    EXPECT_EQ(demoMaterial(kDemoGrass).instanceLabel, "landscape/vegetation/grass");
    EXPECT_EQ(demoMaterial(kDemoSoil).instanceLabel, "landscape/ground/soil");
    EXPECT_EQ(demoMaterial(kDemoConcrete).instanceLabel, "landscape/built/concrete");
    EXPECT_EQ(demoMaterial(kDemoWater).instanceLabel, "landscape/water/pond");
    EXPECT_EQ(demoMaterial(kDemoWoodPile).instanceLabel, "objects/wood_pile");
    EXPECT_EQ(demoMaterial(kDemoTarp).instanceLabel, "objects/tarp");
    EXPECT_THROW(demoMaterial(0), Error);
    EXPECT_THROW(demoMaterial(8), Error);
}

TEST(MaterialModels, ReflectanceIsPhysical) {
    for (const auto& m : demoMaterials())
        for (double variant : {0.0, 0.5, 1.0})
            for (double nm = 340; nm <= 1010; nm += 1) {
                const double r = m.reflectance(nm, variant);
                EXPECT_GT(r, 0.0) << m.name << " " << nm;
                EXPECT_LT(r, 0.7) << m.name << " " << nm;
            }
}

TEST(MaterialModels, SpectralShapesAreSane) {
    auto r = [](int id, double nm) { return demoMaterial(id).reflectance(nm, 0.5); };
    // Vegetation: red well, green peak, red edge to a NIR plateau.
    EXPECT_GT(r(kDemoCrop, 800) / r(kDemoCrop, 670), 6.0);
    EXPECT_GT(r(kDemoCrop, 550), r(kDemoCrop, 450));
    EXPECT_GT(r(kDemoCrop, 550), r(kDemoCrop, 670));
    EXPECT_NEAR(r(kDemoCrop, 850), 0.45, 0.05);
    EXPECT_LT(r(kDemoCrop, 970), r(kDemoCrop, 930));  // water band
    EXPECT_GT(r(kDemoGrass, 800) / r(kDemoGrass, 670), 3.0);
    EXPECT_LT(r(kDemoGrass, 850), r(kDemoCrop, 850) - 0.05);  // lower NIR
    EXPECT_GT(r(kDemoGrass, 620), r(kDemoCrop, 620));         // more yellow
    // Soil line with an iron dip near 900 nm.
    EXPECT_NEAR(demoMaterial(kDemoSoil).reflectance(350, 0), 0.08, 0.01);
    EXPECT_NEAR(demoMaterial(kDemoSoil).reflectance(1000, 0), 0.30, 0.02);
    EXPECT_LT(r(kDemoSoil, 900), (r(kDemoSoil, 780) + r(kDemoSoil, 1000)) / 2);
    // Concrete flat and bright, water dark and darker than concrete in the NIR.
    EXPECT_NEAR(r(kDemoConcrete, 450), r(kDemoConcrete, 900), 0.05);
    EXPECT_GT(r(kDemoConcrete, 600), 0.25);
    EXPECT_NEAR(r(kDemoWater, 450), 0.06, 0.01);
    EXPECT_LT(r(kDemoWater, 760), 0.015);
    EXPECT_LT(r(kDemoWater, 850) * 10, r(kDemoConcrete, 850));
    // Wood: brown, rising, no red edge (its 690->740 rise is far gentler than the crop's).
    EXPECT_GT(r(kDemoWoodPile, 650), r(kDemoWoodPile, 550));
    EXPECT_GT(r(kDemoWoodPile, 550), r(kDemoWoodPile, 450));
    EXPECT_GT(r(kDemoWoodPile, 950), r(kDemoWoodPile, 650));
    EXPECT_LT(r(kDemoWoodPile, 740) - r(kDemoWoodPile, 690), (r(kDemoCrop, 740) - r(kDemoCrop, 690)) / 4);
    // Blue tarp: high 450-490, low 600-650, rising in the NIR.
    EXPECT_GT(r(kDemoTarp, 470), 0.3);
    EXPECT_LT(r(kDemoTarp, 625), 0.1);
    EXPECT_GT(r(kDemoTarp, 900), 0.35);
}

TEST(MaterialModels, BandReflectanceAveragesTheResponse) {
    const auto& crop = demoMaterial(kDemoCrop);
    // On a smooth stretch the band value is the point value; across the red edge a wide band smooths it.
    EXPECT_NEAR(crop.bandReflectance(850, 6), crop.reflectance(850), 1e-3);
    EXPECT_NE(crop.bandReflectance(715, 60), crop.reflectance(715));
    EXPECT_EQ(crop.bandReflectance(600, 0), crop.reflectance(600));
}

// ---- scene
// ----------------------------------------------------------------------------------------------------

TEST(DemoScene, OriginIsRellisInUtm14N) {
    const DemoUtmOrigin& o = DemoScene::origin();
    EXPECT_EQ(o.zone, 14);
    EXPECT_TRUE(o.northernHemisphere);
    EXPECT_EQ(o.epsg, 32614);
    EXPECT_NEAR(o.latitudeDeg, 30.63, 1e-4);
    EXPECT_NEAR(o.longitudeDeg, -96.48, 1e-4);
    EXPECT_EQ(o.eastingM, std::round(o.eastingM));
    for (const auto& [e, n] : {std::pair{0.0, 0.0}, {-21.5, 30.25}, {1234.5, -987.25}}) {
        const GeoPointDeg g = DemoScene::toGeographic(e, n);
        const LocalPointM back = DemoScene::fromGeographic(g.latitudeDeg, g.longitudeDeg);
        EXPECT_NEAR(back.eastM, e, 1e-6);
        EXPECT_NEAR(back.northM, n, 1e-6);
    }
    // 100 m north is ~0.0009 deg of latitude.
    EXPECT_NEAR(DemoScene::toGeographic(0, 100).latitudeDeg - o.latitudeDeg, 100 / 110850.0, 2e-6);
}

TEST(DemoScene, LayoutPlacesEveryMaterial) {
    const DemoScene scene;
    EXPECT_EQ(scene.material(0, 25), kDemoGrass);
    EXPECT_EQ(scene.material(-12, 14), kDemoSoil);
    EXPECT_EQ(scene.material(-20, 6), kDemoConcrete);  // the road crosses the scene
    EXPECT_EQ(scene.material(8, 12), kDemoConcrete);   // the pad
    EXPECT_EQ(scene.material(11, -15), kDemoWater);
    EXPECT_EQ(scene.material(15, 23), kDemoWoodPile);
    EXPECT_EQ(scene.material(5, -3), kDemoTarp);
    // Crop rows: 0.8 m of crop every 1.6 m, soil between.
    EXPECT_EQ(scene.material(-19.2, -10), kDemoCrop);
    EXPECT_EQ(scene.material(-19.2 + 1.6, -10), kDemoCrop);
    EXPECT_EQ(scene.material(-19.2 + 0.8, -10), kDemoSoil);
    int changes = 0;
    for (double e = -20; e < -4.1; e += 0.05)
        changes += scene.material(e, -10) != scene.material(e + 0.05, -10) ? 1 : 0;
    EXPECT_EQ(changes, 2 * 10);  // 10 rows, each with two edges
}

TEST(DemoScene, TextureIsSmoothAndSeeded) {
    const DemoScene a(1), b(1), c(2);
    double maxStep = 0, minShade = 1, maxShade = -1;
    for (double e = -20; e < 20; e += 0.1) {
        const GroundTexture t = a.texture(e, 3.0), u = a.texture(e + 0.1, 3.0);
        maxStep = std::max(maxStep, std::abs(t.shade - u.shade));
        minShade = std::min(minShade, t.shade), maxShade = std::max(maxShade, t.shade);
        EXPECT_EQ(t.shade, b.texture(e, 3.0).shade);
        EXPECT_GE(t.variant, 0.0);
        EXPECT_LE(t.variant, 1.0);
    }
    EXPECT_LT(maxStep, 0.25);             // smooth at the pixel scale
    EXPECT_GT(maxShade - minShade, 0.3);  // but not flat
    EXPECT_NE(a.texture(3.3, 4.4).shade, c.texture(3.3, 4.4).shade);
    EXPECT_NEAR(DemoScene::brightness(kDemoGrass, 1.0), 1.12, 1e-12);
    EXPECT_LT(DemoScene::brightness(kDemoWater, 1.0), DemoScene::brightness(kDemoGrass, 1.0));
}

// ---- plan
// -----------------------------------------------------------------------------------------------------

TEST(DemoFlight, PlanIsALawnMower) {
    const DemoFlightOptions options;
    const auto plan = planDemoFlight(options);
    ASSERT_EQ(plan.size(), 6u);
    const double step = footprintSideM(40, 35) * 0.7;
    for (int i = 0; i < 6; ++i) {
        EXPECT_EQ(plan[i].id, i);
        EXPECT_EQ(plan[i].headingDeg, i < 3 ? 0.0 : 180.0);
        EXPECT_NEAR(plan[i].eastM, i < 3 ? -step / 2 : step / 2, 1e-9);
        EXPECT_EQ(plan[i].pose.altitudeM, DemoScene::kGroundElevationM + 40);
        EXPECT_EQ(plan[i].pose.heightAglM, 40);
        EXPECT_EQ(plan[i].pose.fovDeg, 35);
    }
    // South to north, then back north to south on the second line.
    EXPECT_LT(plan[0].northM, plan[1].northM);
    EXPECT_LT(plan[1].northM, plan[2].northM);
    EXPECT_NEAR(plan[3].northM, plan[2].northM, 1e-9);
    EXPECT_GT(plan[3].northM, plan[4].northM);
    // ~5 m/s between frames of a line; the turn takes longer.
    for (int i : {1, 2, 4, 5})
        EXPECT_NEAR(std::hypot(plan[i].eastM - plan[i - 1].eastM, plan[i].northM - plan[i - 1].northM) /
                        ((plan[i].timeUtcMs - plan[i - 1].timeUtcMs) / 1000.0),
                    5.0, 0.01);
    EXPECT_GT(plan[3].timeUtcMs - plan[2].timeUtcMs, plan[2].timeUtcMs - plan[1].timeUtcMs);

    DemoFlightOptions twelve;
    twelve.frames = 12;
    const auto bigger = planDemoFlight(twelve);
    ASSERT_EQ(bigger.size(), 12u);
    std::set<double> lines;
    for (const auto& f : bigger) lines.insert(std::round(f.eastM * 1000));
    EXPECT_EQ(lines.size(), 3u);
    DemoFlightOptions one;
    one.frames = 1;
    ASSERT_EQ(planDemoFlight(one).size(), 1u);
    EXPECT_EQ(planDemoFlight(one)[0].eastM, 0.0);
}

TEST(DemoFlight, NeighbourFootprintsOverlapAsAsked) {
    for (const double overlap : {0.3, 0.5}) {
        DemoFlightOptions options;
        options.overlap = overlap;
        const auto plan = planDemoFlight(options);
        FlightCamera camera;
        camera.widthPx = options.widthPx;
        camera.heightPx = options.heightPx;
        std::vector<Box> boxes;
        for (const auto& f : plan) boxes.push_back(footprintFromPose(f.pose, camera));
        // Along track: consecutive frames of a line. Across track: frame j of line 0 and its neighbour on
        // line 1 (flown the other way: 0<->5, 1<->4, 2<->3).
        for (const auto& [a, b] : {std::pair{0, 1}, {1, 2}, {3, 4}, {4, 5}})
            EXPECT_NEAR(overlapFraction(boxes[a], boxes[b]), overlap, 0.005) << a << "-" << b;
        for (const auto& [a, b] : {std::pair{0, 5}, {1, 4}, {2, 3}})
            EXPECT_NEAR(overlapFraction(boxes[a], boxes[b]), overlap, 0.005) << a << "-" << b;
    }
}

TEST(DemoFlight, ImageTopPointsAlongTheHeading) {
    DemoFlightOptions options;
    const auto plan = planDemoFlight(options);
    const double half = footprintSideM(40, 35) / 2;
    for (const int i : {0, 3}) {
        const LocalPointM top = demoImageToGround(options, plan[i], 100, 0);
        const LocalPointM right = demoImageToGround(options, plan[i], 200, 100);
        const double sign = plan[i].headingDeg == 0 ? 1 : -1;
        EXPECT_NEAR(top.northM - plan[i].northM, sign * half, 1e-9);
        EXPECT_NEAR(top.eastM - plan[i].eastM, 0, 1e-9);
        EXPECT_NEAR(right.eastM - plan[i].eastM, sign * half,
                    1e-9);  // right of the image is east when flying north
    }
}

TEST(DemoFlight, RejectsBadOptions) {
    auto bad = [](auto change) {
        DemoFlightOptions o;
        change(o);
        return o;
    };
    EXPECT_THROW(planDemoFlight(bad([](auto& o) { o.frames = 0; })), Error);
    EXPECT_THROW(planDemoFlight(bad([](auto& o) { o.widthPx = 0; })), Error);
    EXPECT_THROW(planDemoFlight(bad([](auto& o) { o.bands = 1; })), Error);
    EXPECT_THROW(planDemoFlight(bad([](auto& o) { o.heightAglM = -1; })), Error);
    EXPECT_THROW(planDemoFlight(bad([](auto& o) { o.fovDeg = 180; })), Error);
    EXPECT_THROW(planDemoFlight(bad([](auto& o) { o.overlap = 1; })), Error);
}

// ---- rendering
// ------------------------------------------------------------------------------------------------

TEST(DemoFlight, RenderedFrameHasTheCameraLayout) {
    DemoFlightOptions options;
    options.widthPx = 64;
    options.heightPx = 48;
    options.bands = 40;
    std::vector<std::uint8_t> labels;
    const auto plan = planDemoFlight(options);
    const Cube cube = renderDemoFrame(options, plan[0], &labels);
    EXPECT_EQ(cube.width(), 64);
    EXPECT_EQ(cube.height(), 48);
    EXPECT_EQ(cube.bands(), 40);
    EXPECT_EQ(cube.sampleType(), SampleType::UInt8);
    ASSERT_TRUE(cube.hasWavelengths());
    EXPECT_DOUBLE_EQ(cube.metadata().wavelengthsNm.front(), 350);
    EXPECT_DOUBLE_EQ(cube.metadata().wavelengthsNm.back(), 1000);
    EXPECT_NEAR(cube.metadata().fwhmNm[0], 1.5 * 650 / 39, 1e-9);
    ASSERT_EQ(labels.size(), 64u * 48u);
    const DemoScene scene;
    for (int y = 0; y < 48; y += 7)
        for (int x = 0; x < 64; x += 5) {
            const LocalPointM p = demoImageToGround(options, plan[0], x + 0.5, y + 0.5);
            EXPECT_EQ(labels[y * 64 + x], scene.material(p.eastM, p.northM));
        }
}

TEST(DemoFlight, RenderIsIndependentOfThreadCount) {
    DemoFlightOptions options;
    options.widthPx = options.heightPx = 96;
    const auto plan = planDemoFlight(options);
    const Cube one = renderDemoFrame(options, plan[4], nullptr, 1);
    const Cube three = renderDemoFrame(options, plan[4], nullptr, 3);
    ASSERT_EQ(one.byteSize(), three.byteSize());
    EXPECT_TRUE(std::equal(one.bytes(), one.bytes() + one.byteSize(), three.bytes()));
}

TEST(DemoFlight, EdgePixelsAreMixtures) {
    // Along a row crossing the tarp's edge, the 470 nm DN steps through intermediate values.
    DemoFlightOptions options;
    const auto plan = planDemoFlight(options);
    const DemoFramePlan& frame = plan[4];  // the tarp is inside this footprint
    std::vector<std::uint8_t> labels;
    const Cube cube = renderDemoFrame(options, frame, &labels);
    const int band = nearestBand(cube.metadata().wavelengthsNm, 470);
    int mixed = 0;
    for (int y = 0; y < cube.height(); ++y)
        for (int x = 1; x + 1 < cube.width(); ++x) {
            const int l = labels[y * cube.width() + x - 1], r = labels[y * cube.width() + x + 1];
            if (!((l == kDemoTarp && r == kDemoGrass) || (l == kDemoGrass && r == kDemoTarp))) continue;
            const double left = cube.sample(x - 1, y, band), mid = cube.sample(x, y, band),
                         right = cube.sample(x + 1, y, band);
            if (mid > std::min(left, right) + 10 && mid < std::max(left, right) - 10) ++mixed;
        }
    EXPECT_GT(mixed, 5);
}

// ---- generated files
// ------------------------------------------------------------------------------------------

TEST_F(DemoFlightFiles, WritesEveryFile) {
    EXPECT_TRUE(fs::is_regular_file(dir() / "flight.json"));
    EXPECT_TRUE(fs::is_regular_file(dir() / "truth.tif"));
    EXPECT_TRUE(fs::is_regular_file(dir() / "library.json"));
    for (int i = 0; i < 6; ++i) {
        const fs::path img = dir() / "frames" / ("frame_00" + std::to_string(i) + ".img");
        ASSERT_TRUE(fs::is_regular_file(img)) << img;
        EXPECT_EQ(fs::file_size(img), 200u * 200u * 164u);
        const std::string header = readBytes(fs::path(img).replace_extension(".hdr"));
        EXPECT_NE(header.find("wavelength"), std::string::npos);
        EXPECT_NE(header.find("bip"), std::string::npos);
    }
    // No temporaries left behind.
    for (const auto& entry : fs::recursive_directory_iterator(dir()))
        EXPECT_EQ(entry.path().filename().string().find(".partial"), std::string::npos) << entry.path();
}

TEST_F(DemoFlightFiles, FlightFileDescribesTheFrames) {
    const Flight flight = loadFlight(dir());
    EXPECT_EQ(flight.camera.widthPx, 200);
    EXPECT_EQ(flight.camera.bands, 164);
    EXPECT_EQ(flight.camera.fovDeg, 35);
    EXPECT_EQ(flight.truth, "truth.tif");
    EXPECT_EQ(flight.library, "library.json");
    ASSERT_EQ(flight.frames.size(), 6u);
    for (std::size_t i = 0; i < 6; ++i) {
        const FlightFrame& frame = flight.frames[i];
        EXPECT_EQ(frame.cube, fs::path("frames/frame_00" + std::to_string(i) + ".img"));
        EXPECT_NEAR(frame.pose.latitudeDeg, 30.63, 0.001);
        EXPECT_NEAR(frame.pose.longitudeDeg, -96.48, 0.001);
        const LocalPointM c = DemoScene::fromGeographic(frame.pose.latitudeDeg, frame.pose.longitudeDeg);
        EXPECT_NEAR(c.eastM, result().frames[i].eastM, 1e-6);
        EXPECT_NEAR(c.northM, result().frames[i].northM, 1e-6);
        EXPECT_EQ(frame.timeUtcMs, result().frames[i].timeUtcMs);
    }
}

TEST_F(DemoFlightFiles, TruthCoversTheFootprintsWithEveryMaterial) {
    const LabelRaster truth = readLabelRaster(dir() / "truth.tif");
    ASSERT_TRUE(truth.geo.hasGeoTransform);
    EXPECT_NE(truth.geo.projectionWkt.find("32614"), std::string::npos);
    EXPECT_NEAR(truth.geo.geoTransform[1], 0.1, 1e-12);
    EXPECT_NEAR(truth.geo.geoTransform[5], -0.1, 1e-12);
    std::map<int, std::size_t> counts;
    for (const auto label : truth.labels) ++counts[label];
    for (int m = 1; m <= kDemoMaterialCount; ++m) {
        EXPECT_GT(counts[m], 1000u) << demoMaterial(m).name;
        const LabelCategory* category = truth.category(m);
        ASSERT_NE(category, nullptr) << m;
        EXPECT_EQ(category->name, demoMaterial(m).name);
        EXPECT_EQ(category->colour, demoMaterial(m).colour);
    }
    EXPECT_EQ(counts[0], 0u);

    const DemoUtmOrigin& origin = DemoScene::origin();
    const auto& gt = truth.geo.geoTransform;
    const DemoScene scene;
    for (const auto& f : result().frames)
        for (const auto& [cx, cy] : {std::pair{0, 0}, {200, 0}, {0, 200}, {200, 200}, {100, 100}}) {
            const LocalPointM p = demoImageToGround(DemoFlightOptions{}, f, cx, cy);
            const double col = (origin.eastingM + p.eastM - gt[0]) / gt[1];
            const double row = (origin.northingM + p.northM - gt[3]) / gt[5];
            EXPECT_GE(col, 0);
            EXPECT_GE(row, 0);
            EXPECT_LT(col, truth.width);
            EXPECT_LT(row, truth.height);
        }
    // Spot checks: the cell under a few scene points holds that point's material.
    for (const auto& [e, n] :
         {std::pair{11.0, -15.0}, {15.0, 23.0}, {5.0, -3.0}, {-12.0, 14.0}, {8.0, 12.0}}) {
        const int col = static_cast<int>((origin.eastingM + e - gt[0]) / gt[1]);
        const int row = static_cast<int>((origin.northingM + n - gt[3]) / gt[5]);
        EXPECT_EQ(truth.at(col, row), scene.material(e, n)) << e << "," << n;
    }
}

TEST_F(DemoFlightFiles, EveryMaterialIsSeenInSomeFrame) {
    std::set<int> seen;
    for (const auto& f : result().frames) {
        std::vector<std::uint8_t> labels;
        renderDemoFrame(DemoFlightOptions{}, f, &labels);
        seen.insert(labels.begin(), labels.end());
    }
    EXPECT_EQ(seen, (std::set<int>{1, 2, 3, 4, 5, 6, 7}));
}

TEST_F(DemoFlightFiles, LibraryPicksLieWellInsideTheirMaterial) {
    const SpectralLibrary library = loadLibraryJson(dir() / "library.json");
    EXPECT_EQ(library, result().library);
    ASSERT_EQ(library.size(), 7u);
    const DemoFlightOptions options;
    const DemoScene scene;
    const auto centres = demoBandCentresNm(164);
    for (const SpectralClass& cls : library.classes()) {
        const MaterialModel& m = demoMaterial(cls.id);
        EXPECT_EQ(cls.name, m.name);
        EXPECT_EQ(cls.instanceLabel, m.instanceLabel);
        EXPECT_EQ(cls.colour, m.colour);
        ASSERT_EQ(cls.spectra.size(), 1u);
        const ReferenceSpectrum& s = cls.spectra[0];
        const Provenance& p = s.provenance;
        EXPECT_EQ(p.kind, Provenance::Kind::PickedPixel);
        ASSERT_GE(p.frame, 0);
        ASSERT_LT(p.frame, 6);
        EXPECT_EQ(p.file, "frames/frame_00" + std::to_string(p.frame) + ".img");
        ASSERT_GE(p.x, 1);
        ASSERT_GE(p.y, 1);
        ASSERT_LT(p.x, 199);
        ASSERT_LT(p.y, 199);
        EXPECT_EQ(s.wavelengthsNm, centres);
        EXPECT_EQ(s.valueUnit, "DN");
        // The pixel and its 8 neighbours are all of the material, at 4 x 4 sub-pixel samples each: no mixing.
        const DemoFramePlan& frame = result().frames[p.frame];
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                for (double sy = 0.125; sy < 1; sy += 0.25)
                    for (double sx = 0.125; sx < 1; sx += 0.25) {
                        const LocalPointM g = demoImageToGround(options, frame, p.x + dx + sx, p.y + dy + sy);
                        ASSERT_EQ(scene.material(g.eastM, g.northM), cls.id) << m.name;
                    }
        // The values are the cube's DN at that pixel (BIP uint8 with no header offset).
        const std::string img = readBytes(dir() / p.file);
        ASSERT_EQ(s.values.size(), 164u);
        const std::size_t offset = (static_cast<std::size_t>(p.y) * 200 + p.x) * 164;
        for (int b = 0; b < 164; ++b)
            ASSERT_EQ(s.values[b], static_cast<double>(static_cast<unsigned char>(img[offset + b])))
                << m.name << b;
    }
}

TEST_F(DemoFlightFiles, PickedSpectraHaveTheirMaterialsShapes) {
    const auto centres = demoBandCentresNm(164);
    auto at = [&](int id, double nm) {
        return bandMean(centres, result().library.findById(id)->spectra[0].values, nm);
    };
    EXPECT_GT(at(kDemoCrop, 800) / at(kDemoCrop, 670), 3.0);
    EXPECT_GT(at(kDemoGrass, 800) / at(kDemoGrass, 670), 3.0);
    EXPECT_LT(at(kDemoWater, 850), at(kDemoConcrete, 850) / 5);
    EXPECT_GT(at(kDemoTarp, 470), 2 * at(kDemoTarp, 620));
    EXPECT_GT(at(kDemoSoil, 950), at(kDemoSoil, 450));
    EXPECT_GT(at(kDemoWoodPile, 900), 2 * at(kDemoWoodPile, 450));
    // 8-bit and not saturated anywhere.
    for (const auto& cls : result().library.classes())
        for (const double v : cls.spectra[0].values) {
            EXPECT_GE(v, 0);
            EXPECT_LT(v, 255) << cls.name;
        }
}

TEST(DemoFlight, SameSeedGivesIdenticalFilesAndAnotherSeedDiffers) {
    DemoFlightOptions options;
    options.widthPx = options.heightPx = 80;
    options.bands = 60;
    options.frames = 4;
    test::TempDir a, b, c;
    generateDemoFlight(options, a.path());
    generateDemoFlight(options, b.path());
    options.seed = 2;
    generateDemoFlight(options, c.path());
    const auto filesA = folderContents(a.path()), filesB = folderContents(b.path()),
               filesC = folderContents(c.path());
    for (const char* name : {"flight.json", "truth.tif", "library.json", "frames/frame_000.img",
                             "frames/frame_000.hdr", "frames/frame_003.img", "frames/frame_003.hdr"})
        EXPECT_TRUE(filesA.count(name)) << name;
    ASSERT_EQ(filesA.size(), filesB.size());
    for (const auto& [name, bytes] : filesA)
        EXPECT_EQ(bytes, filesB.at(name)) << name << " differs between two runs with the same seed";
    ASSERT_EQ(filesC.size(), filesA.size());
    for (const auto& [name, bytes] : filesA) {
        // The layout is the same for every seed, so the truth raster is too; everything rendered differs.
        if (name == "truth.tif") continue;
        if (name.ends_with(".img")) {
            EXPECT_NE(bytes, filesC.at(name)) << name;
        }
    }
    EXPECT_NE(filesA.at("library.json"), filesC.at("library.json"));
    EXPECT_NE(filesA.at("flight.json"), filesC.at("flight.json"));  // the name carries the seed
}

// Timing, run on demand: spectramap_unit_tests --gtest_also_run_disabled_tests
// --gtest_filter='*DemoBenchmark*'. SPECTRAMAP_DEMO_OUT=<folder> keeps the generated default flight there.
TEST(DemoFlight, DISABLED_DemoBenchmark) {
    using Clock = std::chrono::steady_clock;
    test::TempDir dir;
    const char* keep = std::getenv("SPECTRAMAP_DEMO_OUT");
    const fs::path out = keep ? fs::path(keep) : dir.path();
    auto t0 = Clock::now();
    generateDemoFlight(DemoFlightOptions{}, out);
    auto t1 = Clock::now();
    DemoFlightOptions full;
    full.widthPx = full.heightPx = 1886;
    const Cube cube = renderDemoFrame(full, 0);
    auto t2 = Clock::now();
    const auto plan = planDemoFlight(DemoFlightOptions{});
    const LabelRaster truth = renderDemoTruth(plan, DemoFlightOptions{});
    auto t3 = Clock::now();
    for (const auto& f : plan) renderDemoFrame(DemoFlightOptions{}, f);
    auto t4 = Clock::now();
    std::printf("truth %d x %d: %.3f s, 6 frames in memory: %.3f s\n", truth.width, truth.height,
                std::chrono::duration<double>(t3 - t2).count(),
                std::chrono::duration<double>(t4 - t3).count());
    std::printf("default flight (6 x 200 x 200 x 164, files written): %.3f s\n",
                std::chrono::duration<double>(t1 - t0).count());
    std::printf("one %d x %d x %d frame in memory (%u threads): %.3f s\n", cube.width(), cube.height(),
                cube.bands(), std::thread::hardware_concurrency(),
                std::chrono::duration<double>(t2 - t1).count());
}
