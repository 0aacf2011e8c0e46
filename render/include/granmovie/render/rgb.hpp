#pragma once
// Rgb: an 8-bit sRGB colour, and "#rrggbb" text for it.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace granmovie::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

// "#rrggbb" (either case) to a colour; nothing for anything else.
std::optional<Rgb> parse_rgb(std::string_view text);
std::string to_string(Rgb color);  // "#rrggbb"

}  // namespace granmovie::render
