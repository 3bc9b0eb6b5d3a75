#pragma once
// A realistic benchmark frame: the ground as the camera sees it at 1.3 cm GSD (40 m), where grass blades,
// leaf litter, gravel, crop rows and a folded tarp make a classifier's output speckled, with hundreds of
// thousands of tiny regions (the demo flight's smooth fields have a few thousand). Spectra come from the
// demo's material models with per-pixel variation, and shadowed pixels are darker and bluer (lit by the sky
// only); the truth label of every pixel is kept.
//
// Layout, across the frame from west to east (the scene repeats every 24.5 m, so a flight can move over it):
//   crop rows   x < 36 %: rows run north-south, 1.6 m apart, leafy plants with gaps, soil between, each row
//               shading the soil on its east side
//   grass       the rest: blade-scale brightness and shadow, patches of leaf litter (the grass model's dry
//               state), a 4 x 3 m blue tarp with folds and creases at 85 % east, 70 % south
//   gravel      36..70 % east, the southern half: pebble-scale brightness, shadowed gaps, soil pebbles
// Five materials, so a 5-class library classifies it: crop, grass, soil, concrete (the gravel), tarp.
#include <cstdint>

#include "cube/cube.h"
#include "cube/labelimage.h"
#include "spectral/spectrallibrary.h"

namespace spectramap {

inline constexpr double kTexturedScenePeriodM = 24.5;  // the scene repeats every 24.5 m east and south

struct TexturedSceneOptions {
    int widthPx = 1886;  // the camera's frame
    int heightPx = 1886;
    int bands = 164;
    double gsdM = 0.013;  // ground sample distance: the camera at 40 m
    // Where the frame's top-left corner lies on the ground, metres east and south of the scene's origin.
    double originEastM = 0;
    double originSouthM = 0;
    std::uint64_t seed = 1;
    int threads = 0;  // 0: one per core
};

struct TexturedScene {
    Cube cube;         // uint8, with wavelengths and FWHM
    LabelImage truth;  // DemoMaterialId of every pixel (shadowed pixels keep their material)
    // One class per material of the scene, the mean spectrum of its truth pixels (ids = the truth labels).
    SpectralLibrary library;
};

// The ground at a point, metres east and south of the scene's origin (it repeats every 24.5 m).
struct TexturedGround {
    int material = 0;      // DemoMaterialId
    double variant = 0.5;  // between the material's two states
    double brightness = 1.0;
    bool shadowed = false;  // lit by the sky only
};
TexturedGround texturedGroundAt(double eastM, double southM, std::uint64_t seed);

// The five materials of the scene (DemoMaterialId values).
const std::vector<int>& texturedSceneMaterials();
// Throws Error for sizes or a GSD it cannot render.
TexturedScene renderTexturedScene(const TexturedSceneOptions& options);

}  // namespace spectramap
