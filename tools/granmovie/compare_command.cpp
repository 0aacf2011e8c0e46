// granmovie compare EXPECTED.png... ACTUAL.png [--threshold LEVELS] [--max-bad-pixels N]
//                   [--antialias] [--min-ssim S] [--diff DIFF.png] [--json]
// The last image is checked against each golden before it; it matches when it
// matches any one (another platform's rendering may be valid too).
// Exit 0 when the images match, 1 when they differ, 2 on bad input.

#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "comparison_text.hpp"
#include "escaped_text.hpp"
#include "granmovie/files/output_files.hpp"
#include "granmovie/render/image_compare.hpp"
#include "granmovie/render/png_file.hpp"
#include "granmovie/render/structural_similarity.hpp"

namespace granmovie::tools {
namespace {

struct CompareOptions {
  std::vector<std::string> images;  // the goldens, then the image to check
  std::string diff;
  render::Tolerance tolerance = [] {
    render::Tolerance t;
    t.threshold = default_compare_threshold;
    t.max_bad_pixels = default_compare_max_bad_pixels;
    return t;
  }();
  std::optional<double> min_ssim;
  bool json = false;
};

int compare(CompareOptions& o) {
  if (o.images.size() < 2) throw UsageError("expected a golden image and the image to check");
  o.tolerance.min_ssim = o.min_ssim;
  const std::string actual_path = o.images.back();
  const std::vector<std::string> golden_paths(o.images.begin(), o.images.end() - 1);
  if (!o.diff.empty()) {
    files::CommandFiles checked;
    for (const auto& g : golden_paths) checked.input("EXPECTED", g);
    checked.input("ACTUAL", actual_path);
    checked.output("--diff", o.diff);
    checked.check();
  }
  // Sizes first, from the headers: images of different sizes are never decoded.
  // With one golden a size that differs is bad input; with several, a golden
  // of another size is one that does not match, unless none has the size.
  const auto actual_size = render::read_png_size(actual_path);
  std::vector<render::ImageSize> sizes;
  bool any_same = false;
  for (const auto& g : golden_paths) {
    sizes.push_back(render::read_png_size(g));
    any_same = any_same || sizes.back() == actual_size;
  }
  if (!any_same) {
    const auto& a = sizes.front();
    const auto& g = golden_paths.front();
    throw UsageError("sizes differ: " + g + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) + ", " +
                     actual_path + " is " + std::to_string(actual_size.width) + "x" +
                     std::to_string(actual_size.height) + (golden_paths.size() > 1 ? " (and so is every golden)" : ""));
  }
  if (o.min_ssim && (actual_size.width < render::ssim_window || actual_size.height < render::ssim_window))
    throw UsageError("--min-ssim: the images are " + std::to_string(actual_size.width) + "x" +
                     std::to_string(actual_size.height) + "; SSIM needs at least " +
                     std::to_string(render::ssim_window) + " px a side");
  const render::Image actual = render::read_png(actual_path);
  std::vector<render::Image> goldens;
  for (std::size_t k = 0; k < golden_paths.size(); ++k)
    goldens.push_back(sizes[k] == actual_size ? render::read_png(golden_paths[k]) : render::Image{sizes[k].width, 0});
  const auto verdict = render::compare_with_goldens(goldens, actual, o.tolerance);
  if (o.json) {
    std::string text = "{\"actual\": " + json_string(actual_path) + ", \"tolerance\": " + tolerance_json(o.tolerance) +
                       ", \"goldens\": [";
    for (std::size_t k = 0; k < goldens.size(); ++k)
      text += std::string(k ? ", " : "") + "{\"path\": " + json_string(golden_paths[k]) +
              ", \"comparison\": " + comparison_json(verdict.comparisons[k]) + "}";
    text += "], \"matched\": " + (verdict.matched ? std::to_string(*verdict.matched) : std::string("null")) +
            ", \"match\": " + (verdict.match() ? "true" : "false") + "}";
    std::printf("%s\n", text.c_str());
  } else if (goldens.size() == 1) {
    std::printf("%s\n", comparison_line(verdict.comparisons[0], o.tolerance).c_str());
  } else {
    for (std::size_t k = 0; k < goldens.size(); ++k)
      std::printf("%s: %s%s\n", golden_paths[k].c_str(), comparison_line(verdict.comparisons[k], o.tolerance).c_str(),
                  verdict.comparisons[k].match ? " - match" : "");
  }
  if (!o.diff.empty())
    render::write_png(o.diff, render::difference_image(goldens[verdict.closest], actual, o.tolerance));
  if (!o.json) std::printf("%s\n", verdict.match() ? "match" : "DIFFER");
  return verdict.match() ? 0 : 1;
}

}  // namespace

Command add_compare_command(CLI::App& app) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand("compare", "Compare PNG images (exit 0 match, 1 differ, 2 bad input)");
  cmd->add_option("images", o->images, "EXPECTED.png... ACTUAL.png: the golden(s), then the image to check")
      ->required()
      ->expected(2, CLI::detail::expected_max_vector_size);
  cmd->add_option("--threshold", o->tolerance.threshold, "Levels a channel may differ by")->check(CLI::Range(0, 255));
  cmd->add_option("--max-bad-pixels", o->tolerance.max_bad_pixels, "Pixels allowed beyond the threshold")
      ->check(non_negative_number());
  cmd->add_flag("--antialias", o->tolerance.antialias, "Pixels on anti-aliased edges (in either image) do not count");
  cmd->add_option("--min-ssim", o->min_ssim, "Structural similarity floor (Wang et al. 2004), -1 to 1")
      ->check(CLI::Range(-1.0, 1.0));
  cmd->add_option("--diff", o->diff, "Write an image showing where they differ (from the closest golden)");
  cmd->add_flag("--json", o->json, "Print the numbers as one JSON object");
  return [o] { return compare(*o); };
}

}  // namespace granmovie::tools
