#pragma once
// An 8-bit RGB colour and its "#rrggbb" text form, as class colours are stored in libraries, label rasters and
// map layers (below every folder that stores one, so none of them includes another for the colour).
#include <cstdint>
#include <optional>
#include <string>

namespace spectramap {

struct Rgb8 {
    std::uint8_t r = 0, g = 0, b = 0;
    bool operator==(const Rgb8&) const = default;
};
std::string toHex(Rgb8 colour);                           // "#rrggbb"
std::optional<Rgb8> rgbFromHex(const std::string& text);  // accepts "#rrggbb" or "rrggbb"

// A distinct colour for the n-th class (0-based), for classes that come without one.
Rgb8 paletteColour(int index);

}  // namespace spectramap
