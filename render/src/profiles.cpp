#include "profiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace granmovie::render::detail {

void ProfileSums::clear(int species_count, int bin_count) {
  species = species_count;
  bins = bin_count;
  frames = 0;
  const auto cells = static_cast<std::size_t>(species) * static_cast<std::size_t>(bins);
  count.assign(cells, 0.0);
  energy.assign(cells, 0.0);
  total.assign(static_cast<std::size_t>(species), 0.0);
}

void ProfileSums::add(const ProfileSums& f) {
  if (f.species != species || f.bins != bins) clear(f.species, f.bins);
  frames += f.frames;
  for (std::size_t k = 0; k < count.size(); ++k) {
    count[k] += f.count[k];
    energy[k] += f.energy[k];
  }
  for (std::size_t s = 0; s < total.size(); ++s) total[s] += f.total[s];
}

double ProfileSums::density(int s, int b) const {
  const double n = total[static_cast<std::size_t>(s)];
  return n > 0 ? count[static_cast<std::size_t>(s * bins + b)] / n * bins : 0.0;
}

double ProfileSums::temperature(int s, int b) const {
  const auto at = static_cast<std::size_t>(s * bins + b);
  return count[at] > 0 ? energy[at] / count[at] : std::numeric_limits<double>::quiet_NaN();
}

void frame_profiles(const Frame& f, int bins, ProfileSums& out) {
  const int species = static_cast<int>(f.species_radius.size());
  out.clear(species, bins);
  out.frames = 1;
  const bool energies = f.velocity.size() == f.size() && f.species_mass.size() == f.species_radius.size();
  const double height = f.box[1];
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double z = f.position[i][1];
    if (!std::isfinite(z)) continue;
    const int s = f.species[i];
    const int b = std::clamp(static_cast<int>(z / height * bins), 0, bins - 1);
    const auto at = static_cast<std::size_t>(s * bins + b);
    out.count[at] += 1;
    out.total[static_cast<std::size_t>(s)] += 1;
    if (energies) {
      const auto& v = f.velocity[i];
      out.energy[at] += 0.5 * f.mass(i) * (v[0] * v[0] + v[1] * v[1]);
    } else {
      out.energy[at] = std::numeric_limits<double>::quiet_NaN();
    }
  }
}

}  // namespace granmovie::render::detail
