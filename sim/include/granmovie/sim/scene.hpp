#pragma once
// A scene's physics: everything the simulation needs, as plain validated data
// (nothing about pictures or files: those belong to the scene file's other
// owners, see granmovie::scene). The TOML loader fills it; the simulation only
// reads it. Units: SI lengths (m) and times (s); masses in units of the
// lightest species unless given; temperatures in mass-unit (m/s)^2,
// T = m <|v|^2> / 2 per particle in 2D.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace granmovie::sim {

struct SpeciesSpec {
  std::string name;
  double radius = 0;              // m
  std::int64_t count = 0;
  std::optional<double> mass;     // mass units; default (radius / smallest radius)^mass_exponent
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
  double width = 0, height = 0;  // m; the periodic box
  std::vector<SpeciesSpec> species;

  double restitution = 1.0;
  double mass_exponent = 3.0;
  double tc = 0.0;               // s; TC model (elastic while a partner's last collision is < tc ago)

  std::vector<ReservoirSpec> reservoirs;

  std::uint64_t seed = 1;
  double initial_temperature = 1.0;

  double warmup = 0.0;     // s of simulated time before frames and samples
  double duration = 1.0;   // s recorded after the warm-up

  std::optional<double> frame_interval;   // s
  std::optional<ProfileSpec> profiles;
  std::optional<double> series_interval;  // s

  // Derived quantities, computed from the fields above.
  std::int64_t particle_count() const;
  double largest_radius() const;
  double smallest_radius() const;
  double species_mass(std::size_t k) const;
  double area_fraction() const;
  double collision_band(std::size_t reservoir) const;
  double end_time() const { return warmup + duration; }
};

}  // namespace granmovie::sim
