// Simulation: the public face of the event loop (event_loop.hpp).

#include "granmovie/sim/simulation.hpp"

#include <algorithm>

#include "event_loop.hpp"
#include "granmovie/sim/initial_state.hpp"

namespace granmovie::sim {

// The event loop compiled for the scene's rules (event_loop.hpp).
struct Simulation::Impl {
  std::unique_ptr<EventLoop> loop;
};

Simulation::Simulation(const Scene& scene) {
  InitialState state = make_initial_state(scene);
  impl_ = std::make_unique<Impl>(
      Impl{make_event_loop(scene, std::move(state.position), std::move(state.velocity), std::move(state.species),
                           std::move(state.radius))});
}

Simulation::Simulation(const Scene& scene, std::vector<Eigen::Vector2d> position, std::vector<Eigen::Vector2d> velocity,
                       std::vector<std::int32_t> species, std::vector<double> radius)
    : impl_(std::make_unique<Impl>(Impl{
          make_event_loop(scene, std::move(position), std::move(velocity), std::move(species), std::move(radius))})) {}

Simulation::Simulation(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Simulation::~Simulation() = default;

std::vector<std::byte> Simulation::save_state() const { return impl_->loop->save(); }

std::unique_ptr<Simulation> Simulation::restore(const Scene& scene, const std::vector<std::byte>& state) {
  auto impl = std::make_unique<Impl>(Impl{make_restored_event_loop(scene)});
  impl->loop->restore(state);
  return std::unique_ptr<Simulation>(new Simulation(std::move(impl)));
}

RunStatus Simulation::run(const RunCallbacks& callbacks) {
  return impl_->loop->run(impl_->loop->scene.end_time(), callbacks);
}
RunStatus Simulation::run_until(double time, const RunCallbacks& callbacks) { return impl_->loop->run(time, callbacks); }
std::size_t Simulation::size() const { return impl_->loop->n; }
double Simulation::time() const { return impl_->loop->origin + impl_->loop->now; }
void Simulation::set_look_ahead(std::size_t depth) {
  impl_->loop->look_ahead_asked = static_cast<int>(std::min(depth, LookAhead::max_depth));
}
std::vector<std::int64_t> Simulation::look_ahead_events() const {
  const auto& counts = impl_->loop->ahead.events_by_links;
  return {counts.begin(), counts.end()};
}
const RunStats& Simulation::stats() const { return impl_->loop->stats; }
const CollapseReport& Simulation::collapse() const { return impl_->loop->collapse.report(); }
Frame Simulation::frame() const { return impl_->loop->make_frame(); }
double Simulation::kinetic_energy() const { return impl_->loop->total_kinetic_energy_now(); }
std::vector<double> Simulation::species_temperature() const {
  return impl_->loop->species_temperature_now();
}
std::vector<double> Simulation::species_rotational_temperature() const {
  if (impl_->loop->spins.empty()) return {};
  return impl_->loop->species_rotational_temperature();
}
double Simulation::mass(std::size_t i) const {
  return impl_->loop->p.mass.at(static_cast<std::size_t>(impl_->loop->p.index_of.at(i)));
}
double Simulation::radius(std::size_t i) const {
  return impl_->loop->p.kin.at(static_cast<std::size_t>(impl_->loop->p.index_of.at(i))).radius;
}
Profiles Simulation::profiles() const { return impl_->loop->profile.result(impl_->loop->species_counts(), impl_->loop->box.height); }
const Series& Simulation::series() const { return impl_->loop->series.series(); }

Eigen::Vector2d Simulation::momentum() const { return impl_->loop->momentum_now(); }

double Simulation::min_contact_ratio() const {
  const EventLoop& s = *impl_->loop;
  double best = never;
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::size_t j = i + 1; j < s.n; ++j) {
      const Eigen::Vector2d d = s.images.minimum_image(s.position_now(i) - s.position_now(j));
      best = std::min(best, d.norm() / (s.p.kin[i].radius + s.p.kin[j].radius));
    }
  return best;
}

}  // namespace granmovie::sim
