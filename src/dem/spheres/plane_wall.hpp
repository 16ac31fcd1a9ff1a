#pragma once
// An infinite plane wall for spheres: a point on it and its unit normal, pointing into the
// side where the spheres are (one-sided: a sphere whose centre is more than a radius behind
// it is not pushed back).  It may translate at a constant velocity.  Like the 2D walls (wall.hpp)
// it answers one geometric question, the gap and the normal at a sphere, and the contact is then
// the same law as a pair's.  It is what the tests need (boxes, a tilted plane); the round chamber's
// walls will be surfaces of revolution of the 2D wall profiles (docs/dem.md).
#include <cstddef>

#include "core/vec3.hpp"
#include "dem/spheres/sphere_material.hpp"

namespace hgmf::dem {

struct PlaneWall {
  Vec3 point_m{};
  Vec3 unit_normal{};  ///< |n| = 1, towards the spheres' side
  SphereWallMaterial material{};
  Vec3 velocity_m_per_s{};  ///< rigid translation
  // What the spheres exert on it, summed over its contacts after each step.
  Vec3 force_N{};
  std::size_t n_contacts = 0;
};

/// Signed distance from a point to the plane, > 0 on the spheres' side [m].
[[nodiscard]] constexpr double plane_distance_m(const PlaneWall& wall,
                                                const Vec3 point_m) noexcept {
  return dot(point_m - wall.point_m, wall.unit_normal);
}

/// A plane through `point_m` with normal `normal` (normalised here; throws InputError for a
/// zero or non-finite normal).
[[nodiscard]] PlaneWall make_plane_wall(Vec3 point_m, Vec3 normal,
                                        const SphereWallMaterial& material);

}  // namespace hgmf::dem
