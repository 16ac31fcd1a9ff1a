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

/// Where `point` lies behind the profile, seen from `sphere_side`, and projects inside the
/// segment (or the arc's sweep): the unit normal into the wall there.  Nothing beyond a
/// segment's ends: a centre past an end vertex has gone round the profile's edge (over the
/// top of the core, say), not through it, and meets the vertex as a two-sided wall does.
std::optional<Vec2> into_wall_behind(const Wall& profile, const std::size_t segment,
                                     const Vec2 point, const WallPoint& closest,
                                     const ProfileSide sphere_side) {
  if (sphere_side == ProfileSide::both) return std::nullopt;
  if (!(closest.parameter > 0.0 && closest.parameter < 1.0)) return std::nullopt;
  if (profile.shape == WallShape::arc) {
    // Counter-clockwise, the left side is the circle's inside.
    const Vec2 offset = point - profile.arc.centre_m;
    const double from_centre = norm(offset);
    const Vec2 outward = from_centre > 0.0 ? offset / from_centre : Vec2{1.0, 0.0};
    if (sphere_side == ProfileSide::left) {
      return from_centre >= profile.arc.radius_m ? std::optional<Vec2>(outward) : std::nullopt;
    }
    return from_centre <= profile.arc.radius_m ? std::optional<Vec2>(-outward) : std::nullopt;
  }
  const std::vector<Vec2>& v = profile.vertices_m;
  // The segment j's normal towards the spheres (not of unit length).
  const auto towards_spheres = [&](const std::size_t j) {
    const Vec2 edge = v[j + 1] - v[j];
    const Vec2 left{-edge.y, edge.x};
    return sphere_side == ProfileSide::left ? left : -left;
  };
  const Vec2 normal = towards_spheres(segment);
  if (dot(point - v[segment], normal) > 0.0) return std::nullopt;
  // Behind this segment's line but in front of a neighbour it projects onto: the spheres'
  // side of a vertex where the profile turns back by more than a right angle (a blade's
  // edge), not the wall's.
  for (const std::size_t j : {segment - 1, segment + 1}) {
    if (j >= v.size() - 1) continue;  // no such segment (segment - 1 wraps for the first)
    const double t = segment_projection_parameter(point, v[j], v[j + 1]);
    if (t >= 0.0 && t <= 1.0 && dot(point - v[j], towards_spheres(j)) > 0.0) return std::nullopt;
  }
  return -normal / norm(normal);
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
  wall.sphere_side = sphere_side;
  wall.segment_force.assign(profile.n_segments(), {});
  wall.vertex_force.assign(n_profile_vertices(profile), {});
  return wall;
}

RevolvedWallContact revolved_wall_contact(const Wall& profile, const std::size_t segment,
                                          const Vec3 centre_m, const double radius_m,
                                          const ProfileSide sphere_side) {
  const MeridianPoint at = meridian_point(centre_m);
  const WallPoint closest = wall_closest_point(profile, segment, at.meridian_m);
  ContactGeometry geometry = disk_point_geometry(at.meridian_m, radius_m, closest.point_m);
  if (const std::optional<Vec2> into_wall =
          into_wall_behind(profile, segment, at.meridian_m, closest, sphere_side)) {
    // The centre has passed the profile into the wall's solid: the sphere overlaps it by its
    // radius plus the centre's depth, along the wall's normal, as it would a plane wall
    // (plane_wall.hpp).  The distance alone would give r - depth and the normal towards the
    // line, which pushes the sphere on through once the depth is > 0.
    geometry.normal = *into_wall;
    geometry.overlap_m = radius_m + geometry.distance_m;
  }
  return {from_meridian(at, geometry.normal),
          geometry.overlap_m,
          from_meridian(at, closest.velocity_m_per_s),
          closest.parameter,
          wall_segment_owns_contact(profile, segment, at.meridian_m, closest.parameter),
          at};
}

}  // namespace hgmf::dem
