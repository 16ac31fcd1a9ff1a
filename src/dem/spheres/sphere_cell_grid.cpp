#include "dem/spheres/sphere_cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hgmf::dem {

namespace {
std::size_t clamped_cell(const double coordinate, const double origin, const double size,
                         const std::size_t n_cells) noexcept {
  const double cell = std::floor((coordinate - origin) / size);
  if (!(cell > 0.0)) return 0;  // also catches NaN
  const auto index = static_cast<std::size_t>(std::min(cell, 1e15));
  return std::min(index, n_cells - 1);
}

double cells_along(const double extent, const double size) {
  return std::floor(extent / size) + 1.0;
}
}  // namespace

std::size_t SphereCellGrid::cell_x(const double x_m) const noexcept {
  return clamped_cell(x_m, origin_m.x, cell_size_m, n_x);
}
std::size_t SphereCellGrid::cell_y(const double y_m) const noexcept {
  return clamped_cell(y_m, origin_m.y, cell_size_m, n_y);
}
std::size_t SphereCellGrid::cell_z(const double z_m) const noexcept {
  return clamped_cell(z_m, origin_m.z, cell_size_m, n_z);
}

void build_sphere_cell_grid(const std::span<const Vec3> positions_m, const double min_cell_size_m,
                            SphereCellGrid& grid) {
  constexpr double big = std::numeric_limits<double>::max();
  Vec3 low{big, big, big};
  Vec3 high{-big, -big, -big};
  for (const Vec3 p : positions_m) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y), std::min(low.z, p.z)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y), std::max(high.z, p.z)};
  }
  if (positions_m.empty()) low = high = Vec3{};
  double size = min_cell_size_m;
  const double max_cells = 4.0 * static_cast<double>(positions_m.size()) + 64.0;
  const Vec3 extent = high - low;
  while (cells_along(extent.x, size) * cells_along(extent.y, size) * cells_along(extent.z, size) >
         max_cells) {
    size *= 1.5;
  }
  grid.origin_m = low;
  grid.cell_size_m = size;
  grid.n_x = static_cast<std::size_t>(cells_along(extent.x, size));
  grid.n_y = static_cast<std::size_t>(cells_along(extent.y, size));
  grid.n_z = static_cast<std::size_t>(cells_along(extent.z, size));
  const std::size_t n_cells = grid.n_x * grid.n_y * grid.n_z;
  // Counting sort by cell: stable, so each cell lists its spheres in index order.
  std::vector<std::uint32_t> cell_of(positions_m.size());
  grid.cell_start.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < positions_m.size(); ++i) {
    cell_of[i] = static_cast<std::uint32_t>(grid.cell_index(positions_m[i]));
    ++grid.cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) grid.cell_start[c + 1] += grid.cell_start[c];
  grid.spheres.resize(positions_m.size());
  std::vector<std::uint32_t> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
  for (std::size_t i = 0; i < positions_m.size(); ++i) {
    grid.spheres[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
}

}  // namespace hgmf::dem
