// Simulation: the public face of the event loop (event_loop.hpp).

#include "granmovie/sim/simulation.hpp"

#include <algorithm>

#include "event_loop.hpp"
#include "granmovie/sim/initial_state.hpp"

namespace granmovie::sim {

struct Simulation::Impl : EventLoop {
  using EventLoop::EventLoop;
};

Simulation::Simulation(const Scene& scene) {
  InitialState state = make_initial_state(scene);
  impl_ = std::make_unique<Impl>(scene, std::move(state.position), std::move(state.velocity), std::move(state.species));
}

Simulation::Simulation(const Scene& scene, std::vector<Eigen::Vector2d> position, std::vector<Eigen::Vector2d> velocity,
                       std::vector<std::int32_t> species)
    : impl_(std::make_unique<Impl>(scene, std::move(position), std::move(velocity), std::move(species))) {}

Simulation::Simulation(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Simulation::~Simulation() = default;

std::vector<std::byte> Simulation::save_state() const { return impl_->save(); }

std::unique_ptr<Simulation> Simulation::restore(const Scene& scene, const std::vector<std::byte>& state) {
  auto impl = std::make_unique<Impl>(scene, EventLoop::Restored{});
  impl->restore(state);
  return std::unique_ptr<Simulation>(new Simulation(std::move(impl)));
}

RunStatus Simulation::run(const RunCallbacks& callbacks) { return impl_->run(impl_->scene.end_time(), callbacks); }
RunStatus Simulation::run_until(double time, const RunCallbacks& callbacks) { return impl_->run(time, callbacks); }
std::size_t Simulation::size() const { return impl_->n; }
double Simulation::time() const { return impl_->origin + impl_->now; }
const RunStats& Simulation::stats() const { return impl_->stats; }
const CollapseReport& Simulation::collapse() const { return impl_->collapse.report(); }
Frame Simulation::frame() const { return impl_->make_frame(); }
double Simulation::kinetic_energy() const { return impl_->p.total_kinetic_energy(); }
std::vector<double> Simulation::species_temperature() const {
  return impl_->p.species_temperature(impl_->scene.species.size());
}
double Simulation::mass(std::size_t i) const {
  return impl_->p.mass.at(static_cast<std::size_t>(impl_->p.index_of.at(i)));
}
double Simulation::radius(std::size_t i) const {
  return impl_->p.kin.at(static_cast<std::size_t>(impl_->p.index_of.at(i))).radius;
}
Profiles Simulation::profiles() const { return impl_->profile.result(impl_->species_counts(), impl_->box.height); }
const Series& Simulation::series() const { return impl_->series.series(); }

Eigen::Vector2d Simulation::momentum() const { return impl_->p.momentum(); }

double Simulation::min_contact_ratio() const {
  const auto& s = *impl_;
  double best = never;
  for (std::size_t i = 0; i < s.n; ++i)
    for (std::size_t j = i + 1; j < s.n; ++j) {
      const Eigen::Vector2d d = s.box.minimum_image(s.p.position_at(i, s.now) - s.p.position_at(j, s.now));
      best = std::min(best, d.norm() / (s.p.kin[i].radius + s.p.kin[j].radius));
    }
  return best;
}

}  // namespace granmovie::sim
