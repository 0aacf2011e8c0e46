#pragma once
// The paper's two measures (docs/paper.md, "The measures"), as
// tools/paper/claims.py defined them first:
//
// - segregation strength S = std_Z(rho_L / rho_S) / mean_Z(rho_L / rho_S)
//   over the bins of the density profiles (std without Bessel's
//   correction), rho_S below 10^-12 taken as 10^-12: how far the local
//   share of the large disks departs from its mean, relative to it;
// - clustering C = < var(nu_cell) / <nu_cell>^2 > over frames, nu_cell the
//   area fraction of the cells of a 20 x 20 grid over the box (a disk's
//   whole area in the cell of its centre); its error the standard error of
//   the frames' values (std without Bessel's correction / sqrt(F)).

#include <cstddef>
#include <vector>

#include "granmovie/frame.hpp"

namespace granmovie::analysis {

// S from two density profiles of equal length (AnalysisError otherwise, or
// when they are empty).
double segregation_strength(const std::vector<double>& density_small, const std::vector<double>& density_large);

// The species S compares: the smallest (by radius, the first of equals) and
// the largest (the last of equals); equal when all radii are.
struct SpeciesPair {
  std::size_t small = 0, large = 0;
};
SpeciesPair small_and_large(const std::vector<double>& species_radius);

struct Clustering {
  double value = 0, error = 0;
  std::vector<double> per_frame;  // [F]
};

// var(nu_cell) / mean(nu_cell)^2 of one frame, over `cells` x `cells` cells.
double cell_clustering(const Frame& frame, std::size_t cells = 20);

class ClusteringAccumulator {
 public:
  explicit ClusteringAccumulator(std::size_t cells = 20) : cells_(cells) {}
  void add(const Frame& frame) { per_frame_.push_back(cell_clustering(frame, cells_)); }
  Clustering result() const;  // AnalysisError when no frame was added

 private:
  std::size_t cells_;
  std::vector<double> per_frame_;
};

}  // namespace granmovie::analysis
