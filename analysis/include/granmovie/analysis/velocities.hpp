#pragma once
// The distribution of one velocity component per species, pooled over the
// frames, against the Maxwellian of the same temperature. The component is
// v_x, along the reservoir lines and across gravity (which acts along z), so
// neither drives it. Per species a: the mean u_a and variance s_a^2 of v_x
// over all its disks and frames; the temperature T_a = m_a s_a^2 (mass units
// (m/s)^2: in equilibrium the project's <m |v|^2 / 2> in two dimensions);
// the kurtosis K_a = <(v_x - u_a)^4> / s_a^4, 3 for a Maxwellian (a
// Gaussian), larger for the overpopulated tails of driven granular gases
// (van Noije & Ernst, Granular Matter 1, 57, 1998); its error is the
// standard error of the frames' own kurtoses. The histogram has 121 bins
// over u_a +- 6 s_a of the first frame, as a density (per m/s, of all the
// species' v_x, those outside included in the total), and beside it the
// Maxwellian of mean u_a and variance s_a^2, averaged over each bin.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "granmovie/frame.hpp"

namespace granmovie::analysis {

struct VelocityDistributions {
  std::size_t species = 0, bins = 0;
  std::vector<double> v;           // [S, V] m/s, bin centres
  std::vector<double> density;     // [S, V] per m/s
  std::vector<double> maxwellian;  // [S, V] per m/s
  std::vector<double> mean, temperature, kurtosis, kurtosis_error;  // [S]
  std::vector<std::int64_t> samples, outside;                          // [S] values of v_x, and how many beyond the bins
};

class VelocityAccumulator {
 public:
  void add(const Frame& frame);  // AnalysisError without velocities or masses
  VelocityDistributions result() const;

 private:
  struct Species {
    double low = 0, width = 0;  // the histogram's first edge and bin width (m/s)
    std::vector<std::int64_t> counts;
    double sum[5] = {0, 0, 0, 0, 0};  // sums of v^0 .. v^4 (the first the count)
    std::vector<double> frame_kurtosis;
    double mass = 1;
  };
  std::vector<Species> species_;
  bool started_ = false;
};

}  // namespace granmovie::analysis
