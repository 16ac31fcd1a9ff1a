#include "dem/cell_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hgmf::dem {

namespace {
std::size_t clamped_cell(const double coordinate, const double origin, const double size,
                         const std::size_t n_cells) noexcept {
  const double cell = std::floor((coordinate - origin) / size);
  if (!(cell > 0.0)) return 0;  // also catches NaN
  const auto index = static_cast<std::size_t>(cell);
  return std::min(index, n_cells - 1);
}
}  // namespace

std::size_t CellGrid::cell_x(const double x_m) const noexcept {
  return clamped_cell(x_m, origin_m.x, cell_size_m, n_x);
}
std::size_t CellGrid::cell_y(const double y_m) const noexcept {
  return clamped_cell(y_m, origin_m.y, cell_size_m, n_y);
}

void build_cell_grid(const std::span<const Vec2> positions_m, const double min_cell_size_m,
                     CellGrid& grid) {
  Vec2 low{std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
  Vec2 high{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  for (const Vec2 p : positions_m) {
    low = {std::min(low.x, p.x), std::min(low.y, p.y)};
    high = {std::max(high.x, p.x), std::max(high.y, p.y)};
  }
  if (positions_m.empty()) low = high = Vec2{};
  double size = min_cell_size_m;
  const double max_cells = 4.0 * static_cast<double>(positions_m.size()) + 64.0;
  const Vec2 extent = high - low;
  while ((std::floor(extent.x / size) + 1.0) * (std::floor(extent.y / size) + 1.0) > max_cells) {
    size *= 1.5;
  }
  grid.origin_m = low;
  grid.cell_size_m = size;
  grid.n_x = static_cast<std::size_t>(std::floor(extent.x / size)) + 1;
  grid.n_y = static_cast<std::size_t>(std::floor(extent.y / size)) + 1;
  const std::size_t n_cells = grid.n_x * grid.n_y;
  // Counting sort by cell: stable, so each cell lists its particles in index order.
  std::vector<std::uint32_t> cell_of(positions_m.size());
  grid.cell_start.assign(n_cells + 1, 0);
  for (std::size_t i = 0; i < positions_m.size(); ++i) {
    cell_of[i] = static_cast<std::uint32_t>(grid.cell_index(positions_m[i]));
    ++grid.cell_start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < n_cells; ++c) grid.cell_start[c + 1] += grid.cell_start[c];
  grid.particles.resize(positions_m.size());
  std::vector<std::uint32_t> fill(grid.cell_start.begin(), grid.cell_start.end() - 1);
  for (std::size_t i = 0; i < positions_m.size(); ++i) {
    grid.particles[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  }
}

}  // namespace hgmf::dem
