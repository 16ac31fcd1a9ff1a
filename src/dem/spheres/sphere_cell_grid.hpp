#pragma once
// Binning of sphere centres into a uniform grid of cubic cells (the 3D twin of
// cell_list.hpp).  Each cell's spheres are contiguous in `spheres`, in increasing index
// order, so every query has a fixed order (results independent of the thread count).
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec3.hpp"

namespace hgmf::dem {

struct SphereCellGrid {
  Vec3 origin_m{};
  double cell_size_m = 0.0;
  std::size_t n_x = 0;
  std::size_t n_y = 0;
  std::size_t n_z = 0;
  std::vector<std::uint32_t> cell_start;  ///< n_x n_y n_z + 1 offsets into spheres
  std::vector<std::uint32_t> spheres;     ///< sphere indices sorted by cell (stable)

  /// Cell coordinates of a point, each clamped into the grid.
  [[nodiscard]] std::size_t cell_x(double x_m) const noexcept;
  [[nodiscard]] std::size_t cell_y(double y_m) const noexcept;
  [[nodiscard]] std::size_t cell_z(double z_m) const noexcept;
  [[nodiscard]] std::size_t cell_index(std::size_t ix, std::size_t iy,
                                       std::size_t iz) const noexcept {
    return (iz * n_y + iy) * n_x + ix;
  }
  [[nodiscard]] std::size_t cell_index(const Vec3 point_m) const noexcept {
    return cell_index(cell_x(point_m.x), cell_y(point_m.y), cell_z(point_m.z));
  }
};

/// Bins `positions` with cells no smaller than `min_cell_size_m` (the largest interaction
/// range: the largest diameter plus the skin).  The grid covers the spheres' bounding box;
/// cells are enlarged if the box would need more than about 4 cells per sphere (one sphere
/// that flew far away must not make the grid huge).
void build_sphere_cell_grid(std::span<const Vec3> positions_m, double min_cell_size_m,
                            SphereCellGrid& grid);

}  // namespace hgmf::dem
