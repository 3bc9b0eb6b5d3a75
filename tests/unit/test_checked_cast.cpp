// int64Of: a number from a file becomes an integer only when it fits (no undefined float-to-int cast).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "util/checkedcast.h"

namespace spectramap {
namespace {

TEST(CheckedCast, DoublesTruncateTowardZeroInRange) {
    EXPECT_EQ(int64Of(12.9).value(), 12);
    EXPECT_EQ(int64Of(-12.9).value(), -12);
    EXPECT_EQ(int64Of(-9223372036854775808.0).value(), std::numeric_limits<std::int64_t>::min());
    // The largest double below 2^63.
    EXPECT_EQ(int64Of(std::nextafter(9223372036854775808.0, 0.0)).value(), 9223372036854774784LL);
}

TEST(CheckedCast, DoublesOutsideTheRangeOrNotFiniteAreRefused) {
    EXPECT_FALSE(int64Of(9223372036854775808.0).has_value());
    EXPECT_FALSE(int64Of(std::nextafter(-9223372036854775808.0, -1e300)).has_value());
    EXPECT_FALSE(int64Of(1e300).has_value());
    EXPECT_FALSE(int64Of(std::nan("")).has_value());
    EXPECT_FALSE(int64Of(std::numeric_limits<double>::infinity()).has_value());
    EXPECT_FALSE(int64Of(-std::numeric_limits<double>::infinity()).has_value());
}

TEST(CheckedCast, UnsignedAboveInt64MaxIsRefused) {
    EXPECT_EQ(int64Of(std::uint64_t{9223372036854775807ULL}).value(),
              std::numeric_limits<std::int64_t>::max());
    EXPECT_FALSE(int64Of(std::uint64_t{9223372036854775808ULL}).has_value());
    EXPECT_EQ(int64Of(std::int64_t{-5}).value(), -5);
}

}  // namespace
}  // namespace spectramap
