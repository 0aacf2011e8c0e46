#pragma once
// Text over movie frames: the simulated time and/or the scene's title, set in
// the top-left corner on a white plate that keeps it readable over disks.

#include <optional>
#include <string>
#include <string_view>

#include "granmovie/render/image.hpp"
#include "granmovie/render/text.hpp"

namespace granmovie::render {

enum class Overlay { None, Time, Title, Both };

// "none", "time", "title", "both"; nothing for anything else.
std::optional<Overlay> parse_overlay(std::string_view text);
inline constexpr const char* overlay_names = "\"none\", \"time\", \"title\" or \"both\"";

// The text the overlay shows at simulated time t (s), e.g. "t = 1.250 s".
std::string overlay_text(Overlay overlay, double time, const std::string& title);
// Draws the text with its plate at the top-left corner of the image.
void draw_overlay(Image& image, const Font& font, const std::string& text);

}  // namespace granmovie::render
