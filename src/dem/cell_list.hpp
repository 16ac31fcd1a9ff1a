#pragma once
// Stage 1 of the step pipeline: binning of particle centres into a uniform grid of square
// cells (cell lists).  Each cell's particles are contiguous in `particles`, in increasing
// index order, so every query below has a fixed order (determinism, style R6).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.hpp"

namespace hgmf::dem {

struct CellGrid {
  Vec2 origin_m{};
  double cell_size_m = 0.0;
  std::size_t n_x = 0;
  std::size_t n_y = 0;
  std::vector<std::uint32_t> cell_start;  ///< n_x n_y + 1 offsets into particles
  std::vector<std::uint32_t> particles;   ///< particle indices sorted by cell (stable)

  /// Cell coordinate along one axis of a point, clamped into the grid.
  [[nodiscard]] std::size_t cell_x(double x_m) const noexcept;
  [[nodiscard]] std::size_t cell_y(double y_m) const noexcept;
  [[nodiscard]] std::size_t cell_index(Vec2 point_m) const noexcept {
    return cell_y(point_m.y) * n_x + cell_x(point_m.x);
  }
};

/// Bins `positions` with cells no smaller than `min_cell_size_m` (the largest interaction
/// range: the largest diameter plus the skin).  The grid covers the particles' bounding
/// box; cells are enlarged if the box would need more than about 4 cells per particle (a
/// particle that flew far away must not make the grid huge).
void build_cell_grid(std::span<const Vec2> positions_m, double min_cell_size_m, CellGrid& grid);

}  // namespace hgmf::dem
