#pragma once
// The radial distribution function g_ab(r) per pair of species (a, b),
// averaged over frames (Allen & Tildesley, Computer Simulation of Liquids,
// 2nd ed., 2017, section 2.6 and 8.2):
//
//   g_ab(r) = <pairs (i of a, j of b, i != j) with |r_ij| in the shell>
//             / (N_a (N_b - delta_ab) / A^2 * integral over the shell of 2 pi r gamma(r) dr),
//
// ordered pairs, so that g_ab = g_ba and an ideal gas has g = 1. gamma(r) is
// the isotropic set covariance of the box: the area A = W H of a periodic
// box; along walled sides the area in which a uniform pair at distance r
// has both ends inside, averaged over directions,
//   gamma(r) = W H - (2 r / pi) (w_x H + w_z W) + w_x w_z r^2 / pi
// (w_x = 1 when x is closed by walls, else 0; the same for z): a disk near
// a wall has fewer partners in reach, and the normalisation counts that
// (Ohser & Stoyan's translation correction). The box is taken as the
// window: the layer of one radius by a wall where no centre can lie is not
// left out, which biases g by about that layer's share of the box.
// Sums over the frames: g is the ratio of the summed pair counts to the
// summed expectations.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "granmovie/frame.hpp"

namespace granmovie::analysis {

struct RdfOptions {
  // The largest distance (m); 0: 5 largest diameters, or less where the box
  // is too small for it (below half of each periodic side).
  double r_max = 0;
  // Bin width (m); 0: a twentieth of the smallest diameter.
  double bin_width = 0;
};

struct Rdf {
  std::size_t species = 0, frames = 0;
  std::vector<double> r_edges;  // [R + 1] m
  std::vector<double> r;        // [R] m, bin centres
  std::vector<double> g;        // [S, S, R] row-major: g[(a * S + b) * R + k]
  std::vector<std::int64_t> pairs;  // [S, S, R] the ordered pairs counted
  std::size_t bins() const { return r.size(); }
  double at(std::size_t a, std::size_t b, std::size_t k) const { return g[(a * species + b) * bins() + k]; }
};

// Frames added one by one (a run's frames need not all be in memory). Every
// frame must have the first one's species and disks per species, and box.
class RdfAccumulator {
 public:
  explicit RdfAccumulator(RdfOptions options = {}) : options_(options) {}
  void add(const Frame& frame);
  Rdf result() const;  // AnalysisError when no frame was added

 private:
  RdfOptions options_;
  Rdf sums_;                       // bins fixed by the first frame
  std::vector<double> expected_;   // [S, S, R] summed expectations
  std::vector<long long> counts_;  // disks per species of the first frame
  std::array<double, 2> box_{0, 0};
};

// All of `frames` at once.
Rdf radial_distribution(const std::vector<Frame>& frames, RdfOptions options = {});

}  // namespace granmovie::analysis
