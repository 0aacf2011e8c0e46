#pragma once
// matplotlib's published 256-entry colormap tables (RGB in [0, 1]), written
// into colormap_tables.cpp by tools/make-colormaps.

#include <array>

namespace granmovie::render::detail {

extern const std::array<std::array<double, 3>, 256> viridis_table;
extern const std::array<std::array<double, 3>, 256> magma_table;
extern const std::array<std::array<double, 3>, 256> cividis_table;
extern const std::array<std::array<double, 3>, 256> rdbu_table;  // matplotlib's RdBu, its 256 entries

}  // namespace granmovie::render::detail
