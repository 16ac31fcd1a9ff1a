#pragma once
// A wall of the round chamber for spheres: a surface of revolution about the y axis whose
// meridian profile is a 2D wall (wall.hpp: a polyline or an arc, x read as rho).  Every tool
// of the process is one (the chamber, the holder's edge, the punch face, the sheet's
// granule-side face).  A sphere's contact with it is the 2D profile's contact with the
// sphere's centre mapped to its own meridian plane, (rho, y), turned back to the sphere's
// azimuth: for a profile in rho >= 0 the closest point of the surface lies in that
// half-plane, so the 3D distance is the 2D one and the 3D normal is (n_rho cos phi, n_y,
// n_rho sin phi).  The profile geometry is the 2D wall's own (wall_closest_point,
// wall_segment_owns_contact, disk_point_geometry); nothing here is a second geometry.
// A wall that knows its spheres' side (its profile's particle_side, wall.hpp) is one-sided,
// as a plane wall is: a centre pushed past the profile is pushed back, never on through.
#include <cstddef>
#include <vector>

#include "core/vec3.hpp"
#include "dem/spheres/meridian.hpp"
#include "dem/spheres/sphere_material.hpp"
#include "dem/wall.hpp"

namespace hgmf::dem {

struct RevolvedWall {
  /// The meridian profile (x = rho, y = y).  Its drive: fixed, velocity (a rigid
  /// translation along y: velocity_m_per_s.x must be 0) or external (a polyline whose vertex
  /// positions and velocities the caller sets, SphereSystem::set_revolved_wall_vertices).
  /// Its 2D material is not read: `material` is the wall's.
  Wall profile;
  SphereWallMaterial material{};
  // Where the spheres are: profile.particle_side (wall.hpp; one-sided with left or right).

  // What the spheres exert on it in the last step [N], each contact's force taken in its
  // own cylindrical frame (radial, axial, hoop) at the sphere's azimuth, summed over the
  // sector's contacts; per segment and per vertex of the profile (a contact's force split
  // (1 - t, t) between its segment's two vertices, as in 2D).  sector_ring_loads() turns
  // them into the loads of the whole ring.
  CylindricalForce force{};
  std::vector<CylindricalForce> segment_force;
  std::vector<CylindricalForce> vertex_force;
  std::size_t n_contacts = 0;
};

/// A revolved wall from its profile.  Throws InputError for a profile with a point at
/// rho < 0, a servo drive (not supported for spheres yet), a rigid velocity with a radial
/// part (not a rigid motion of a surface of revolution); ParameterError<MaterialField> for
/// an invalid material.  `sphere_side`: where the spheres are (it becomes the profile's
/// particle_side).
[[nodiscard]] RevolvedWall make_revolved_wall(const Wall& profile,
                                              const SphereWallMaterial& material,
                                              ProfileSide sphere_side = ProfileSide::both);

/// A sphere's contact with one profile segment (one-sided where profile.particle_side says).
struct RevolvedWallContact {
  Vec3 normal{};         ///< unit, from the sphere's centre towards the wall
  double overlap_m = 0;  ///< radius minus the distance; > 0 when touching
  Vec3 wall_velocity_m_per_s{};
  double parameter = 0;  ///< along the segment (0 at its first vertex, 1 at its second)
  bool owned = true;     ///< false where a neighbouring segment counts this contact
  MeridianPoint at{};    ///< the sphere's meridian point (its azimuth)
};
[[nodiscard]] RevolvedWallContact revolved_wall_contact(const Wall& profile, std::size_t segment,
                                                        Vec3 centre_m, double radius_m);

/// The number of vertices a profile reports forces at (a polyline's vertices; an arc's two
/// ends).
[[nodiscard]] std::size_t n_profile_vertices(const Wall& profile) noexcept;

}  // namespace hgmf::dem
