#include "dem/spheres/revolved_wall.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/narrow_phase.hpp"

namespace hgmf::dem {

namespace {
// The smallest x of an arc: its end points, or centre.x - radius if the sweep passes the
// angle pi (the circle's leftmost point).
double arc_min_x(const Arc& arc) {
  const double end = arc.start_angle_rad + arc.sweep_rad;
  double low = std::min(arc.centre_m.x + arc.radius_m * std::cos(arc.start_angle_rad),
                        arc.centre_m.x + arc.radius_m * std::cos(end));
  const double turns_to_pi = std::ceil((arc.start_angle_rad - pi) / (2.0 * pi));
  if (pi + 2.0 * pi * turns_to_pi <= end) low = std::min(low, arc.centre_m.x - arc.radius_m);
  return low;
}

}  // namespace

std::size_t n_profile_vertices(const Wall& profile) noexcept {
  return profile.shape == WallShape::arc ? 2 : profile.vertices_m.size();
}

RevolvedWall make_revolved_wall(const Wall& profile, const SphereWallMaterial& material,
                                const ProfileSide sphere_side) {
  validate(material);
  if (profile.n_segments() == 0) throw InputError("a revolved wall needs a profile segment");
  const bool left_of_axis = profile.shape == WallShape::arc
                                ? arc_min_x(profile.arc) < 0.0
                                : std::any_of(profile.vertices_m.begin(), profile.vertices_m.end(),
                                              [](const Vec2 v) { return v.x < 0.0; });
  if (left_of_axis) {
    throw InputError("a revolved wall's profile must lie at rho >= 0 (x of the profile >= 0)");
  }
  if (profile.drive == WallDrive::servo) {
    throw InputError("a revolved wall cannot be servo-driven yet (use velocity or external)");
  }
  if (profile.drive == WallDrive::velocity && profile.velocity_m_per_s.x != 0.0) {
    throw InputError(
        "a rigid revolved wall translates along the axis only (velocity_m_per_s.x must be 0)");
  }
  RevolvedWall wall;
  wall.profile = profile;
  wall.material = material;
  wall.profile.particle_side = sphere_side;
  wall.segment_force.assign(profile.n_segments(), {});
  wall.vertex_force.assign(n_profile_vertices(profile), {});
  return wall;
}

RevolvedWallContact revolved_wall_contact(const Wall& profile, const std::size_t segment,
                                          const Vec3 centre_m, const double radius_m) {
  const MeridianPoint at = meridian_point(centre_m);
  const WallPoint closest = wall_closest_point(profile, segment, at.meridian_m);
  const ContactGeometry geometry =
      wall_contact_geometry(profile, segment, at.meridian_m, radius_m, closest);
  return {from_meridian(at, geometry.normal),
          geometry.overlap_m,
          from_meridian(at, closest.velocity_m_per_s),
          closest.parameter,
          wall_segment_owns_contact(profile, segment, at.meridian_m, closest.parameter),
          at};
}

}  // namespace hgmf::dem
