#include "dem/spheres/plane_wall.hpp"

#include <cmath>

#include "core/errors.hpp"

namespace hgmf::dem {

PlaneWall make_plane_wall(const Vec3 point_m, const Vec3 normal,
                          const SphereWallMaterial& material) {
  const double length = norm(normal);
  if (!(length > 0.0) || !std::isfinite(length)) {
    throw InputError("make_plane_wall: the normal must be a finite, non-zero vector");
  }
  PlaneWall wall;
  wall.point_m = point_m;
  wall.unit_normal = normal / length;
  wall.material = material;
  return wall;
}

}  // namespace hgmf::dem
