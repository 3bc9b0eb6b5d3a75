#include "util/colour.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>

namespace spectramap {

std::string toHex(Rgb8 c) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c.r, c.g, c.b);
    return buffer;
}

std::optional<Rgb8> rgbFromHex(const std::string& text) {
    std::string hex = text;
    if (!hex.empty() && hex[0] == '#') hex.erase(0, 1);
    if (hex.size() != 6 || !std::all_of(hex.begin(), hex.end(), [](char ch) { return std::isxdigit(ch); }))
        return std::nullopt;
    const unsigned long value = std::stoul(hex, nullptr, 16);
    return Rgb8{static_cast<std::uint8_t>(value >> 16), static_cast<std::uint8_t>(value >> 8),
                static_cast<std::uint8_t>(value)};
}

Rgb8 paletteColour(int index) {
    // Glasbey-like qualitative palette: neighbours in the list are far apart in hue and lightness.
    static constexpr std::array<Rgb8, 16> kPalette{{{31, 119, 180},
                                                    {255, 127, 14},
                                                    {44, 160, 44},
                                                    {214, 39, 40},
                                                    {148, 103, 189},
                                                    {140, 86, 75},
                                                    {227, 119, 194},
                                                    {188, 189, 34},
                                                    {23, 190, 207},
                                                    {127, 127, 127},
                                                    {174, 199, 232},
                                                    {255, 187, 120},
                                                    {152, 223, 138},
                                                    {255, 152, 150},
                                                    {197, 176, 213},
                                                    {219, 219, 141}}};
    return kPalette[static_cast<std::size_t>(index) % kPalette.size()];
}

}  // namespace spectramap
