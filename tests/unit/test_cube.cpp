#include <gtest/gtest.h>

#include "cube/cube.h"
#include "cube/cubebufferpool.h"

#include <vector>
#include "util/error.h"

using namespace spectramap;

TEST(Cube, BipLayoutPutsASpectrumInConsecutiveSamples) {
    Cube cube(3, 4, 5, SampleType::UInt16);
    cube.setSample(2, 1, 3, 1234);
    const std::uint16_t* raw = cube.samples<std::uint16_t>();
    EXPECT_EQ(raw[(1 * 4 + 2) * 5 + 3], 1234);
    const auto spectrum = cube.spectrum<std::uint16_t>(2, 1);
    ASSERT_EQ(spectrum.size(), 5u);
    EXPECT_EQ(spectrum[3], 1234);
    EXPECT_EQ(spectrum.data(), raw + (1 * 4 + 2) * 5);
}

TEST(Cube, SetSampleSaturatesAndRoundsIntegerTypes) {
    Cube cube(1, 1, 3, SampleType::UInt8);
    cube.setSample(0, 0, 0, 300.0);
    cube.setSample(0, 0, 1, -5.0);
    cube.setSample(0, 0, 2, 41.6);
    EXPECT_EQ(cube.sample(0, 0, 0), 255);
    EXPECT_EQ(cube.sample(0, 0, 1), 0);
    EXPECT_EQ(cube.sample(0, 0, 2), 42);
    Cube signedCube(1, 1, 1, SampleType::Int16);
    signedCube.setSample(0, 0, 0, -40000);
    EXPECT_EQ(signedCube.sample(0, 0, 0), -32768);
}

TEST(Cube, TypedAccessWithTheWrongTypeIsAnError) {
    Cube cube(2, 2, 2, SampleType::Float32);
    EXPECT_THROW(cube.samples<std::uint8_t>(), Error);
    EXPECT_NO_THROW(cube.samples<float>());
}

TEST(Cube, OutOfRangePixelsAndBandsAreErrorsNotCrashes) {
    Cube cube(2, 3, 4, SampleType::UInt8);
    EXPECT_THROW(cube.sample(3, 0, 0), Error);
    EXPECT_THROW(cube.sample(0, 2, 0), Error);
    EXPECT_THROW(cube.sample(0, 0, 4), Error);
    EXPECT_THROW(cube.spectrum<std::uint8_t>(-1, 0), Error);
    EXPECT_THROW(cube.rows(1, 2), Error);
    EXPECT_THROW(Cube(-1, 2, 2, SampleType::UInt8), Error);
}

TEST(Cube, RowViewPointsIntoTheBufferWithoutCopying) {
    Cube cube(10, 7, 3, SampleType::Int16);
    cube.setSample(0, 4, 0, -17);
    const CubeRows rows = cube.rows(4, 3);
    EXPECT_EQ(rows.rowCount, 3);
    EXPECT_EQ(rows.pixelCount(), 21u);
    EXPECT_EQ(rows.samples<std::int16_t>()[0], -17);
    EXPECT_EQ(reinterpret_cast<const std::byte*>(rows.samples<std::int16_t>()),
              cube.bytes() + 4 * 7 * 3 * sizeof(std::int16_t));
}

TEST(Cube, CloneIsADeepCopyWithMetadata) {
    Cube cube(2, 2, 2, SampleType::Float32);
    cube.metadata().wavelengthsNm = {500, 600};
    cube.setSample(1, 1, 1, 0.25);
    Cube copy = cube.clone();
    cube.setSample(1, 1, 1, 0.5);
    EXPECT_FLOAT_EQ(copy.sample(1, 1, 1), 0.25f);
    EXPECT_EQ(copy.metadata().wavelengthsNm, (std::vector<double>{500, 600}));
    EXPECT_TRUE(copy.hasWavelengths());
}

TEST(Cube, BufferIsCacheLineAligned) {
    Cube cube(3, 5, 7, SampleType::UInt8);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(cube.bytes()) % 64, 0u);
}

TEST(CubeBufferPool, AFrameSizedBufferIsReusedForTheNextCubeOfThatSize) {
    const int side = 800;  // 800 x 800 x 32 bytes = 20 MB: pooled
    const std::byte* first = nullptr;
    {
        Cube a(side, side, 32, SampleType::UInt8, false);
        first = a.bytes();
    }
    EXPECT_GE(pooledCubeBuffers(), 1);
    Cube b(side, side, 32, SampleType::UInt8, true);
    EXPECT_EQ(b.bytes(), first) << "the freed frame buffer is handed out again";
    EXPECT_EQ(b.sample(5, 7, 3), 0.0) << "zero-filled on request, reused or not";
    const int pooled = pooledCubeBuffers();
    { Cube small(3, 3, 3, SampleType::UInt8); }
    EXPECT_EQ(pooledCubeBuffers(), pooled) << "small cubes are not pooled";
    { Cube empty; }
    EXPECT_EQ(pooledCubeBuffers(), pooled) << "an empty cube has nothing to keep";
    { Cube moved = std::move(b); }
    EXPECT_EQ(pooledCubeBuffers(), pooled + 1) << "a moved buffer is kept once, by the cube that holds it";
    {
        Cube otherSize(side, side, 64, SampleType::UInt8, false);
        EXPECT_NE(otherSize.bytes(), first) << "a buffer goes only to a cube of its own size";
    }
    // The pool stays bounded.
    std::vector<Cube> many;
    for (int i = 0; i < kMaxPooledBuffers + 3; ++i)
        many.emplace_back(side, side, 32, SampleType::UInt8, false);
    many.clear();
    EXPECT_EQ(pooledCubeBuffers(), kMaxPooledBuffers);
}

TEST(Cube, AMovedFromCubeIsEmpty) {
    Cube a(3, 4, 5, SampleType::UInt16, true);
    Cube b(std::move(a));
    EXPECT_EQ(b.width(), 4);
    EXPECT_EQ(a.width(), 0);  // NOLINT(bugprone-use-after-move): the state after a move is the point
    EXPECT_EQ(a.byteSize(), 0u);
    EXPECT_EQ(a.bytes(), nullptr);
    Cube c;
    c = std::move(b);
    EXPECT_EQ(c.bands(), 5);
    EXPECT_EQ(b.byteSize(), 0u);  // NOLINT(bugprone-use-after-move)
}
