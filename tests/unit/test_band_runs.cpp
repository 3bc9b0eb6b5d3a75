// The runs of rising band centres in a cube whose spectrometers overlap.
#include <gtest/gtest.h>

#include "spectral/bandruns.h"

using namespace spectramap;

TEST(BandRuns, OneRunPerSpectrometer) {
    using Runs = std::vector<std::pair<std::size_t, std::size_t>>;
    EXPECT_EQ(increasingRuns(std::vector<double>{}), Runs{});
    EXPECT_EQ(increasingRuns(std::vector<double>{500}), (Runs{{0, 1}}));
    EXPECT_EQ(increasingRuns(std::vector<double>{400, 500, 600}), (Runs{{0, 3}}));
    // VNIR 420-1000, SWIR from 900: the drop at the overlap starts the second run.
    EXPECT_EQ(increasingRuns(std::vector<double>{420, 700, 1000, 900, 1500, 2440}), (Runs{{0, 3}, {3, 6}}));
    EXPECT_EQ(increasingRuns(std::vector<double>{3, 2, 1}), (Runs{{0, 1}, {1, 2}, {2, 3}}));
}
