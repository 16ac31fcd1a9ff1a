#pragma once
// Walls: rigid line segments, polylines and circular arcs, and deformable polylines whose
// vertices are set from outside (the sheet in the coupled run).  A wall answers one query,
// the closest point of one of its segments to a point with the wall's velocity there
// (style R3); the contact law is the same as for particle pairs.  Every wall reports the
// force the particles exert on it, per segment and per vertex.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "core/vec2.hpp"
#include "dem/material.hpp"
#include "dem/narrow_phase.hpp"
#include "dem/servo.hpp"

namespace hgmf::dem {

/// How a wall moves.
enum class WallDrive {
  fixed,     ///< does not move
  velocity,  ///< rigid translation at Wall::velocity_m_per_s
  servo,     ///< rigid translation at the servo speed (servo.hpp), along servo.direction
  external,  ///< polyline whose vertex positions and velocities the caller sets each step
};

enum class WallShape { polyline, arc };

/// The side of a wall the particles are on, walking it from its first vertex to its last
/// (an arc: counter-clockwise).  In the plane (x to the right, y up; the meridian plane of a
/// wall of revolution: x = rho) `left` is the side of the normal (-t_y, t_x) of the
/// direction of travel t, `right` that of (t_y, -t_x).  `both`: a two-sided wall (a capsule
/// of zero radius).
enum class ProfileSide : unsigned char { both, left, right };

/// The closest point of one wall segment to a point.
struct WallPoint {
  Vec2 point_m;
  Vec2 velocity_m_per_s;
  double parameter;  ///< along the segment (0 at its first vertex, 1 at its second)
};

struct Wall {
  WallShape shape = WallShape::polyline;
  std::vector<Vec2> vertices_m;               ///< polyline vertices (open chain)
  std::vector<Vec2> vertex_velocity_m_per_s;  ///< polyline vertex velocities
  Arc arc{};                                  ///< arc geometry (shape == arc)
  WallMaterial material{};
  WallDrive drive = WallDrive::fixed;
  Vec2 velocity_m_per_s{};  ///< rigid-wall velocity (drive velocity; the servo writes it)
  ServoControl servo{};
  bool active = true;  ///< removed walls stay in the list (ids stay valid) but do nothing
  /// Where the particles are.  With `left` or `right` the wall is one-sided: a particle
  /// whose centre has passed the line (projecting inside a segment, or inside an arc's
  /// sweep) overlaps it by its radius plus the centre's depth behind the line, along the
  /// wall's normal, so the wall pushes it back.  With `both` the overlap is the radius minus
  /// the distance either way: past an overlap of one radius the normal flips and the wall
  /// pushes the particle on through.
  ProfileSide particle_side = ProfileSide::both;

  // Results of the last step: forces the particles exert on the wall [N/m].
  Vec2 force_N_per_m{};
  std::vector<Vec2> segment_force_N_per_m;
  std::vector<Vec2> vertex_force_N_per_m;  ///< each contact force split linearly between
                                           ///< its segment's two vertices
  std::size_t n_contacts = 0;

  [[nodiscard]] std::size_t n_segments() const noexcept {
    return shape == WallShape::arc ? 1 : (vertices_m.size() < 2 ? 0 : vertices_m.size() - 1);
  }
  /// Compressive force along the servo direction: -F . direction (the bed pushes back).
  [[nodiscard]] double pushing_force_N_per_m(Vec2 direction) const noexcept {
    return -dot(force_N_per_m, direction);
  }
  /// Length of the wall [m] (polyline length or arc length).
  [[nodiscard]] double length_m() const noexcept;
};

/// A rigid line segment from a to b.  Contact is two-sided (a capsule of zero radius).
[[nodiscard]] Wall make_segment_wall(Vec2 a_m, Vec2 b_m, const WallMaterial& material);
/// A rigid (or, with drive = external, deformable) open polyline.
[[nodiscard]] Wall make_polyline_wall(std::span<const Vec2> vertices_m,
                                      const WallMaterial& material);
/// A rigid circular arc.
[[nodiscard]] Wall make_arc_wall(const Arc& arc, const WallMaterial& material);

/// Closest point of segment `segment` of `wall` to `point`.
[[nodiscard]] WallPoint wall_closest_point(const Wall& wall, std::size_t segment, Vec2 point);

/// A disk of `radius` at `point` against segment `segment` whose closest point is `closest`
/// (wall_closest_point): disk_point_geometry, and, for a one-sided wall (particle_side),
/// the push back of a centre behind the line.  In front of the wall, and past a segment's
/// end vertices, it is disk_point_geometry itself, bit for bit.
[[nodiscard]] ContactGeometry wall_contact_geometry(const Wall& wall, std::size_t segment,
                                                    Vec2 point, double radius,
                                                    const WallPoint& closest);

/// At a convex vertex of a polyline two segments meet the same closest point; only one of
/// them may count it.  A contact at the start vertex of a segment belongs to the previous
/// segment; one at the end vertex belongs to this segment unless the point projects into
/// the next one (then the next segment's interior contact is the real one).
[[nodiscard]] bool wall_segment_owns_contact(const Wall& wall, std::size_t segment, Vec2 point,
                                             double parameter);

/// Axis-aligned bounding box of a segment of a wall.
struct Box {
  Vec2 low;
  Vec2 high;
};
[[nodiscard]] Box wall_segment_bounds(const Wall& wall, std::size_t segment);

/// The servo and prescribed-velocity update, and the rigid motion over one step.
/// measured forces are those of the previous step.
void update_wall_velocity(Wall& wall);
void advance_rigid_wall(Wall& wall, double time_step_s);

}  // namespace hgmf::dem
