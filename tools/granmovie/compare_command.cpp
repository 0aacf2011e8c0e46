// granmovie compare EXPECTED.png ACTUAL.png [--threshold LEVELS] [--max-bad-pixels N] [--diff DIFF.png]
// Exit 0 when the images match, 1 when they differ, 2 on bad input.

#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/png_file.hpp"

namespace granmovie::tools {
namespace {

struct CompareOptions {
  std::string expected, actual, diff;
  int threshold = default_compare_threshold;
  long long max_bad = default_compare_max_bad_pixels;
};

int compare(const CompareOptions& o) {
  if (!o.diff.empty()) {
    files::CommandFiles checked;
    checked.input("EXPECTED", o.expected);
    checked.input("ACTUAL", o.actual);
    checked.output("--diff", o.diff);
    checked.check();
  }
  // Sizes first, from the headers: images of different sizes are never decoded.
  const auto a = render::read_png_size(o.expected), b = render::read_png_size(o.actual);
  if (a != b)
    throw UsageError("sizes differ: " + o.expected + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                     ", " + o.actual + " is " + std::to_string(b.width) + "x" + std::to_string(b.height));
  const render::Image expected = render::read_png(o.expected), actual = render::read_png(o.actual);
  const auto c = render::compare_images(expected, actual, o.threshold);
  std::printf("rms %.4f levels, max difference %d levels, %lld pixels off by more than %d levels (allowed %lld)\n",
              c.rms, c.max_difference, c.bad_pixels, o.threshold, o.max_bad);
  if (!o.diff.empty()) render::write_png(o.diff, render::difference_image(expected, actual, o.threshold));
  const bool match = c.bad_pixels <= o.max_bad;
  std::printf("%s\n", match ? "match" : "DIFFER");
  return match ? 0 : 1;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "Compare two PNG images (exit 0 match, 1 differ, 2 bad input)");
  cmd->add_option("expected", o->expected, "Expected (golden) PNG")->required();
  cmd->add_option("actual", o->actual, "Actual PNG")->required();
  cmd->add_option("--threshold", o->threshold, "Levels a channel may differ by")->check(CLI::Range(0, 255));
  cmd->add_option("--max-bad-pixels", o->max_bad, "Pixels allowed beyond the threshold")->check(CLI::NonNegativeNumber);
  cmd->add_option("--diff", o->diff, "Write an image showing where they differ");
  return [o] { return compare(*o); };
}

}  // namespace granmovie::tools
