#pragma once
// Narrow phase: exact geometry of a disk against a disk, a line segment or a circular arc.
// Each answers one question (style R3, MercuryDPM's getDistanceAndNormal): the closest
// point of the other body, the unit normal from the disk centre towards it and the
// distance.  Written with vector operations only, so the same forms hold for spheres,
// segments-as-capsules and cylinders in 3D.
#include <algorithm>
#include <cmath>

#include "core/vec2.hpp"

namespace hgmf::dem {

/// Closest point of a segment [a, b] to a point, with the segment parameter t in [0, 1].
struct SegmentClosestPoint {
  Vec2 point;
  double parameter;  ///< 0 at a, 1 at b
};
[[nodiscard]] inline SegmentClosestPoint closest_point_on_segment(const Vec2 point, const Vec2 a,
                                                                  const Vec2 b) noexcept {
  const Vec2 edge = b - a;
  const double length2 = norm2(edge);
  const double t = length2 > 0.0 ? std::clamp(dot(point - a, edge) / length2, 0.0, 1.0) : 0.0;
  return {a + t * edge, t};
}

/// Unclamped projection parameter of a point on the line through a and b.
[[nodiscard]] inline double segment_projection_parameter(const Vec2 point, const Vec2 a,
                                                         const Vec2 b) noexcept {
  const Vec2 edge = b - a;
  const double length2 = norm2(edge);
  return length2 > 0.0 ? dot(point - a, edge) / length2 : 0.0;
}

/// A circular arc: centre, radius, and the counter-clockwise angular range
/// [start_angle, start_angle + sweep] with sweep in (0, 2 pi].
struct Arc {
  Vec2 centre_m{};
  double radius_m = 0.0;
  double start_angle_rad = 0.0;
  double sweep_rad = 0.0;
};

/// Closest point of an arc to a point; the parameter is the fraction of the sweep (0..1).
[[nodiscard]] inline SegmentClosestPoint closest_point_on_arc(const Vec2 point,
                                                              const Arc& arc) noexcept {
  constexpr double two_pi = 6.283185307179586476925;
  const Vec2 offset = point - arc.centre_m;
  double angle = std::atan2(offset.y, offset.x) - arc.start_angle_rad;
  angle -= two_pi * std::floor(angle / two_pi);  // in [0, 2 pi)
  if (angle <= arc.sweep_rad) {
    const double length = norm(offset);
    const Vec2 direction = length > 0.0 ? offset / length : Vec2{1.0, 0.0};
    return {arc.centre_m + arc.radius_m * direction, angle / arc.sweep_rad};
  }
  // Outside the angular range: the nearer end point.
  const Vec2 start = arc.centre_m + arc.radius_m * Vec2{std::cos(arc.start_angle_rad),
                                                        std::sin(arc.start_angle_rad)};
  const double end_angle = arc.start_angle_rad + arc.sweep_rad;
  const Vec2 end = arc.centre_m + arc.radius_m * Vec2{std::cos(end_angle), std::sin(end_angle)};
  return norm2(point - start) <= norm2(point - end) ? SegmentClosestPoint{start, 0.0}
                                                    : SegmentClosestPoint{end, 1.0};
}

/// Contact geometry of a disk (centre, radius) with a body whose closest point is known.
struct ContactGeometry {
  Vec2 normal{};          ///< unit, from the disk centre towards the other body
  double overlap_m = 0;   ///< radius sum minus distance; > 0 when touching
  double distance_m = 0;  ///< centre to closest point (or centre to centre)
};

/// Disk against a point on a wall (segment or arc closest point).
[[nodiscard]] inline ContactGeometry disk_point_geometry(const Vec2 centre, const double radius,
                                                         const Vec2 wall_point) noexcept {
  const Vec2 offset = wall_point - centre;
  const double distance = norm(offset);
  const Vec2 normal = distance > 0.0 ? offset / distance : Vec2{0.0, -1.0};
  return {normal, radius - distance, distance};
}

/// Disk against disk.
[[nodiscard]] inline ContactGeometry disk_disk_geometry(const Vec2 centre_i, const double radius_i,
                                                        const Vec2 centre_j,
                                                        const double radius_j) noexcept {
  const Vec2 offset = centre_j - centre_i;
  const double distance = norm(offset);
  const Vec2 normal = distance > 0.0 ? offset / distance : Vec2{1.0, 0.0};
  return {normal, radius_i + radius_j - distance, distance};
}

}  // namespace hgmf::dem
