// Rough disks that spin: [collisions] tangential_restitution (beta) and
// friction (Walton's Coulomb coefficient mu), [[species]] inertia (q in
// I = q m a^2), [initial] rotational_temperature; [walls] tangential_restitution is read with the other wall
// keys (scene_walls.cpp). With beta = -1 (the default) and no friction the
// disks are smooth and the simulation keeps no angular state.
#include <algorithm>

#include "scene_tables.hpp"

namespace granmovie::scene {

void read_rotation_collisions(TableReader& r, sim::Scene& scene) {
  scene.tangential_restitution = r.number_or("tangential_restitution", -1.0,
                                             "a number in [-1, 1] (-1: smooth disks, 1: perfectly rough)",
                                             in_minus_one_one);
  scene.friction = r.number("friction", "a non-negative Coulomb coefficient", non_negative);
  if (!scene.friction || scene.tangential_restitution != -1.0) return;
  const bool rough_walls = std::any_of(scene.walls.begin(), scene.walls.end(), [](const auto& w) {
    return w && w->tangential_restitution && *w->tangential_restitution != -1.0;
  });
  if (!rough_walls)
    r.fail_at(r.node("friction"), "friction",
              "friction limits the tangential impulse of rough disks, and these are smooth "
              "(tangential_restitution = -1, the default): expected collisions.tangential_restitution in (-1, 1] "
              "with it (Walton's sticking value, e.g. 1), or no friction");
}

void read_species_inertia(TableReader& r, sim::SpeciesSpec& s) {
  s.inertia = r.number_or("inertia", 0.5, "a number in (0, 1] (q in I = q m a^2; 0.5: a uniform disk)",
                          [](double v) { return v > 0 && v <= 1; });
}

void read_initial_spin(TableReader& r, sim::Scene& scene) {
  scene.initial_rotational_temperature =
      r.number("rotational_temperature", "a non-negative temperature (mass units (m/s)^2; I w^2 on average)",
               non_negative);
}

}  // namespace granmovie::scene
