#include "comparison_text.hpp"

#include <cstdio>

#include "escaped_text.hpp"

namespace granmovie::tools {

std::string comparison_line(const render::Comparison& c, const render::Tolerance& t) {
  if (!c.same_size) return "sizes differ";
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "rms %.4f levels, max difference %d levels, %lld pixels off by more than %d levels (allowed %lld)", c.rms,
                c.max_difference, c.bad_pixels, t.threshold, t.max_bad_pixels);
  std::string line = buffer;
  if (t.antialias) line += ", " + std::to_string(c.antialiased_pixels) + " more on anti-aliased edges (not counted)";
  if (c.ssim && t.min_ssim) {
    std::snprintf(buffer, sizeof buffer, ", SSIM %.5f (at least %g)", *c.ssim, *t.min_ssim);
    line += buffer;
  }
  return line;
}

std::string comparison_json(const render::Comparison& c) {
  return std::string("{\"same_size\": ") + (c.same_size ? "true" : "false") + ", \"rms\": " + json_number(c.rms) +
         ", \"max_difference\": " + std::to_string(c.max_difference) + ", \"bad_pixels\": " +
         std::to_string(c.bad_pixels) + ", \"antialiased_pixels\": " + std::to_string(c.antialiased_pixels) +
         ", \"ssim\": " + (c.ssim ? json_number(*c.ssim) : "null") + ", \"match\": " + (c.match ? "true" : "false") +
         "}";
}

std::string tolerance_json(const render::Tolerance& t) {
  return "{\"threshold\": " + std::to_string(t.threshold) + ", \"max_bad_pixels\": " + std::to_string(t.max_bad_pixels) +
         ", \"antialias\": " + (t.antialias ? "true" : "false") +
         ", \"min_ssim\": " + (t.min_ssim ? json_number(*t.min_ssim) : "null") + "}";
}

}  // namespace granmovie::tools
