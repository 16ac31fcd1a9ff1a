#pragma once
// The broad phase of wall contacts, one text for the 2D slice and for the sphere engine's
// walls of revolution: which (particle, wall, segment) triples are within a skin of
// touching.  It works on 2D points, a disk's centre in the slice or a sphere's centre
// mapped to its meridian plane (rho, y), where a revolved wall's distance is its 2D
// profile's (dem/spheres/revolved_wall.hpp).
#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "dem/cell_list.hpp"
#include "dem/wall.hpp"

namespace hgmf::dem {

struct WallCandidate {
  std::uint32_t particle, wall, segment;
};

/// Every (particle, active wall, segment) whose gap is below the skin, sorted by particle,
/// then wall, then segment.  `grid` bins `centres_m` (cells of any size; the search widens
/// each segment's box by the largest radius plus the skin).
[[nodiscard]] std::vector<WallCandidate> find_wall_candidates(std::span<const Vec2> centres_m,
                                                              std::span<const double> radii_m,
                                                              const CellGrid& grid,
                                                              std::span<const Wall> walls,
                                                              double skin_m);

/// A wall list's topology from sorted candidates: offsets (n_particles + 1, compressed rows
/// by particle) and each entry's particle, wall and segment.
void assign_wall_topology(std::span<const WallCandidate> found, std::size_t n_particles,
                          std::vector<std::uint32_t>& offset, std::vector<std::uint32_t>& particle,
                          std::vector<std::uint32_t>& wall, std::vector<std::uint32_t>& segment);

}  // namespace hgmf::dem
