#include "dem/spheres/periodic_sector.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace hgmf::dem {

PeriodicSector make_periodic_sector(const double angle_rad) {
  if (!(angle_rad > 0.0 && angle_rad <= pi)) {
    throw InputError(fmt::format("the periodic sector's angle must be in (0, 180] deg, got {} deg",
                                 angle_rad * 180.0 / pi));
  }
  return {angle_rad, AxialTurn::by(angle_rad)};
}

int turns_into_sector(const PeriodicSector& sector, const Vec3 point_m) noexcept {
  const double phi = std::atan2(point_m.z, point_m.x);  // (-pi, pi]; 0 on the axis
  if (phi < 0.0) return 1;
  if (phi >= sector.angle_rad) return -1;
  return 0;
}

double distance_to_face_m(const PeriodicSector& sector, const Vec3 point_m,
                          const int face) noexcept {
  // The face is the half-plane t d, t >= 0, in the (x, z) plane (all y): the distance is the
  // perpendicular one where the point projects onto it, else the distance to the axis.
  const double dx = face == 0 ? 1.0 : sector.forward.cos_a;
  const double dz = face == 0 ? 0.0 : sector.forward.sin_a;
  const double along = point_m.x * dx + point_m.z * dz;
  if (along >= 0.0) return std::abs(point_m.z * dx - point_m.x * dz);
  return std::sqrt(point_m.x * point_m.x + point_m.z * point_m.z);
}

void make_sector_images(const PeriodicSector& sector, const std::span<const Vec3> positions_m,
                        const double reach_m, SectorImages& images) {
  images.n_spheres = positions_m.size();
  images.position_m.assign(positions_m.begin(), positions_m.end());
  images.source.clear();
  images.turns.clear();
  for (std::size_t p = 0; p < positions_m.size(); ++p) {
    int made = 2;  // no turn made yet
    for (const int face : {0, 1}) {
      if (distance_to_face_m(sector, positions_m[p], face) >= reach_m) continue;
      const int s = sector.normalised(face == 0 ? 1 : -1);
      if (s == made) continue;  // a half turn: both faces see the same image
      made = s;
      images.position_m.push_back(sector.turn(s)(positions_m[p]));
      images.source.push_back(static_cast<std::uint32_t>(p));
      images.turns.push_back(static_cast<std::int8_t>(s));
    }
  }
}

}  // namespace hgmf::dem
