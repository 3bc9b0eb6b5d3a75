// The textured benchmark scene: deterministic, every material present, shadows darker and bluer, and a
// classifier with its truth-mean library gets most pixels right (the speckle is in the shadows).
#include <gtest/gtest.h>

#include <cstring>
#include <set>

#include "classify/libraryreferences.h"
#include "demo/demoflight.h"
#include "demo/materialmodels.h"
#include "demo/texturedscene.h"
#include "pipeline/frameclassifier.h"
#include "plugin/pluginregistry.h"
#include "util/error.h"

namespace spectramap {
namespace {

TexturedSceneOptions smallScene() {
    TexturedSceneOptions o;
    o.widthPx = o.heightPx = 320;
    o.bands = 24;
    o.gsdM = 0.08;  // 25.6 m across: the whole scene once
    return o;
}

TEST(TexturedScene, IsDeterministicAndHoldsItsFiveMaterials) {
    const TexturedScene a = renderTexturedScene(smallScene());
    TexturedSceneOptions twoThreads = smallScene();
    twoThreads.threads = 2;
    const TexturedScene b = renderTexturedScene(twoThreads);
    ASSERT_EQ(a.cube.byteSize(), b.cube.byteSize());
    EXPECT_EQ(0, std::memcmp(a.cube.bytes(), b.cube.bytes(), a.cube.byteSize())) << "the same bytes";
    EXPECT_EQ(a.truth, b.truth);
    const std::set<std::uint16_t> present(a.truth.labels.begin(), a.truth.labels.end());
    EXPECT_EQ(present,
              std::set<std::uint16_t>(texturedSceneMaterials().begin(), texturedSceneMaterials().end()));
    ASSERT_EQ(a.library.size(), 5u);
    for (int id : texturedSceneMaterials()) EXPECT_NE(a.library.findById(id), nullptr) << id;

    TexturedSceneOptions otherSeed = smallScene();
    otherSeed.seed = 2;
    EXPECT_NE(renderTexturedScene(otherSeed).truth, a.truth) << "the seed changes the texture";
}

TEST(TexturedScene, ShadowsAreDarkerAndBluer) {
    // The same grass, sunlit and in shadow: compare blue (about 460 nm) with near infrared (about 850 nm).
    const std::vector<double> centres = demoBandCentresNm(24);
    int blue = 0, nir = 0;
    for (int b = 0; b < 24; ++b) {
        if (std::abs(centres[b] - 460) < std::abs(centres[blue] - 460)) blue = b;
        if (std::abs(centres[b] - 850) < std::abs(centres[nir] - 850)) nir = b;
    }
    TexturedSceneOptions o = smallScene();
    o.gsdM = 0.013;
    o.originEastM = 20.0;  // the grass
    const TexturedScene scene = renderTexturedScene(o);
    double sunBlue = 0, sunNir = 0, shadeBlue = 0, shadeNir = 0;
    int sun = 0, shade = 0;
    for (int y = 0; y < o.heightPx; ++y)
        for (int x = 0; x < o.widthPx; ++x) {
            const TexturedGround g =
                texturedGroundAt(o.originEastM + (x + 0.5) * o.gsdM, (y + 0.5) * o.gsdM, o.seed);
            ASSERT_EQ(g.material, scene.truth.at(x, y));
            if (g.material != kDemoGrass) continue;
            const double bl = scene.cube.sample(x, y, blue), ni = scene.cube.sample(x, y, nir);
            if (g.shadowed)
                shadeBlue += bl, shadeNir += ni, ++shade;
            else
                sunBlue += bl, sunNir += ni, ++sun;
        }
    ASSERT_GT(sun, 1000);
    ASSERT_GT(shade, 1000) << "grass has shadow between its blades";
    EXPECT_LT(shadeNir / shade, 0.5 * sunNir / sun) << "darker";
    EXPECT_GT((shadeBlue / shadeNir), 1.5 * (sunBlue / sunNir)) << "bluer";
}

TEST(TexturedScene, ItsOwnLibraryClassifiesMostPixelsRight) {
    const TexturedScene scene = renderTexturedScene(smallScene());
    const PluginRegistry registry;
    ClassifyOptions options;
    options.threshold = 1e9;  // no rejection: every pixel is compared
    const ClassificationResult result =
        FrameClassifier(registry, options).classify(scene.cube, scene.library);
    std::size_t right = 0;
    for (std::size_t i = 0; i < result.labels.size(); ++i) right += result.labels[i] == scene.truth.labels[i];
    EXPECT_GT(static_cast<double>(right) / result.labels.size(), 0.8);
    EXPECT_LT(static_cast<double>(right) / result.labels.size(), 0.999) << "not trivially separable";
}

TEST(TexturedScene, RefusesWhatItCannotRender) {
    TexturedSceneOptions o = smallScene();
    o.gsdM = 0;
    EXPECT_THROW(renderTexturedScene(o), Error);
    o = smallScene();
    o.widthPx = 4;
    EXPECT_THROW(renderTexturedScene(o), Error);
}

}  // namespace
}  // namespace spectramap
