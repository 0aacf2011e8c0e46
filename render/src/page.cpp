#include "page.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

#include "granmovie/render/overlay.hpp"
#include "history_state.hpp"

namespace granmovie::render::detail {
namespace {

constexpr Rgb ink{0, 0, 0};
constexpr Rgb white{255, 255, 255};
// The panel's axis names; each plot is at least as wide as its name.
constexpr const char* density_name = "density (1 = uniform)";
constexpr const char* temperature_name = "temperature (mass-unit (m/s)²)";
constexpr const char* tau_name = "τ = T / T1 (coldest reservoir)";

// One row of the rectangle pixel by pixel, the others copied from it: the
// margins are filled every frame, and beside a 1024 px box the profiles
// panel's is some 0.7 Mpx.
void fill(Image& image, Rect r, Rgb c) {
  const int x0 = std::max(0, r.x), x1 = std::min(image.width, r.x + r.width);
  const int y0 = std::max(0, r.y), y1 = std::min(image.height, r.y + r.height);
  if (x0 >= x1 || y0 >= y1) return;
  for (int x = x0; x < x1; ++x) {
    std::uint8_t* p = image.pixel(x, y0);
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = 255;
  }
  for (int y = y0 + 1; y < y1; ++y) std::memcpy(image.pixel(x0, y), image.pixel(x0, y0), static_cast<std::size_t>(x1 - x0) * 4);
}

// Colour c with coverage a (0..1] over the pixel at p, in 8-bit fixed point
// (the page's curves are some 30,000 such pixels a frame).
inline void blend_pixel(std::uint8_t* p, Rgb c, double a) {
  const int over = static_cast<int>(std::min(a, 1.0) * 256 + 0.5), under = 256 - over;
  p[0] = static_cast<std::uint8_t>((p[0] * under + c.r * over + 128) >> 8);
  p[1] = static_cast<std::uint8_t>((p[1] * under + c.g * over + 128) >> 8);
  p[2] = static_cast<std::uint8_t>((p[2] * under + c.b * over + 128) >> 8);
}

// Blends colour c with coverage a (0..1) over pixel (x, y), if inside `clip`.
void blend(Image& image, const Rect& clip, int x, int y, Rgb c, double a) {
  if (a <= 0 || x < clip.x || y < clip.y || x >= clip.x + clip.width || y >= clip.y + clip.height) return;
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  blend_pixel(image.pixel(x, y), c, a);
}

// Text turned a quarter turn anticlockwise (reading upwards), its top-left
// corner at (x, y) of the turned block, which is line_height wide.
void draw_upright(Image& image, const Font& font, int x, int y, const std::string& text, Rgb color) {
  const int w = font.text_width(text), h = font.line_height();
  Image flat(std::max(1, w), std::max(1, h), white);
  font.draw(flat, 0, 0, text, color);
  for (int ty = 0; ty < flat.height; ++ty)
    for (int tx = 0; tx < flat.width; ++tx) {
      const int ox = x + ty, oy = y + (flat.width - 1 - tx);
      if (ox < 0 || oy < 0 || ox >= image.width || oy >= image.height) continue;
      const std::uint8_t* s = flat.pixel(tx, ty);
      std::uint8_t* d = image.pixel(ox, oy);
      // Darken: the text's ink over whatever is there (white margins).
      for (int k = 0; k < 3; ++k) d[k] = std::min(d[k], s[k]);
    }
}

// Decimals that write `step` exactly (at most 6).
int decimals_for(double step) {
  for (int d = 0; d < 6; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) return d;
  }
  return 6;
}

// A tick label: fixed notation with the step's decimals, or for very large
// or small values a short scientific form ("2.5e-5", "1e6").
std::string tick_label(double v, int decimals) {
  if (v == 0) return "0";
  char text[32];
  if (std::abs(v) >= 1e5 || std::abs(v) < 1e-3) {
    std::snprintf(text, sizeof text, "%.2g", v);
    std::string s = text;
    const auto e = s.find('e');
    if (e == std::string::npos) return s;
    std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
    const bool negative = !exponent.empty() && exponent[0] == '-';
    exponent.erase(0, exponent.find_first_not_of("+-"));
    exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
    return mantissa + "e" + (negative ? "-" : "") + exponent;
  }
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

int floor_of_nonnegative(double v) { return static_cast<int>(v); }
int ceil_of_nonnegative(double v) {
  const int t = static_cast<int>(v);
  return t + (t < v);
}

// A curve x(y) through points of increasing y (px), each row drawn once as
// a horizontal span of the line's width with anti-aliased ends: curves of
// the panel are functions of height, so rows are what they are made of.
void draw_curve(Image& image, const Rect& clip, const std::vector<std::array<double, 2>>& points, double width, Rgb c) {
  const double half = 0.5 * width;
  // The clip within the image, checked once a row rather than once a pixel.
  const int left = std::max(clip.x, 0), right = std::min(clip.x + clip.width, image.width);
  const int top = std::max(clip.y, 0), bottom = std::min(clip.y + clip.height, image.height);
  if (left >= right || top >= bottom) return;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    // Plain names, not structured bindings: clang before 16 cannot capture those in a lambda.
    const double x0 = points[k][0], y0 = points[k][1];
    const double x1 = points[k + 1][0], y1 = points[k + 1][1];
    if (!std::isfinite(x0) || !std::isfinite(x1) || !(y1 > y0)) continue;
    const auto x_at = [&](double y) { return x0 + (x1 - x0) * std::clamp((y - y0) / (y1 - y0), 0.0, 1.0); };
    int row = std::max(static_cast<int>(std::ceil(y0 - 0.5)), top);
    // A row's bottom edge is the next row's top: one x_at a row.
    for (double a = x_at(row); row + 0.5 < y1 && row < bottom; ++row) {
      const double b = x_at(row + 1.0);
      const double lo = std::min(a, b) - half, hi = std::max(a, b) + half;
      a = b;
      // The span's pixels, from its ends clamped to the clip: there they are
      // not negative, and floor and ceil are casts (std::floor and std::ceil
      // are calls where the library does not assume SSE4.1, four a row).
      const double lo_in = std::clamp(lo, static_cast<double>(left), static_cast<double>(right));
      const double hi_in = std::clamp(hi, static_cast<double>(left), static_cast<double>(right));
      const int first = floor_of_nonnegative(lo_in), end = ceil_of_nonnegative(hi_in);
      if (first >= end) continue;
      // Pixels wholly inside [lo, hi] take the colour itself (what blending
      // at coverage 1 gives, exactly); only the two ends are blended.
      const int solid_first = std::clamp(ceil_of_nonnegative(lo_in), first, end);
      const int solid_end = std::clamp(floor_of_nonnegative(hi_in), solid_first, end);
      std::uint8_t* p = image.pixel(first, row);
      const auto partial = [&](int x) {
        const double coverage = std::min(hi, x + 1.0) - std::max(lo, static_cast<double>(x));
        if (coverage > 0) blend_pixel(p, c, coverage);
      };
      int x = first;
      for (; x < solid_first; ++x, p += 4) partial(x);
      for (; x < solid_end; ++x, p += 4) {
        p[0] = c.r;
        p[1] = c.g;
        p[2] = c.b;
      }
      for (; x < end; ++x, p += 4) partial(x);
    }
  }
}

std::string number_key(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g,", v);
  return text;
}

}  // namespace

const Font& Fonts::at(int pixel_size) {
  auto& font = fonts_[pixel_size];
  if (!font) font = std::make_unique<Font>(default_font_path(), pixel_size);
  return *font;
}

PageLayout page_layout(const RenderStyle& style, Fonts& fonts) {
  PageLayout p;
  const int w = style.width, h = style.height;
  p.font_px = std::max(12, h / 32);
  p.small_px = std::max(10, p.font_px * 3 / 4);
  const bool caption = style.overlay != Overlay::None && style.overlay_position == OverlayPosition::Margin;
  const bool bar = style.shows_colorbar(), panel = style.layout == Layout::FrameAndProfiles;
  if (!caption && !bar && !panel) {  // the frame alone (no font needed)
    p.width = w;
    p.height = h;
    p.box = {0, 0, w, h};
    return p;
  }
  const Font& big = fonts.at(p.font_px);
  const Font& small = fonts.at(p.small_px);
  const int pad = std::max(4, p.font_px / 2), tick = std::max(3, p.font_px / 4);
  const int top = caption ? big.line_height() + big.line_height() / 3 : 0;
  if (caption) p.caption = {0, 0, 0, top};
  p.box = {0, top, w, h};
  int x = w;
  if (bar) {
    const int bar_w = std::max(8, p.font_px * 3 / 4);
    const int width = pad + bar_w + tick + pad / 2 + small.text_width("0.0025") + pad + small.line_height() + pad;
    p.colorbar = {x, top, width, h};
    // The gradient leaves half a label's height at each end, for the end ticks' labels.
    const int inset = std::min(small.line_height() / 2 + 1, std::max(0, (h - 2) / 2));
    p.bar = {x + pad, top + inset, bar_w, std::max(1, h - 2 * inset)};
    x += width;
  }
  int bottom = 0;
  if (panel) {
    const int plots = style.panel == Panel::DensityAndTemperature ? 2 : 1;
    const int gutter = pad + small.line_height() + pad / 2 + small.text_width("000") + pad / 2 + tick;
    int plot_w = std::max({64, h * 3 / 8, small.text_width(density_name) + pad});
    if (plots == 2)
      plot_w = std::max(plot_w, small.text_width(style.panel_temperature_unit ? tau_name : temperature_name) + pad);
    const int sub = gutter + plot_w + pad;
    bottom = 3 * small.line_height() + pad;
    p.panel = {x, top, plots * sub, h + bottom};
    for (int q = 0; q < plots; ++q) p.plots.push_back({x + q * sub + gutter, top, plot_w, h});
    x += plots * sub;
  }
  p.width = x;
  p.height = top + h + bottom;
  if (caption) p.caption.width = p.width;
  return p;
}

double nice_ceiling(double v) {
  if (!(v > 0) || !std::isfinite(v)) return 1;
  const double power = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * power >= v * (1 - 1e-12)) return m * power;
  return 10 * power;
}

std::vector<Tick> axis_ticks(std::array<double, 2> range, ColorScale scale) {
  std::vector<Tick> ticks;
  const double lo = range[0], hi = range[1];
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  if (scale == ColorScale::Log && lo > 0) {
    const double decades = std::log10(hi / lo);
    const std::vector<double> multiples = decades <= 2 ? std::vector<double>{1, 2, 5} : std::vector<double>{1};
    const int step = decades > 8 ? static_cast<int>(std::ceil(decades / 6)) : 1;
    for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); e += step)
      for (double m : multiples) {
        const double v = m * std::pow(10.0, e);
        if (v < lo * (1 - 1e-9) || v > hi * (1 + 1e-9)) continue;
        const double position = std::log(v / lo) / std::log(hi / lo);
        ticks.push_back({v, position, tick_label(v, decimals_for(v))});
      }
    return ticks;
  }
  const double raw = (hi - lo) / 5, power = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / power;
  const double step = (f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10) * power;
  const int decimals = decimals_for(step);
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; ++k) {
    const double v = k * step == 0 ? 0.0 : k * step;
    ticks.push_back({v, (v - lo) / (hi - lo), tick_label(v, decimals)});
  }
  return ticks;
}

double plot_x(const Rect& plot, double value, double axis_max) {
  return plot.x + std::clamp(value / axis_max, 0.0, 1.0) * plot.width;
}
double plot_y(const Rect& plot, double z_over_a, double z_max) { return plot.y + plot.height * (1 - z_over_a / z_max); }

Rgb species_curve_color(std::size_t k) { return label_color(static_cast<long long>(k)); }

PanelAxes take_in_profiles(const Frame& frame, const RenderStyle& style, HistoryState* history, ProfileSums& frame_sums,
                           ProfileSums& mean_sums) {
  const int bins = std::max(1, style.profile_bins);
  frame_profiles(frame, bins, frame_sums);
  if (history) {
    if (history->sums.bins != bins || history->sums.species != frame_sums.species)
      history->sums.clear(frame_sums.species, bins);
    if (!history->is_repeat(frame) && frame.time >= style.panel_mean_from) history->sums.add(frame_sums);
    mean_sums = history->sums.frames > 0 ? history->sums : frame_sums;  // before panel_mean_from: this frame
  } else {
    mean_sums = frame_sums;
  }
  // The axes follow the running mean (this frame's curves, noisier, may
  // leave the plot: they are clipped), with 25 % of headroom.
  double density = 0, temperature = 0;
  for (int k = 0; k < mean_sums.species; ++k)
    for (int b = 0; b < mean_sums.bins; ++b) {
      density = std::max(density, mean_sums.density(k, b));
      const double t = mean_sums.temperature(k, b) / style.panel_temperature_unit.value_or(1.0);
      if (std::isfinite(t)) temperature = std::max(temperature, t);
    }
  PanelAxes axes{nice_ceiling(1.05 * density), nice_ceiling(1.05 * temperature)};
  if (history) {
    history->density_axis = axes.density = std::max(history->density_axis, axes.density);
    history->temperature_axis = axes.temperature = std::max(history->temperature_axis, axes.temperature);
  }
  return axes;
}

bool has_margins(const PageLayout& layout) { return layout.width != layout.box.width || layout.height != layout.box.height; }

void PageDecorator::draw_margins(Image& page, const PageLayout& layout, const RenderStyle& style, const Frame& frame,
                                 const DiskInstances& disks, HistoryState* history) {
  if (!has_margins(layout)) return;
  // The margins, white: above the box, beside it, below it; but not where the
  // colour bar (beside the box) and the panel (beside it and below) are
  // drawn, as images of their whole areas.
  const int beside_end = !layout.colorbar.empty() ? layout.colorbar.x : !layout.panel.empty() ? layout.panel.x : layout.width;
  const int below_end = !layout.panel.empty() ? layout.panel.x : layout.width;
  fill(page, {0, 0, layout.width, layout.box.y}, white);
  fill(page, {layout.box.width, layout.box.y, beside_end - layout.box.width, layout.box.height}, white);
  fill(page, {0, layout.box.y + layout.box.height, below_end, layout.height - layout.box.y - layout.box.height}, white);
  if (!layout.colorbar.empty()) draw_colorbar(page, layout, style, disks.range);
  if (!layout.panel.empty()) draw_panel(page, layout, style, frame, history);
}

void PageDecorator::draw_colorbar(Image& page, const PageLayout& layout, const RenderStyle& style,
                                  std::array<double, 2> range) {
  const Rect area = layout.colorbar;
  const std::string key = number_key(range[0]) + number_key(range[1]) + std::to_string(static_cast<int>(style.colormap)) +
                          std::to_string(static_cast<int>(style.color_scale())) + std::to_string(static_cast<int>(style.color_by)) +
                          number_key(area.width) + number_key(area.height);
  if (key != bar_key_) {
    bar_key_.clear();  // set once the bar is drawn whole, as the panel's
    bar_ = Image(area.width, area.height, white);
    const Font& small = fonts_.at(layout.small_px);
    const Rect bar{layout.bar.x - area.x, layout.bar.y - area.y, layout.bar.width, layout.bar.height};
    // The gradient: the colour of the value at each row's centre.
    for (int row = 0; row < bar.height; ++row) {
      const double t = 1 - (row + 0.5) / bar.height;
      fill(bar_, {bar.x, bar.y + row, bar.width, 1}, colormap_color(style.colormap, t));
    }
    const Rect all{0, 0, area.width, area.height};
    for (int x = bar.x - 1; x <= bar.x + bar.width; ++x) {
      blend(bar_, all, x, bar.y - 1, ink, 1);
      blend(bar_, all, x, bar.y + bar.height, ink, 1);
    }
    for (int y = bar.y - 1; y <= bar.y + bar.height; ++y) {
      blend(bar_, all, bar.x - 1, y, ink, 1);
      blend(bar_, all, bar.x + bar.width, y, ink, 1);
    }
    const int tick = std::max(3, layout.font_px / 4), pad = std::max(4, layout.font_px / 2);
    for (const Tick& t : axis_ticks(range, style.color_scale())) {
      // The row whose centre is at the tick's value.
      const int row = static_cast<int>(std::floor(bar.y + bar.height * (1 - t.position)));
      for (int x = bar.x + bar.width; x < bar.x + bar.width + tick; ++x) blend(bar_, all, x, std::min(row, bar.y + bar.height - 1), ink, 1);
      small.draw(bar_, bar.x + bar.width + tick + pad / 2, row - small.line_height() / 2, t.label, ink);
    }
    const std::string name = quantity_label(style.color_by);
    const int name_h = small.text_width(name);
    draw_upright(bar_, small, area.width - pad - small.line_height(), std::max(0, (area.height - name_h) / 2), name, ink);
    bar_key_ = key;
  }
  blit(page, bar_, area.x, area.y);
}

void PageDecorator::find_ink() {
  ink_.clear();
  ink_row_.assign(1, 0);
  for (int y = 0; y < panel_.height; ++y) {
    const std::uint8_t* row = panel_.pixel(0, y);
    const auto is_white = [row](int x) { return row[4 * x] == 255 && row[4 * x + 1] == 255 && row[4 * x + 2] == 255; };
    for (int x = 0; x < panel_.width;) {
      if (is_white(x)) {
        ++x;
        continue;
      }
      const int first = x;
      while (x < panel_.width && !is_white(x)) ++x;
      ink_.emplace_back(first, x);
    }
    ink_row_.push_back(ink_.size());
  }
}

void PageDecorator::paint_panel(Image& page, int x, int y) const {
  // White, which is every byte 255 (alpha too), set at once, and the ink
  // copied over it: most of the panel is white, and a copy of all of it read
  // 4.7 MB a frame beside a 1024 px box.
  static_assert(white.r == 255 && white.g == 255 && white.b == 255);
  const int x0 = std::max(0, -x), x1 = std::min(panel_.width, page.width - x);
  if (x0 >= x1) return;
  for (int row = std::max(0, -y); row < std::min(panel_.height, page.height - y); ++row) {
    std::memset(page.pixel(x + x0, y + row), 255, static_cast<std::size_t>(x1 - x0) * 4);
    for (std::size_t k = ink_row_[static_cast<std::size_t>(row)]; k < ink_row_[static_cast<std::size_t>(row) + 1]; ++k) {
      const int first = std::max(ink_[k].first, x0), end = std::min(ink_[k].second, x1);
      if (first < end) std::memcpy(page.pixel(x + first, y + row), panel_.pixel(first, row), static_cast<std::size_t>(end - first) * 4);
    }
  }
}

void PageDecorator::draw_panel(Image& page, const PageLayout& layout, const RenderStyle& style, const Frame& frame,
                               HistoryState* history) {
  const PanelAxes axes = take_in_profiles(frame, style, history, frame_sums_, mean_sums_);
  double largest = 0;
  for (double a : frame.species_radius) largest = std::max(largest, a);
  const double z_max = frame.box[1] / largest;
  const Rect area = layout.panel;
  std::string key = number_key(axes.density) + number_key(axes.temperature) + number_key(z_max) +
                    number_key(area.width) + number_key(area.height) + std::to_string(static_cast<int>(style.panel)) +
                    to_string(style.reservoir_color) + (style.panel_temperature_unit ? "tau" : "T");
  for (double z : frame.reservoir_z) key += number_key(z / largest);
  for (std::size_t k = 0; k < frame.species_radius.size(); ++k)
    key += (k < style.species_name.size() ? style.species_name[k] : "species " + std::to_string(k)) + "|";
  const Font& small = fonts_.at(layout.small_px);
  const int tick = std::max(3, layout.font_px / 4), pad = std::max(4, layout.font_px / 2);
  const int line = small.line_height();
  if (key != panel_key_) {
    panel_key_.clear();  // set once the part is drawn whole (a glyph's error may stop it)
    panel_ = Image(area.width, area.height, white);
    const Rect all{0, 0, area.width, area.height};
    for (std::size_t q = 0; q < layout.plots.size(); ++q) {
      const Rect plot{layout.plots[q].x - area.x, layout.plots[q].y - area.y, layout.plots[q].width, layout.plots[q].height};
      const bool density = q == 0;
      const double axis = density ? axes.density : axes.temperature;
      // Axes: left and bottom, outside the plot.
      for (int y = plot.y; y <= plot.y + plot.height; ++y) blend(panel_, all, plot.x - 1, y, ink, 1);
      for (int x = plot.x - 1; x < plot.x + plot.width; ++x) blend(panel_, all, x, plot.y + plot.height, ink, 1);
      // The reservoir lines' heights, dashed.
      for (double z : frame.reservoir_z) {
        const int y = static_cast<int>(std::floor(plot_y(plot, z / largest, z_max)));
        for (int x = plot.x; x < plot.x + plot.width; ++x)
          if ((x - plot.x) % 8 < 5) blend(panel_, all, x, y, style.reservoir_color, 0.6);
      }
      for (const Tick& t : axis_ticks({0, z_max}, ColorScale::Linear)) {
        const int y = std::min(static_cast<int>(std::floor(plot_y(plot, t.value, z_max))), plot.y + plot.height - 1);
        for (int x = plot.x - 1 - tick; x < plot.x - 1; ++x) blend(panel_, all, x, y, ink, 1);
        small.draw(panel_, plot.x - 1 - tick - pad / 4 - small.text_width(t.label), y - line / 2, t.label, ink);
      }
      for (const Tick& t : axis_ticks({0, axis}, ColorScale::Linear)) {
        const int x = std::min(static_cast<int>(std::floor(plot_x(plot, t.value, axis))), plot.x + plot.width - 1);
        for (int y = plot.y + plot.height + 1; y <= plot.y + plot.height + tick; ++y) blend(panel_, all, x, y, ink, 1);
        small.draw(panel_, x - small.text_width(t.label) / 2, plot.y + plot.height + tick, t.label, ink);
      }
      const std::string name = density ? density_name : style.panel_temperature_unit ? tau_name : temperature_name;
      small.draw(panel_, plot.x + (plot.width - small.text_width(name)) / 2, plot.y + plot.height + tick + line, name, ink);
      if (q == 0) {
        const std::string z_name = "Z = z / largest radius";
        draw_upright(panel_, small, plot.x - 1 - tick - pad / 4 - small.text_width("000") - pad / 2 - line,
                     plot.y + (plot.height - small.text_width(z_name)) / 2, z_name, ink);
      }
    }
    // The legend: each species' colour and name; thick lines are the running
    // mean, thin ones this frame.
    int x = layout.plots.front().x - area.x;
    const int y = layout.plots.front().height + tick + 2 * line;
    std::vector<std::string> items;
    for (std::size_t k = 0; k < frame.species_radius.size(); ++k)
      items.push_back(k < style.species_name.size() ? style.species_name[k] : "species " + std::to_string(k));
    for (std::size_t k = 0; k <= items.size(); ++k) {
      const std::string text = k < items.size() ? items[k] : "thick: mean of the frames so far, thin: this frame";
      const int swatch = k < items.size() ? line : 0;
      if (x + swatch + small.text_width(text) > area.width) break;
      if (k < items.size())
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = 0; dx < swatch - pad / 2; ++dx) blend(panel_, all, x + dx, y + line / 2 + dy, species_curve_color(k), 1);
      small.draw(panel_, x + swatch, y, text, ink);
      x += swatch + small.text_width(text) + pad;
    }
    find_ink();
    panel_key_ = key;
  }
  paint_panel(page, area.x, area.y);
  // The curves: this frame's (thin, light) under the running mean (thick).
  const double line_px = std::max(1.0, layout.font_px / 16.0);
  for (std::size_t q = 0; q < layout.plots.size(); ++q) {
    const Rect& plot = layout.plots[q];
    const double axis = q == 0 ? axes.density : axes.temperature;
    for (const ProfileSums* sums : {&frame_sums_, &mean_sums_}) {
      const bool mean = sums == &mean_sums_;
      for (int k = 0; k < sums->species; ++k) {
        std::vector<std::array<double, 2>> points;
        for (int b = sums->bins - 1; b >= 0; --b) {  // top to bottom: y increasing
          const double value =
              q == 0 ? sums->density(k, b) : sums->temperature(k, b) / style.panel_temperature_unit.value_or(1.0);
          const double z = (b + 0.5) / sums->bins * z_max;
          points.push_back({std::isfinite(value) ? plot_x(plot, value, axis) : value, plot_y(plot, z, z_max)});
        }
        const Rgb c = species_curve_color(static_cast<std::size_t>(k));
        const Rgb light{static_cast<std::uint8_t>((c.r + 2 * 255) / 3), static_cast<std::uint8_t>((c.g + 2 * 255) / 3),
                        static_cast<std::uint8_t>((c.b + 2 * 255) / 3)};
        draw_curve(page, plot, points, mean ? 2.5 * line_px : line_px, mean ? c : light);
      }
    }
  }
}

void PageDecorator::draw_caption(Image& page, const PageLayout& layout, const RenderStyle& style, const Frame& frame) {
  if (style.overlay == Overlay::None) return;
  const std::string text = overlay_text(style.overlay, frame.time, style.title);
  if (text.empty()) return;
  const Font& font = fonts_.at(layout.font_px);
  const int margin = font.line_height() / 3;
  if (style.overlay_position == OverlayPosition::Margin) {
    font.draw(page, layout.caption.x + margin, layout.caption.y + margin / 2, text, ink);
    return;
  }
  // On a plate in a corner of the box, as movie overlays always were at the top left.
  const Rect& box = layout.box;
  const int w = std::min(font.text_width(text) + 2 * margin, box.width), h = std::min(font.line_height() + margin, box.height);
  const bool right = style.overlay_position == OverlayPosition::TopRight || style.overlay_position == OverlayPosition::BottomRight;
  const bool bottom = style.overlay_position == OverlayPosition::BottomLeft || style.overlay_position == OverlayPosition::BottomRight;
  const Rect plate{box.x + (right ? box.width - w : 0), box.y + (bottom ? box.height - h : 0), w, h};
  const double opacity = std::clamp(style.overlay_opacity, 0.0, 1.0);
  if (opacity >= 1) {
    fill(page, plate, white);
  } else {
    for (int y = plate.y; y < plate.y + plate.height; ++y)
      for (int x = plate.x; x < plate.x + plate.width; ++x) blend(page, plate, x, y, white, opacity);
  }
  font.draw(page, plate.x + margin, plate.y + margin / 2, text, ink);
}

}  // namespace granmovie::render::detail
