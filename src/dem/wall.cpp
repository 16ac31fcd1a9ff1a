#include "dem/wall.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "core/check.hpp"
#include "core/errors.hpp"

namespace hgmf::dem {

double Wall::length_m() const noexcept {
  if (shape == WallShape::arc) return arc.radius_m * arc.sweep_rad;
  double length = 0.0;
  for (std::size_t k = 0; k + 1 < vertices_m.size(); ++k) {
    length += norm(vertices_m[k + 1] - vertices_m[k]);
  }
  return length;
}

Wall make_segment_wall(const Vec2 a_m, const Vec2 b_m, const WallMaterial& material) {
  const Vec2 vertices[] = {a_m, b_m};
  return make_polyline_wall(vertices, material);
}

Wall make_polyline_wall(const std::span<const Vec2> vertices_m, const WallMaterial& material) {
  if (vertices_m.size() < 2) throw InputError("a polyline wall needs at least two vertices");
  Wall wall;
  wall.shape = WallShape::polyline;
  wall.vertices_m.assign(vertices_m.begin(), vertices_m.end());
  wall.vertex_velocity_m_per_s.assign(vertices_m.size(), Vec2{});
  wall.material = material;
  wall.segment_force_N_per_m.assign(wall.n_segments(), Vec2{});
  wall.vertex_force_N_per_m.assign(vertices_m.size(), Vec2{});
  return wall;
}

Wall make_arc_wall(const Arc& arc, const WallMaterial& material) {
  if (!(arc.radius_m > 0.0) || !(arc.sweep_rad > 0.0)) {
    throw InputError("an arc wall needs a positive radius and sweep");
  }
  Wall wall;
  wall.shape = WallShape::arc;
  wall.arc = arc;
  wall.material = material;
  wall.segment_force_N_per_m.assign(1, Vec2{});
  wall.vertex_force_N_per_m.assign(2, Vec2{});
  return wall;
}

WallPoint wall_closest_point(const Wall& wall, const std::size_t segment, const Vec2 point) {
  if (wall.shape == WallShape::arc) {
    const SegmentClosestPoint closest = closest_point_on_arc(point, wall.arc);
    return {closest.point, wall.velocity_m_per_s, closest.parameter};
  }
  HGMF_ASSERT(segment + 1 < wall.vertices_m.size());
  const Vec2 a = wall.vertices_m[segment];
  const Vec2 b = wall.vertices_m[segment + 1];
  const SegmentClosestPoint closest = closest_point_on_segment(point, a, b);
  const double t = closest.parameter;
  const Vec2 velocity = (1.0 - t) * wall.vertex_velocity_m_per_s[segment] +
                        t * wall.vertex_velocity_m_per_s[segment + 1];
  return {closest.point, velocity, t};
}

namespace {

/// Where `point` lies behind the profile, seen from `particle_side` (left or right), and
/// projects inside the segment (or the arc's sweep): the unit normal into the wall there.
/// Nothing beyond a segment's ends: a centre past an end vertex has gone round the
/// profile's edge (over the top of a core, say), not through it, and meets the vertex as a
/// two-sided wall does.
std::optional<Vec2> into_wall_behind(const Wall& profile, const std::size_t segment,
                                     const Vec2 point, const WallPoint& closest,
                                     const ProfileSide particle_side) {
  if (!(closest.parameter > 0.0 && closest.parameter < 1.0)) return std::nullopt;
  if (profile.shape == WallShape::arc) {
    // Counter-clockwise, the left side is the circle's inside.
    const Vec2 offset = point - profile.arc.centre_m;
    const double from_centre = norm(offset);
    const Vec2 outward = from_centre > 0.0 ? offset / from_centre : Vec2{1.0, 0.0};
    if (particle_side == ProfileSide::left) {
      return from_centre >= profile.arc.radius_m ? std::optional<Vec2>(outward) : std::nullopt;
    }
    return from_centre <= profile.arc.radius_m ? std::optional<Vec2>(-outward) : std::nullopt;
  }
  const std::vector<Vec2>& v = profile.vertices_m;
  // The segment j's normal towards the particles (not of unit length).
  const auto towards_particles = [&](const std::size_t j) {
    const Vec2 edge = v[j + 1] - v[j];
    const Vec2 left{-edge.y, edge.x};
    return particle_side == ProfileSide::left ? left : -left;
  };
  const Vec2 normal = towards_particles(segment);
  if (dot(point - v[segment], normal) > 0.0) return std::nullopt;
  // Behind this segment's line but in front of a neighbour it projects onto: the particles'
  // side of a vertex where the profile turns back by more than a right angle (a blade's
  // edge), not the wall's.
  for (const std::size_t j : {segment - 1, segment + 1}) {
    if (j >= v.size() - 1) continue;  // no such segment (segment - 1 wraps for the first)
    const double t = segment_projection_parameter(point, v[j], v[j + 1]);
    if (t >= 0.0 && t <= 1.0 && dot(point - v[j], towards_particles(j)) > 0.0) return std::nullopt;
  }
  return -normal / norm(normal);
}

}  // namespace

ContactGeometry wall_contact_geometry(const Wall& wall, const std::size_t segment, const Vec2 point,
                                      const double radius, const WallPoint& closest) {
  ContactGeometry geometry = disk_point_geometry(point, radius, closest.point_m);
  if (wall.particle_side == ProfileSide::both) return geometry;
  if (const std::optional<Vec2> into_wall =
          into_wall_behind(wall, segment, point, closest, wall.particle_side)) {
    // The centre has passed the line into the wall's solid: the particle overlaps it by its
    // radius plus the centre's depth, along the wall's normal, as it would a half-plane.  The
    // distance alone would give r - depth and the normal towards the line, which pushes the
    // particle on through once the depth is > 0.
    geometry.normal = *into_wall;
    geometry.overlap_m = radius + geometry.distance_m;
  }
  return geometry;
}

bool wall_segment_owns_contact(const Wall& wall, const std::size_t segment, const Vec2 point,
                               const double parameter) {
  if (wall.shape == WallShape::arc) return true;
  if (parameter <= 0.0 && segment > 0) return false;
  if (parameter >= 1.0 && segment + 2 < wall.vertices_m.size()) {
    return segment_projection_parameter(point, wall.vertices_m[segment + 1],
                                        wall.vertices_m[segment + 2]) <= 0.0;
  }
  return true;
}

Box wall_segment_bounds(const Wall& wall, const std::size_t segment) {
  if (wall.shape == WallShape::arc) {
    // The whole circle's box: simple and safe (arcs are few).
    const Vec2 extent{wall.arc.radius_m, wall.arc.radius_m};
    return {wall.arc.centre_m - extent, wall.arc.centre_m + extent};
  }
  const Vec2 a = wall.vertices_m[segment];
  const Vec2 b = wall.vertices_m[segment + 1];
  return {{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
}

void update_wall_velocity(Wall& wall) {
  switch (wall.drive) {
    case WallDrive::fixed:
      wall.velocity_m_per_s = {};
      break;
    case WallDrive::velocity:
      break;
    case WallDrive::servo: {
      const double measured = wall.pushing_force_N_per_m(wall.servo.direction);
      wall.velocity_m_per_s = servo_speed_m_per_s(wall.servo, measured) * wall.servo.direction;
      break;
    }
    case WallDrive::external:
      return;
  }
  std::fill(wall.vertex_velocity_m_per_s.begin(), wall.vertex_velocity_m_per_s.end(),
            wall.velocity_m_per_s);
}

void advance_rigid_wall(Wall& wall, const double time_step_s) {
  if (wall.drive == WallDrive::external || wall.drive == WallDrive::fixed) return;
  const Vec2 step = wall.velocity_m_per_s * time_step_s;
  for (Vec2& vertex : wall.vertices_m) vertex += step;
  wall.arc.centre_m += step;
}

}  // namespace hgmf::dem
