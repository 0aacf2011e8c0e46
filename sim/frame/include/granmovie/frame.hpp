#pragma once
// Frame: the plain value that crosses from the simulation (or a stored run) to
// the renderer, and the only thing that does. Geometry only: how it is drawn
// (colours, title, overlays) is the renderer's style, not the frame's.

#include <array>
#include <cstdint>
#include <vector>

namespace granmovie {

struct Frame {
  double time = 0;                                  // s, simulated time
  std::array<double, 2> box{0, 0};                  // width, height (m); periodic but along walled sides (walls)
  std::vector<std::array<double, 2>> position;      // m; x, z in [0, width) x [0, height)
  std::vector<std::array<double, 2>> velocity;      // m/s; empty, or one per disk
  std::vector<std::int32_t> species;                // per disk: an index into species_radius
  std::vector<double> species_radius;               // m, per species
  // Mass units, per species (the scene's masses): what kinetic energies and
  // temperatures drawn from a frame need. Empty in frames that carry none.
  std::vector<double> species_mass;
  // Per disk, in scenes whose species spread their radii: each disk's own
  // radius (m) and mass (mass units). Empty: every disk has its species'.
  std::vector<double> disk_radius, disk_mass;
  std::vector<double> reservoir_z;                  // m, heights of the heat-reservoir lines
  // Rough disks that spin (empty for smooth ones): per disk the angular
  // velocity (rad/s, counter-clockwise) and orientation (rad, in [0, 2 pi));
  // per species q in I = q m a^2.
  std::vector<double> angular_velocity;
  std::vector<double> orientation;
  std::vector<double> species_inertia;

  // The walls at the frame's time, in the order bottom, top, left, right.
  // Empty for a periodic box; otherwise four entries, present ones for the
  // sides that have walls. A wall's surface is `offset` (m) inside its box
  // edge (a vibrating wall moves); a thermal wall is drawn apart.
  struct Wall {
    bool present = false;
    double offset = 0;   // m, along the inward normal
    bool thermal = false;
    bool moving = false;
  };
  std::vector<Wall> walls;

  std::size_t size() const { return position.size(); }
  double radius(std::size_t i) const {
    return disk_radius.empty() ? species_radius[static_cast<std::size_t>(species[i])] : disk_radius[i];
  }
  // Of a frame that carries masses (species_mass not empty).
  double mass(std::size_t i) const {
    return disk_mass.empty() ? species_mass[static_cast<std::size_t>(species[i])] : disk_mass[i];
  }
  // m, over the disks drawn (every species' radius without a spread).
  double largest_radius() const {
    double a = 0;
    for (const double r : disk_radius.empty() ? species_radius : disk_radius) a = a > r ? a : r;
    return a;
  }
  double smallest_radius() const {
    const auto& radii = disk_radius.empty() ? species_radius : disk_radius;
    double a = radii.empty() ? 0 : radii.front();
    for (const double r : radii) a = a < r ? a : r;
    return a;
  }
};

}  // namespace granmovie
