#include "granmovie/render/rgb.hpp"

#include <cstdio>

namespace granmovie::render {

std::optional<Rgb> parse_rgb(std::string_view text) {
  if (text.size() != 7 || text[0] != '#') return std::nullopt;
  std::uint8_t channel[3];
  for (std::size_t k = 0; k < 3; ++k) {
    int v = 0;
    for (const char c : text.substr(1 + 2 * k, 2)) {
      v *= 16;
      if (c >= '0' && c <= '9') v += c - '0';
      else if (c >= 'a' && c <= 'f') v += c - 'a' + 10;
      else if (c >= 'A' && c <= 'F') v += c - 'A' + 10;
      else return std::nullopt;
    }
    channel[k] = static_cast<std::uint8_t>(v);
  }
  return Rgb{channel[0], channel[1], channel[2]};
}

std::string to_string(Rgb color) {
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", color.r, color.g, color.b);
  return text;
}

}  // namespace granmovie::render
