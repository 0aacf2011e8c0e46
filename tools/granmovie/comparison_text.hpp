#pragma once
// How `compare` and `regress` put a comparison into words and numbers: one
// line for people, one JSON object for scripts.

#include <string>

#include "granmovie/render/image_compare.hpp"

namespace granmovie::tools {

// "rms 0.1234 levels, max difference 40 levels, 3 pixels off by more than 32
// levels (allowed 0)", then, when the tolerance asks for them, ", 12 more on
// anti-aliased edges (not counted)" and ", SSIM 0.99812 (at least 0.99)".
// (Without them, the line `granmovie compare` has always printed.)
std::string comparison_line(const render::Comparison& c, const render::Tolerance& t);
// {"same_size": true, "rms": ..., "max_difference": ..., "bad_pixels": ...,
//  "antialiased_pixels": ..., "ssim": ... or null, "match": ...}
std::string comparison_json(const render::Comparison& c);
// {"threshold": ..., "max_bad_pixels": ..., "antialias": ..., "min_ssim": ... or null}
std::string tolerance_json(const render::Tolerance& t);

}  // namespace granmovie::tools
