#include "dem/wall_candidates.hpp"

#include <algorithm>

namespace hgmf::dem {

std::vector<WallCandidate> find_wall_candidates(const std::span<const Vec2> centres_m,
                                                const std::span<const double> radii_m,
                                                const CellGrid& grid,
                                                const std::span<const Wall> walls,
                                                const double skin_m) {
  std::vector<WallCandidate> found;
  double max_radius = 0.0;
  for (const double r : radii_m) max_radius = std::max(max_radius, r);
  const double reach_all = max_radius + skin_m;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wall = walls[w];
    if (!wall.active) continue;
    for (std::size_t s = 0; s < wall.n_segments(); ++s) {
      const Box box = wall_segment_bounds(wall, s);
      const std::size_t x0 = grid.cell_x(box.low.x - reach_all);
      const std::size_t x1 = grid.cell_x(box.high.x + reach_all);
      const std::size_t y0 = grid.cell_y(box.low.y - reach_all);
      const std::size_t y1 = grid.cell_y(box.high.y + reach_all);
      for (std::size_t y = y0; y <= y1; ++y) {
        for (std::size_t x = x0; x <= x1; ++x) {
          const std::size_t cell = y * grid.n_x + x;
          for (std::uint32_t k = grid.cell_start[cell]; k < grid.cell_start[cell + 1]; ++k) {
            const std::uint32_t p = grid.particles[k];
            const Vec2 centre = centres_m[p];
            const WallPoint closest = wall_closest_point(wall, s, centre);
            const double reach = radii_m[p] + skin_m;
            if (norm2(closest.point_m - centre) < reach * reach) {
              found.push_back({p, static_cast<std::uint32_t>(w), static_cast<std::uint32_t>(s)});
            }
          }
        }
      }
    }
  }
  std::sort(found.begin(), found.end(), [](const WallCandidate& a, const WallCandidate& b) {
    if (a.particle != b.particle) return a.particle < b.particle;
    if (a.wall != b.wall) return a.wall < b.wall;
    return a.segment < b.segment;
  });
  return found;
}

void assign_wall_topology(const std::span<const WallCandidate> found, const std::size_t n_particles,
                          std::vector<std::uint32_t>& offset, std::vector<std::uint32_t>& particle,
                          std::vector<std::uint32_t>& wall, std::vector<std::uint32_t>& segment) {
  const std::size_t m = found.size();
  offset.assign(n_particles + 1, 0);
  particle.resize(m);
  wall.resize(m);
  segment.resize(m);
  for (std::size_t e = 0; e < m; ++e) {
    particle[e] = found[e].particle;
    wall[e] = found[e].wall;
    segment[e] = found[e].segment;
    ++offset[found[e].particle + 1];
  }
  for (std::size_t p = 0; p < n_particles; ++p) offset[p + 1] += offset[p];
}

}  // namespace hgmf::dem
