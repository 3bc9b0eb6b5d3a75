// The runs of rising band centres in a cube whose spectrometers overlap.
#include <gtest/gtest.h>

#include <limits>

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

TEST(BandRuns, DrawnPiecesGapAtLeftOutBandsAndDroppedWavelengths) {
    using Runs = std::vector<std::pair<std::size_t, std::size_t>>;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // A NaN (a band without data) is a gap: in no piece.
    EXPECT_EQ(drawnRuns(std::vector<double>{400, 410, 420, 430, 440}, std::vector<double>{1, 2, nan, 4, 5}),
              (Runs{{0, 2}, {3, 5}}));
    // Bands dropped from a library spectrum: 1320 -> 1400 nm after 10 nm steps is cut, even steps are not.
    EXPECT_EQ(drawnRuns(std::vector<double>{1300, 1310, 1320, 1400, 1410, 1420},
                        std::vector<double>{1, 1, 1, 1, 1, 1}),
              (Runs{{0, 3}, {3, 6}}));
    EXPECT_EQ(drawnRuns(std::vector<double>{400, 401, 403, 406, 410, 415}, std::vector<double>(6, 1.0)),
              (Runs{{0, 6}}))
        << "steps that grow gradually (a library's sampling) stay one line";
    // Both spectrometers and a gap in the second one; no wavelengths: only the values cut.
    EXPECT_EQ(drawnRuns(std::vector<double>{900, 950, 1000, 900, 910, 920, 1000, 1010},
                        std::vector<double>(8, 1.0)),
              (Runs{{0, 3}, {3, 6}, {6, 8}}));
    EXPECT_EQ(drawnRuns(std::vector<double>{}, std::vector<double>{nan, 1, 2, nan}), (Runs{{1, 3}}));
    EXPECT_EQ(drawnRuns(std::vector<double>{}, std::vector<double>{}), Runs{});
}
