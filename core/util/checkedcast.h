#pragma once
// Numbers read from a file become integers only when they fit: a float field holding NaN or 1e300 (a fuzzed
// or corrupt log) would be undefined behaviour in a plain static_cast.
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

namespace spectramap {

// v truncated toward zero, nullopt when it is not finite or outside the int64 range.
inline std::optional<std::int64_t> int64Of(double v) {
    // 2^63 is exact as a double; every finite double below it truncates into range.
    constexpr double kTwoTo63 = 9223372036854775808.0;
    if (!std::isfinite(v) || v >= kTwoTo63 || v < -kTwoTo63) return std::nullopt;
    return static_cast<std::int64_t>(v);
}
inline std::optional<std::int64_t> int64Of(std::uint64_t v) {
    if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) return std::nullopt;
    return static_cast<std::int64_t>(v);
}
inline std::optional<std::int64_t> int64Of(std::int64_t v) {
    return v;
}

}  // namespace spectramap
