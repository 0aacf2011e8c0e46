#pragma once
// Spatial ordering of particles: a Z-order (Morton) curve over the cells, so
// that particles near in space are near in memory. Used for the initial
// numbering and, at large N, to renumber the particles from time to time as
// they diffuse away from it (event_loop.cpp, renumber()).

#include <cstdint>

namespace granmovie::sim {

// Interleaves the bits of x and z: cells close in 2D get close keys.
inline std::uint64_t morton(std::uint32_t x, std::uint32_t z) {
  auto spread = [](std::uint64_t v) {
    v &= 0xffffffffULL;
    v = (v | (v << 16)) & 0x0000ffff0000ffffULL;
    v = (v | (v << 8)) & 0x00ff00ff00ff00ffULL;
    v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0fULL;
    v = (v | (v << 2)) & 0x3333333333333333ULL;
    v = (v | (v << 1)) & 0x5555555555555555ULL;
    return v;
  };
  return spread(x) | (spread(z) << 1);
}

}  // namespace granmovie::sim
