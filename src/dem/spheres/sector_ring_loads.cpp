#include "dem/spheres/sector_ring_loads.hpp"

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace hgmf::dem {

double rings_per_sector(const double sector_angle_rad) {
  if (!(sector_angle_rad > 0.0 && sector_angle_rad <= 2.0 * pi)) {
    throw InputError(fmt::format(
        "sector_ring_loads: the sector angle must be in (0, 2 pi] rad, got {}", sector_angle_rad));
  }
  return 2.0 * pi / sector_angle_rad;
}

std::vector<RingLoad> sector_ring_loads(const std::span<const CylindricalForce> vertex_force_N,
                                        const double sector_angle_rad) {
  const double scale = rings_per_sector(sector_angle_rad);
  std::vector<RingLoad> loads;
  loads.reserve(vertex_force_N.size());
  for (const CylindricalForce& f : vertex_force_N) {
    loads.push_back({scale * f.radial_N, scale * f.axial_N, scale * f.hoop_N});
  }
  return loads;
}

}  // namespace hgmf::dem
