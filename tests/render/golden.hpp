#pragma once
// Golden images of the render tests: a frame compared with granmovie
// compare's code at its default tolerance (32 levels, no pixel over it).
// GRANMOVIE_UPDATE_GOLDENS=1 rewrites them (a deliberate act).

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/png_file.hpp"

namespace granmovie::test {

inline void check_golden(const render::Image& img, const std::string& name) {
  const std::filesystem::path golden = std::filesystem::path("tests/render/golden") / name;
  if (const char* update = std::getenv("GRANMOVIE_UPDATE_GOLDENS"); update && std::string(update) == "1") {
    render::write_png(golden, img);
    GTEST_SKIP() << "golden rewritten: " << golden;
  }
  ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " missing; GRANMOVIE_UPDATE_GOLDENS=1 writes it";
  const auto expected = render::read_png(golden);
  const auto c = render::compare_images(expected, img, 32);
  ASSERT_TRUE(c.same_size) << name;
  EXPECT_EQ(c.bad_pixels, 0) << name << ": rms " << c.rms << ", max " << c.max_difference;
}

}  // namespace granmovie::test
