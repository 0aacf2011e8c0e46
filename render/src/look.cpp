#include "granmovie/render/look.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "colormap_tables.hpp"

namespace granmovie::render {

const std::vector<std::string>& color_by_names() {
  static const std::vector<std::string> names{"species", "speed", "kinetic_energy", "local_area_fraction", "cluster",
                                              "angular_velocity", "rotational_energy"};
  return names;
}
const std::vector<std::string>& colormap_names() {
  static const std::vector<std::string> names{"viridis", "magma", "cividis", "gray", "RdBu"};
  return names;
}
const std::vector<std::string>& color_scale_names() {
  static const std::vector<std::string> names{"linear", "log"};
  return names;
}
const std::vector<std::string>& cluster_colors_names() {
  static const std::vector<std::string> names{"size", "label"};
  return names;
}
const std::vector<std::string>& layout_names() {
  static const std::vector<std::string> names{"frame", "frame+profiles"};
  return names;
}
const std::vector<std::string>& panel_names() {
  static const std::vector<std::string> names{"density", "density+temperature"};
  return names;
}
const std::vector<std::string>& overlay_position_names() {
  static const std::vector<std::string> names{"margin", "top-left", "top-right", "bottom-left", "bottom-right"};
  return names;
}

std::string quoted_list(const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k > 0) list += k + 1 == names.size() ? " or " : ", ";
    list += "\"" + names[k] + "\"";
  }
  return list;
}

Rgb colormap_color(Colormap map, double t) {
  // As matplotlib's ListedColormap with N = 256: entry floor(256 t), the
  // last for t = 1; below the range (and NaN) the first.
  const double clamped = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
  const auto k = static_cast<std::size_t>(std::min(255.0, std::floor(256.0 * clamped)));
  if (map == Colormap::Gray) {
    const auto level = static_cast<std::uint8_t>(k);
    return {level, level, level};
  }
  const auto& table = map == Colormap::Magma     ? detail::magma_table
                      : map == Colormap::Cividis ? detail::cividis_table
                      : map == Colormap::RdBu    ? detail::rdbu_table
                                                 : detail::viridis_table;
  const auto byte = [](double v) { return static_cast<std::uint8_t>(std::clamp(std::floor(v * 255.0), 0.0, 255.0)); };
  return {byte(table[k][0]), byte(table[k][1]), byte(table[k][2])};
}

std::string quantity_label(ColorBy by) {
  switch (by) {
    case ColorBy::Species: return "species";
    case ColorBy::Speed: return "speed (m/s)";
    case ColorBy::KineticEnergy: return "kinetic energy (mass-unit (m/s)²)";
    case ColorBy::LocalAreaFraction: return "local area fraction";
    case ColorBy::Cluster: return "cluster size (disks)";
    case ColorBy::AngularVelocity: return "angular velocity (rad/s)";
    case ColorBy::RotationalEnergy: return "rotational energy (mass-unit (m/s)²)";
  }
  return {};
}

Rgb label_color(long long label) {
  // tab10 without its grey, which disks in no cluster are drawn in.
  static const Rgb tab9[9] = {{0x1f, 0x77, 0xb4}, {0xff, 0x7f, 0x0e}, {0x2c, 0xa0, 0x2c}, {0xd6, 0x27, 0x28},
                              {0x94, 0x67, 0xbd}, {0x8c, 0x56, 0x4b}, {0xe3, 0x77, 0xc2}, {0xbc, 0xbd, 0x22},
                              {0x17, 0xbe, 0xcf}};
  return tab9[static_cast<std::size_t>(((label % 9) + 9) % 9)];
}

}  // namespace granmovie::render
