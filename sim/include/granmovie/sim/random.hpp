#pragma once
// Random numbers with a bit-exact definition on every platform: the engine is
// std::mt19937_64 (its output sequence is fixed by the standard), and the
// conversions below are ours, because the standard's distributions are not
// specified bit for bit and would break "same seed, same run" across libraries.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>

namespace granmovie::sim {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  // Uniform in (0, 1]: safe under a logarithm.
  double uniform_open_zero() { return static_cast<double>((engine_() >> 11) + 1) * 0x1.0p-53; }
  bool coin() { return (engine_() >> 63) != 0; }
  // Standard normal by the Box-Muller transform (one of the pair is kept).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double radius = std::sqrt(-2.0 * std::log(uniform_open_zero()));
    const double angle = 2.0 * std::numbers::pi * uniform();
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 // The whole state as text (the standard's own format for the engine, exact),
  // and back: for checkpoints.
  std::string state() const {
    std::ostringstream out;
    out << engine_ << ' ' << has_spare_ << ' ' << std::hexfloat << spare_;
    return out.str();
  }
  // Returns false for text that is not a state.
  bool restore(const std::string& text) {
    std::istringstream in(text);
    std::mt19937_64 engine;
    bool has_spare = false;
    std::string spare;
    if (!(in >> engine >> has_spare >> spare)) return false;
    char* end = nullptr;
    const double value = std::strtod(spare.c_str(), &end);
    if (end != spare.c_str() + spare.size()) return false;
    engine_ = engine;
    has_spare_ = has_spare;
    spare_ = value;
    return true;
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0;
  bool has_spare_ = false;
};

}  // namespace granmovie::sim
