// The recycler sources keep processed frames' cubes in: shape-matched reuse, bounded, empty cubes ignored.
#include <gtest/gtest.h>

#include "source/cuberecycler.h"

namespace spectramap {
namespace {

TEST(CubeRecycler, HandsBackAKeptCubeOfTheAskedShapeOrMakesOne) {
    CubeRecycler recycler(2);
    Cube cube(4, 5, 6, SampleType::UInt8);
    cube.metadata().wavelengthsNm = {1, 2, 3, 4, 5, 6};
    const std::byte* buffer = cube.bytes();
    recycler.give(std::move(cube));
    EXPECT_EQ(cube.bytes(), nullptr) << "given away";
    EXPECT_EQ(recycler.size(), 1);

    const Cube other = recycler.take(4, 5, 6, SampleType::UInt16);
    EXPECT_NE(other.bytes(), buffer) << "another sample type gets a new cube";
    EXPECT_EQ(other.sampleType(), SampleType::UInt16);
    EXPECT_EQ(recycler.size(), 1);

    const Cube same = recycler.take(4, 5, 6, SampleType::UInt8);
    EXPECT_EQ(same.bytes(), buffer);
    EXPECT_TRUE(same.metadata().wavelengthsNm.empty()) << "a reused cube starts without the old metadata";
    EXPECT_EQ(recycler.size(), 0);
}

TEST(CubeRecycler, KeepsAtMostItsCapacityAndIgnoresEmptyCubes) {
    CubeRecycler recycler(2);
    recycler.give(Cube());
    EXPECT_EQ(recycler.size(), 0);
    for (int i = 0; i < 5; ++i) recycler.give(Cube(2, 2, 2, SampleType::Float32));
    EXPECT_EQ(recycler.size(), 2);
    EXPECT_NE(recycler.take().bytes(), nullptr);
    EXPECT_NE(recycler.take().bytes(), nullptr);
    EXPECT_EQ(recycler.take().bytes(), nullptr) << "nothing kept: an empty cube";
}

}  // namespace
}  // namespace spectramap
