#pragma once
// The choices of a picture's look that are named in scene files, each with
// its list of names (what the scene loader validates against and quotes in
// its messages), and the colormaps.
//
// Colour by a property: each disk gets the colour of a colormap at its value
// of a quantity (speed, kinetic energy, local area fraction, the size of its
// cluster), mapped linearly (or logarithmically) from a range [lo, hi] to the
// colormap's ends; values outside the range get the end colours.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "granmovie/render/rgb.hpp"

namespace granmovie::render {

// What a disk's colour shows. Species: its species' colour (the default).
// AngularVelocity and RotationalEnergy (I w^2 / 2): rough disks only.
enum class ColorBy { Species, Speed, KineticEnergy, LocalAreaFraction, Cluster, AngularVelocity, RotationalEnergy };
// matplotlib's viridis, magma and cividis (the published 256-entry tables);
// gray: black to white, linear in the 8-bit level; RdBu: matplotlib's
// diverging red-white-blue (the default for angular velocity).
enum class Colormap { Viridis, Magma, Cividis, Gray, RdBu };
// How a value maps onto the colormap between lo and hi.
enum class ColorScale { Linear, Log };
// Clusters coloured by their size (through the colormap), or each by a
// label that stays with it from frame to frame.
enum class ClusterColors { Size, Label };
// What an image holds: the frame alone, or the frame and the profiles panel.
enum class Layout { Frame, FrameAndProfiles };
// The profiles panel: density alone, or density and temperature.
enum class Panel { Density, DensityAndTemperature };
// Where the time and title are set: in a margin above the box, or over the
// box in one of its corners (on a plate of overlay_opacity).
enum class OverlayPosition { Margin, TopLeft, TopRight, BottomLeft, BottomRight };

// The names of each choice, in the order of the enum's values.
const std::vector<std::string>& color_by_names();      // "species", "speed", "kinetic_energy", "local_area_fraction", "cluster", "angular_velocity", "rotational_energy"
const std::vector<std::string>& colormap_names();      // "viridis", "magma", "cividis", "gray", "RdBu"
const std::vector<std::string>& color_scale_names();   // "linear", "log"
const std::vector<std::string>& cluster_colors_names();  // "size", "label"
const std::vector<std::string>& layout_names();        // "frame", "frame+profiles"
const std::vector<std::string>& panel_names();         // "density", "density+temperature"
const std::vector<std::string>& overlay_position_names();  // "margin", "top-left", "top-right", "bottom-left", "bottom-right"

// The enum value of a name in `names`, or nothing.
template <class Enum>
std::optional<Enum> parse_choice(std::string_view name, const std::vector<std::string>& names) {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<Enum>(k);
  return std::nullopt;
}
// "\"a\", \"b\" or \"c\"", for messages.
std::string quoted_list(const std::vector<std::string>& names);

// The colormap's colour at t in [0, 1] (clamped; NaN gets the low end). As
// matplotlib does, t picks entry floor(256 t) of the table (the last at
// t = 1), and each channel becomes 8 bits as matplotlib makes them
// (bytes=True: floor(255 v)), so the colours are the same as its pictures'.
Rgb colormap_color(Colormap map, double t);

// The quantity a mode shows and its unit, as the colour bar is labelled:
// "speed (m/s)", "kinetic energy (mass-unit (m/s)²)", "local area fraction",
// "cluster size (disks)".
std::string quantity_label(ColorBy by);

// A cluster label's colour: matplotlib's tab10 without its grey, label modulo 9.
Rgb label_color(long long label);
// Disks in no cluster (alone), in cluster_colors = "label".
inline constexpr Rgb unclustered_color{200, 200, 200};

}  // namespace granmovie::render
