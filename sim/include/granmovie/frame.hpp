#pragma once
// Frame: the plain value that crosses from the simulation (or a stored run) to
// the renderer. Nothing else of the simulation is visible to render/.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace granmovie {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

struct Frame {
  double time = 0;                                  // s, simulated time
  std::array<double, 2> box{0, 0};                  // width, height (m); periodic in x and z
  std::vector<std::array<double, 2>> position;      // m; x, z in [0, width) x [0, height)
  std::vector<std::array<double, 2>> velocity;      // m/s; may be empty (the renderer ignores it)
  std::vector<std::int32_t> species;                // index into the species arrays, per disk
  std::vector<double> species_radius;               // m
  std::vector<Rgb> species_color;
  std::vector<double> reservoir_z;                  // m, heights of the heat-reservoir lines
  std::string title;

  std::size_t size() const { return position.size(); }
  double radius(std::size_t i) const { return species_radius[static_cast<std::size_t>(species[i])]; }
};

}  // namespace granmovie
