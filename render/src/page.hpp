#pragma once
// The page: the box area the GPU draws, and the margins the CPU draws beside
// it — the colour bar, the profiles panel, the time and title — laid out
// from the style alone (a movie's frame size is known before its first
// frame). docs/figures-and-movies.md, "Image geometry", has the picture.
//
//   +--------------------------------------------------------+
//   | caption margin: the time and title (overlay_position = margin)
//   +---------------------+-----------+----------------------+
//   | box area            | colour    | profiles panel:      |
//   | (width x height)    | bar       | plots of height      |
//   |                     |           | `height`, Z up       |
//   +---------------------+           +----------------------+
//   | (white)             |           | axis labels, legend  |
//   +---------------------+-----------+----------------------+
//
// Text sizes follow the box height: font_px = max(12, height / 32) (the
// size movie overlays always had), tick labels 3/4 of it.

#include <array>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "disk_instances.hpp"
#include "granmovie/frame.hpp"
#include "granmovie/render/image.hpp"
#include "granmovie/render/renderer.hpp"
#include "granmovie/render/text.hpp"
#include "profiles.hpp"

namespace granmovie::render::detail {

struct HistoryState;

struct Rect {
  int x = 0, y = 0, width = 0, height = 0;  // px, y from the top
  bool empty() const { return width <= 0 || height <= 0; }
};

// The fonts of a page, by pixel size (DejaVu Sans), loaded once.
class Fonts {
 public:
  const Font& at(int pixel_size);

 private:
  std::map<int, std::unique_ptr<Font>> fonts_;
};

struct PageLayout {
  int width = 0, height = 0;
  Rect box, caption, colorbar, panel;  // empty when absent
  Rect bar;                            // the colour bar's gradient, inside `colorbar`
  std::vector<Rect> plots;             // the panel's plot areas (density, then temperature)
  int font_px = 12, small_px = 10;
};
PageLayout page_layout(const RenderStyle& style, Fonts& fonts);

// Ticks of a colour bar or an axis over [lo, hi]: about five "nice" values
// (1, 2 or 5 times a power of ten apart; on a log scale the powers of ten,
// with 2 and 5 times them over two decades or less), each with its place
// along the axis (0 at lo, 1 at hi) and its label.
struct Tick {
  double value = 0, position = 0;
  std::string label;
};
std::vector<Tick> axis_ticks(std::array<double, 2> range, ColorScale scale);
// The smallest 1, 2, 2.5 or 5 times a power of ten at or above v (> 0).
double nice_ceiling(double v);

// Pixel coordinates inside the panel's plots: the x of a value on an axis
// reaching `axis_max`, and the y of a height Z = z / a_L (a box of Z_max).
double plot_x(const Rect& plot, double value, double axis_max);
double plot_y(const Rect& plot, double z_over_a, double z_max);
// The curve colour of species k in the panel (matplotlib's tab10).
Rgb species_curve_color(std::size_t k);

// This frame's profiles (into frame_sums) and the running mean over the
// history's frames, this one included once (into mean_sums; without a
// history, this frame alone), and the panel's axes: the nice ceiling of the
// largest value drawn, never shrinking over a history. Takes the frame's
// profiles into the history.
struct PanelAxes {
  double density = 1, temperature = 1;
};
PanelAxes take_in_profiles(const Frame& frame, const RenderStyle& style, HistoryState* history, ProfileSums& frame_sums,
                           ProfileSums& mean_sums);

// Whether the page is larger than its box area.
bool has_margins(const PageLayout& layout);

// Draws the margins of a rendered page: white, then the colour bar (for the
// range the disks were coloured with), the profiles panel (this frame's
// profiles and the history's running mean); and the caption.
class PageDecorator {
 public:
  // Everything but the caption: all of it outside the box area, each part
  // clipped to its own rectangle, so that it may be drawn while the box is,
  // on another thread.
  void draw_margins(Image& page, const PageLayout& layout, const RenderStyle& style, const Frame& frame,
                    const DiskInstances& disks, HistoryState* history);
  // The caption, in its margin or over the box: once the box is in place
  // (its text is clipped to the page only, and a glyph may reach into the
  // box's first row).
  void draw_caption(Image& page, const PageLayout& layout, const RenderStyle& style, const Frame& frame);
  Fonts& fonts() { return fonts_; }

 private:
  void draw_colorbar(Image& page, const PageLayout& layout, const RenderStyle& style, std::array<double, 2> range);
  void draw_panel(Image& page, const PageLayout& layout, const RenderStyle& style, const Frame& frame,
                  HistoryState* history);
  // The fixed part's runs of ink (after it is drawn), and the fixed part
  // painted into the page with its top-left corner at (x, y).
  void find_ink();
  void paint_panel(Image& page, int x, int y) const;
  Fonts fonts_;
  Image bar_, panel_;            // the parts that change only with their key, drawn once
  // The panel's pixels that are not white, as runs [first, end) of each row:
  // row y's are ink_[ink_row_[y]] to ink_[ink_row_[y + 1] - 1].
  std::vector<std::pair<int, int>> ink_;
  std::vector<std::size_t> ink_row_;
  std::string bar_key_, panel_key_;
  ProfileSums frame_sums_, mean_sums_;
};

}  // namespace granmovie::render::detail
