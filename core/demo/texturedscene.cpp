#include "demo/texturedscene.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <thread>

#include "cube/labelraster.h"
#include "demo/demoflight.h"
#include "demo/demonoise.h"
#include "demo/demospectra.h"
#include "demo/materialmodels.h"
#include "spectral/labelmeans.h"
#include "util/error.h"

namespace spectramap {

namespace {

using demo_noise::valueNoise;

constexpr double kPeriodM = kTexturedScenePeriodM;  // any ground position renders
constexpr double kRowSpacingM = 1.6;                // crop rows
constexpr double kRowHalfWidthM = 0.4;
constexpr double kSunOffsetM = 0.10;  // a row's shadow reaches this far east onto the soil

using Pixel = TexturedGround;

double wrap(double v) {
    return v - kPeriodM * std::floor(v / kPeriodM);
}

bool cropAt(double x, double y, std::uint64_t seed) {
    const double inRow = std::abs(x - kRowSpacingM * (std::floor(x / kRowSpacingM) + 0.5));
    // Leafy edges: the canopy's half width swings with the leaves (8 cm) and the plants (30 cm).
    const double leaf = valueNoise(x / 0.08, y / 0.08, seed + 11);
    const double plant = valueNoise(x / 0.3 + 3.1, y / 0.3, seed + 12);
    if (plant < -0.55) return false;  // a gap between plants
    return inRow < kRowHalfWidthM * (0.72 + 0.3 * leaf + 0.1 * plant);
}

Pixel cropRows(double x, double y, std::uint64_t seed) {
    Pixel p;
    if (cropAt(x, y, seed)) {
        p.material = kDemoCrop;
        p.variant = 0.35 + 0.3 * valueNoise(x / 0.05, y / 0.05, seed + 13);
        const double leaf = valueNoise(x / 0.025, y / 0.025, seed + 14);
        p.brightness = 1.0 + 0.18 * leaf;
        p.shadowed = leaf < -0.7;  // under the upper leaves
        return p;
    }
    p.material = kDemoSoil;
    p.variant = 0.5 + 0.35 * valueNoise(x / 0.4, y / 0.4, seed + 15);  // moist and dry soil
    const double clods = valueNoise(x / 0.03, y / 0.03, seed + 16);
    p.brightness = 1.0 + 0.12 * clods;
    p.shadowed = clods < -0.75 || cropAt(x - kSunOffsetM, y, seed);  // between clods, or under a row
    return p;
}

Pixel grass(double x, double y, std::uint64_t seed) {
    Pixel p;
    p.material = kDemoGrass;
    // Blades: thin and long (1-2 px across, 4-8 px along), in two directions.
    const double blades = 0.6 * valueNoise(x / 0.015, y / 0.05, seed + 21) +
                          0.4 * valueNoise(x / 0.045 + 7.3, y / 0.015, seed + 22);
    const double litter = demo_noise::fractalNoise(x, y, 0.35, seed + 23);
    if (litter > 0.15) {
        // Leaf litter: the grass model's dry state, leaf-scale brightness.
        p.variant = 0.9 + 0.1 * valueNoise(x / 0.05, y / 0.05, seed + 24);
        p.brightness = 1.0 + 0.2 * valueNoise(x / 0.03, y / 0.03, seed + 25);
        p.shadowed = blades < -0.6;
        return p;
    }
    p.variant = 0.3 + 0.25 * demo_noise::fractalNoise(x, y, 0.6, seed + 26);
    p.brightness = 1.0 + 0.22 * blades;
    p.shadowed = blades < -0.3;  // between the blades
    return p;
}

Pixel gravel(double x, double y, std::uint64_t seed) {
    Pixel p;
    const double pebble = valueNoise(x / 0.03, y / 0.03, seed + 31);
    if (valueNoise(x / 0.05 + 5.5, y / 0.05, seed + 32) > 0.55) {
        p.material = kDemoSoil;  // a soil-coloured pebble
        p.variant = 0.2;
    } else {
        p.material = kDemoConcrete;
        p.variant = 0.5 + 0.4 * valueNoise(x / 0.07, y / 0.07, seed + 33);
    }
    p.brightness = 1.0 + 0.28 * pebble;
    p.shadowed = valueNoise(x / 0.02 + 1.7, y / 0.02, seed + 34) < -0.5;  // gaps between pebbles
    return p;
}

// The tarp: 4 x 3 m, long side 30 degrees from the image's x axis; nullopt outside it.
bool tarp(double x, double y, std::uint64_t seed, Pixel& p) {
    const double cx = 0.85 * kPeriodM, cy = 0.70 * kPeriodM;
    const double a = 30.0 * std::numbers::pi / 180.0;
    const double u = (x - cx) * std::cos(a) + (y - cy) * std::sin(a);
    const double v = -(x - cx) * std::sin(a) + (y - cy) * std::cos(a);
    if (std::abs(u) > 2.0 || std::abs(v) > 1.5) return false;
    // Folds across the long side, wandering a little; creases in shadow.
    const double fold =
        std::sin(2 * std::numbers::pi * (u / 0.35 + 0.15 * valueNoise(v / 0.5, u, seed + 41)));
    p.material = kDemoTarp;
    p.variant = 0.5;
    p.brightness = 1.0 + 0.25 * fold;
    p.shadowed = fold < -0.93;
    return true;
}

}  // namespace

TexturedGround texturedGroundAt(double eastM, double southM, std::uint64_t seed) {
    const double x = wrap(eastM), y = wrap(southM);
    Pixel p;
    if (!tarp(x, y, seed, p)) {
        if (x < 0.36 * kPeriodM)
            p = cropRows(x, y, seed);
        else if (x < 0.70 * kPeriodM && y >= 0.5 * kPeriodM)
            p = gravel(x, y, seed);
        else
            p = grass(x, y, seed);
    }
    // Below the texture's finest scale every pixel differs a little (a leaf's angle, a grain's mineral).
    const std::uint64_t h = demo_noise::hash(seed, static_cast<std::uint64_t>(std::llround(x * 1000)),
                                             static_cast<std::uint64_t>(std::llround(y * 1000)));
    p.variant = std::clamp(p.variant + 0.3 * (demo_noise::unit(h) - 0.5), 0.0, 1.0);
    p.brightness *= 1.0 + 0.08 * (demo_noise::unit(demo_noise::mix(h)) - 0.5);
    return p;
}

namespace {

void validate(const TexturedSceneOptions& o) {
    auto fail = [](const std::string& problem) { throw Error("textured scene: " + problem); };
    if (o.widthPx < 8 || o.heightPx < 8 || o.widthPx > 20000 || o.heightPx > 20000)
        fail("the frame must be 8..20000 pixels a side");
    if (o.bands < 2 || o.bands > demo_spectra::kMaxBands) fail("bands must be 2..2000");
    if (!(o.gsdM >= 0.001 && o.gsdM <= 1.0)) fail("the GSD must be 1 mm to 1 m");
    if (!std::isfinite(o.originEastM) || !std::isfinite(o.originSouthM)) fail("the origin must be finite");
}

}  // namespace

const std::vector<int>& texturedSceneMaterials() {
    static const std::vector<int> materials{kDemoCrop, kDemoGrass, kDemoSoil, kDemoConcrete, kDemoTarp};
    return materials;
}

TexturedScene renderTexturedScene(const TexturedSceneOptions& o) {
    validate(o);
    const int width = o.widthPx, height = o.heightPx, bands = o.bands;
    const demo_spectra::SpectralTables tables = demo_spectra::buildTables(bands);
    const std::vector<float> sky = demo_spectra::skyLightFactor(bands);
    TexturedScene scene;
    scene.cube = Cube(height, width, bands, SampleType::UInt8, false);
    scene.cube.metadata().wavelengthsNm = demoBandCentresNm(bands);
    scene.cube.metadata().fwhmNm.assign(bands, demoBandFwhmNm(bands));
    scene.cube.metadata().description =
        "Spectramap textured scene (synthetic, seed " + std::to_string(o.seed) + ")";
    scene.truth = LabelImage(width, height);

    const float* noise0 = demo_spectra::noiseTable().data();
    std::uint8_t* data = scene.cube.samples<std::uint8_t>();
    auto renderRows = [&](int first, int end) {
        for (int y = first; y < end; ++y)
            for (int x = 0; x < width; ++x) {
                const TexturedGround p = texturedGroundAt(o.originEastM + (x + 0.5) * o.gsdM,
                                                          o.originSouthM + (y + 0.5) * o.gsdM, o.seed);
                scene.truth.at(x, y) = static_cast<std::uint16_t>(p.material);
                const float* noise =
                    noise0 + (demo_noise::hash(o.seed, 0x7e47, (std::uint64_t(y) << 32) | std::uint32_t(x)) &
                              (demo_spectra::kGaussianTableSize - 1));
                demo_spectra::writePixel(tables, p.material, static_cast<float>(p.brightness),
                                         static_cast<float>(p.variant), p.shadowed ? sky.data() : nullptr,
                                         noise, data + (static_cast<std::size_t>(y) * width + x) * bands);
            }
    };
    int threads =
        o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    threads = std::clamp(threads, 1, std::max(1, height / 8));
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t)
        pool.emplace_back(renderRows, height * t / threads, height * (t + 1) / threads);
    renderRows(0, height / threads);
    for (std::thread& thread : pool) thread.join();

    LabelRaster truth(scene.truth);
    for (int id : texturedSceneMaterials()) {
        const MaterialModel& m = demoMaterial(id);
        truth.categories.push_back({id, m.name, m.colour});
    }
    scene.library = libraryFromLabels(scene.cube, truth, "textured scene");
    scene.library.name = "textured scene materials (truth means)";
    return scene;
}

}  // namespace spectramap
