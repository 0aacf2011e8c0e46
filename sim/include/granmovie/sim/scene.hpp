#pragma once
// A scene's physics: everything the simulation needs, as plain validated data
// (nothing about pictures or files: those belong to the scene file's other
// owners, see granmovie::scene). The TOML loader fills it; the simulation only
// reads it. Units: SI lengths (m) and times (s); masses in units of the
// lightest species unless given; temperatures in mass-unit (m/s)^2,
// T = m <|v|^2> / 2 per particle in 2D.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "granmovie/frame.hpp"

namespace granmovie::sim {

// How a species' radii spread ([[species]] radius_distribution): every disk
// the species' radius (the paper's species), or each disk's radius drawn from
// the seed, with mean `radius` and relative standard deviation `radius_spread`
// (radius_distribution.hpp has the laws, their cuts and closed forms).
enum class RadiusDistribution : std::uint8_t { Fixed, Uniform, Gaussian, Lognormal };

struct SpeciesSpec {
  std::string name;
  double radius = 0;              // m; with a spread, the mean of the parent law
  std::int64_t count = 0;
  // mass units; default (radius / smallest radius)^mass_exponent. With a
  // spread, the mass at the mean radius: a disk of radius a has
  // mass (a / radius)^mass_exponent times it.
  std::optional<double> mass;
  // m; x0, z0, x1, z1: the species is placed at random inside this rectangle
  // (an intruder at the bottom of a bed). Default: the whole box.
  std::optional<std::array<double, 4>> region = std::nullopt;  // (initialised: aggregates may leave it out)
  // q in I = q m a^2, in (0, 1]: 1/2 a uniform disk, 1 a ring. Read only
  // when the scene's disks are rough (Scene::has_rotation).
  double inertia = 0.5;
  // Last, so that positional initialisers of the fields above keep their meaning.
  RadiusDistribution radius_distribution = RadiusDistribution::Fixed;
  double radius_spread = 0;       // sigma_a / <a> of the parent law, in [0, 0.5]
  // Whether its disks' radii are drawn (a spread of 0 draws nothing).
  bool has_spread() const { return radius_distribution != RadiusDistribution::Fixed && radius_spread > 0; }
};

// What a side of the box is: periodic (the paper's box) or closed by walls.
enum class Boundary { Periodic, Walls };

// The walls, in the order of the run file's [M,4] series: floor (z = 0),
// ceiling (z = height), left (x = 0), right (x = width).
enum class WallSide : std::uint8_t { Bottom, Top, Left, Right };
inline constexpr std::size_t wall_sides = 4;

// One wall. Its surface moves along its inward normal: at the box edge plus
// A (1 + sin(2 pi f t + phase)) (t the simulated time from 0), so it stays
// inside the box, between 0 and 2A. A thermal wall (temperature set) does not
// move: a disk leaves it with its normal speed drawn from the flux Maxwellian
// and its tangential one from the Maxwellian at that temperature.
struct WallSpec {
  double restitution = 1.0;            // normal restitution of disk-wall contacts, v' - V = -r (v - V)
  double amplitude = 0.0;              // m
  double frequency = 0.0;              // Hz
  double phase = 0.0;                  // rad
  std::optional<double> temperature;   // mass-unit (m/s)^2; a thermal wall
  // beta_w of rough disks' contacts (rough_collision.hpp); default: the pairs'.
  std::optional<double> tangential_restitution = std::nullopt;  // (initialised: aggregates may leave it out)
  bool moving() const { return amplitude > 0 && frequency > 0; }
  bool thermal() const { return temperature.has_value(); }
  // m, how far the surface is inside the box edge at simulated time t.
  double offset(double t) const;
};

// A chosen initial state ([initial] state = CSV or run file), one entry per
// disk: positions in the box (m), velocities (m/s), species indices.
struct GivenState {
  std::vector<std::array<double, 2>> position, velocity;
  std::vector<std::int32_t> species;
  // Rough disks' spins (a run file of rough disks): angular velocity (rad/s)
  // and orientation (rad) per disk; empty when the state has none.
  std::vector<double> angular_velocity = {}, orientation = {};
};

// What Eq. (2) does with the sign of the redrawn speed.
enum class SignMode {
  Random,   // + or - with probability 1/2 each (the paper's default)
  Keep,     // always +: the particle goes on through the line
  Reverse,  // always -: the particle is turned back; the subsystems keep their numbers
};

struct ReservoirSpec {
  double z = 0;                    // m, height of the line, in [0, box height)
  double temperature = 1;          // mass-unit (m/s)^2
  SignMode sign = SignMode::Random;
  std::optional<double> collision_band;  // m; default: the largest radius; 0 = off
};

struct ProfileSpec {
  int bins = 80;
  double interval = 1e-3;  // s between samples
  int blocks = 16;         // blocks for the standard errors (block averaging)
};

struct Scene {
  double width = 0, height = 0;  // m; the box
  Boundary boundary_x = Boundary::Periodic, boundary_z = Boundary::Periodic;
  // One per side (WallSide order); set exactly for the sides that have walls.
  std::array<std::optional<WallSpec>, wall_sides> walls;
  std::array<double, 2> gravity{0, 0};  // m/s^2, (gx, gz); zero = none
  std::vector<SpeciesSpec> species;

  double restitution = 1.0;
  double mass_exponent = 3.0;
  double tc = 0.0;               // s; TC model (elastic while a partner's last collision is < tc ago)
  // Rough disks (rough_collision.hpp): beta in [-1, 1], -1 = smooth; the
  // Coulomb coefficient mu >= 0 (Walton), none = no limit.
  double tangential_restitution = -1.0;
  std::optional<double> friction;

  std::vector<ReservoirSpec> reservoirs;

  std::uint64_t seed = 1;
  double initial_temperature = 1.0;
  // Rough disks: <I w^2> of the initial spins (mass-unit (m/s)^2); default
  // the initial temperature (equipartition); 0 = no spin at the start.
  std::optional<double> initial_rotational_temperature;
  // Given positions and velocities instead of random ones (the species'
  // counts then match it); empty = random placement.
  std::optional<GivenState> initial_state;

  double warmup = 0.0;     // s of simulated time before frames and samples
  double duration = 1.0;   // s recorded after the warm-up

  std::optional<double> frame_interval;   // s
  std::optional<ProfileSpec> profiles;
  std::optional<double> series_interval;  // s

  // Derived quantities, computed from the fields above.
  std::int64_t particle_count() const;
  // Over the species' radii (with a spread, its mean): the paper's a_L and
  // the unit of the default masses.
  double largest_radius() const;
  double smallest_radius() const;
  // The largest and smallest radius any disk can have (the bounds of the
  // drawn radii; the species' radii without a spread): what the box must fit.
  double largest_disk_radius() const;
  double smallest_disk_radius() const;
  bool has_size_spread() const;
  double species_mass(std::size_t k) const;
  // A disk of species k and radius a (m): species_mass(k) without a spread.
  double disk_mass(std::size_t k, double a) const;
  // The disks' expected area over the box's: with a spread, from the mean
  // squared radius of the law as drawn (the drawn disks' own sum differs by
  // sampling noise, O(1 / sqrt(count)); drawn_area_fraction has it).
  double area_fraction() const;
  double collision_band(std::size_t reservoir) const;
  double end_time() const { return warmup + duration; }
  bool has_walls() const { return boundary_x == Boundary::Walls || boundary_z == Boundary::Walls; }
  bool has_gravity() const { return gravity[0] != 0 || gravity[1] != 0; }
  // Whether disks spin: a pair or wall contact with beta != -1. Otherwise no
  // angular state exists at all.
  bool has_rotation() const;
  // The walls as a frame at simulated time t shows them (empty without walls).
  std::vector<Frame::Wall> frame_walls(double t) const;
};

}  // namespace granmovie::sim
