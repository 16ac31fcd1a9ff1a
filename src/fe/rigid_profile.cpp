#include "fe/rigid_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.hpp"

namespace hgmf::fe {

ProfilePiece line_piece(const Vec2 start_m, const Vec2 end_m) {
  ProfilePiece piece;
  piece.kind = ProfilePiece::Kind::line;
  piece.start_m = start_m;
  piece.end_m = end_m;
  return piece;
}

ProfilePiece arc_piece(const Vec2 centre_m, const double radius_m, const double start_angle_rad,
                       const double sweep_rad) {
  ProfilePiece piece;
  piece.kind = ProfilePiece::Kind::arc;
  piece.centre_m = centre_m;
  piece.radius_m = radius_m;
  piece.start_angle_rad = start_angle_rad;
  piece.sweep_rad = sweep_rad;
  const double end_angle_rad = start_angle_rad + sweep_rad;
  piece.start_direction = {std::cos(start_angle_rad), std::sin(start_angle_rad)};
  piece.end_direction = {std::cos(end_angle_rad), std::sin(end_angle_rad)};
  piece.start_m = centre_m + radius_m * piece.start_direction;
  piece.end_m = centre_m + radius_m * piece.end_direction;
  return piece;
}

namespace {

// Material on the left of the direction of travel: the outward normal is the direction
// turned clockwise, -perp(direction).
SurfaceDistance distance_to_line(const ProfilePiece& piece, const Vec2 point_m) noexcept {
  const Vec2 chord = piece.end_m - piece.start_m;
  const double length_m = norm(chord);
  const Vec2 direction = chord / length_m;
  const Vec2 outward = -perp(direction);
  const double along_m = std::clamp(dot(point_m - piece.start_m, direction), 0.0, length_m);
  SurfaceDistance result;
  result.closest_point_m = piece.start_m + direction * along_m;
  result.outward_normal = outward;
  const Vec2 offset = point_m - result.closest_point_m;
  const double distance_m = norm(offset);
  // Inside the span the distance is along the normal; past an end it is to the end point,
  // signed by the side of the line.
  result.gap_m = dot(offset, outward) >= 0.0 ? distance_m : -distance_m;
  return result;
}

SurfaceDistance distance_to_arc(const ProfilePiece& piece, const Vec2 point_m) noexcept {
  const Vec2 from_centre = point_m - piece.centre_m;
  // Where the point lies along the sweep: before the start (< 0), within it, or past the
  // end (> 1).  Arcs of at most a half turn (all tool fillets) decide it with two cross
  // products; longer arcs need the angle.
  double fraction = 0.5;
  const double sense = piece.sweep_rad >= 0.0 ? 1.0 : -1.0;
  if (std::abs(piece.sweep_rad) <= pi) {
    const bool after_start = sense * cross(piece.start_direction, from_centre) >= 0.0;
    const bool before_end = sense * cross(from_centre, piece.end_direction) >= 0.0;
    if (!(after_start && before_end)) {
      // Outside the sector: nearer to whichever end point is closer.
      fraction = norm2(point_m - piece.start_m) <= norm2(point_m - piece.end_m) ? -1.0 : 2.0;
    }
  } else {
    const double angle_rad = std::atan2(from_centre.y, from_centre.x);
    // Angle from the start in the sweep's sense, centred on the arc's middle so that points
    // beyond either end come out below 0 or above the sweep.
    const double relative_rad =
        std::remainder(angle_rad - piece.start_angle_rad - 0.5 * piece.sweep_rad, 2.0 * pi) +
        0.5 * piece.sweep_rad;
    fraction = relative_rad / piece.sweep_rad;
  }
  // An anticlockwise arc has its material inside the circle (a convex tool corner), a
  // clockwise one outside (a concave corner).
  const double inside_sign = piece.sweep_rad >= 0.0 ? 1.0 : -1.0;
  SurfaceDistance result;
  if (fraction >= 0.0 && fraction <= 1.0) {
    const double distance_m = norm(from_centre);
    const Vec2 radial = distance_m > 0.0 ? from_centre / distance_m : Vec2{1.0, 0.0};
    result.closest_point_m = piece.centre_m + radial * piece.radius_m;
    result.outward_normal = radial * inside_sign;
    result.gap_m = (distance_m - piece.radius_m) * inside_sign;
    return result;
  }
  const Vec2 end_point = fraction < 0.0 ? piece.start_m : piece.end_m;
  const Vec2 radial = (end_point - piece.centre_m) / piece.radius_m;
  result.closest_point_m = end_point;
  result.outward_normal = radial * inside_sign;
  const Vec2 offset = point_m - end_point;
  const double distance_m = norm(offset);
  result.gap_m = dot(offset, result.outward_normal) >= 0.0 ? distance_m : -distance_m;
  return result;
}

}  // namespace

SurfaceDistance distance_to_piece(const ProfilePiece& piece, const Vec2 point_m) noexcept {
  return piece.kind == ProfilePiece::Kind::line ? distance_to_line(piece, point_m)
                                                : distance_to_arc(piece, point_m);
}

SurfaceDistance distance_to_profile(const RigidProfile& profile, const Vec2 point_m) noexcept {
  SurfaceDistance nearest;
  nearest.gap_m = std::numeric_limits<double>::infinity();
  for (const ProfilePiece& piece : profile.pieces) {
    const SurfaceDistance candidate = distance_to_piece(piece, point_m);
    if (std::abs(candidate.gap_m) < std::abs(nearest.gap_m)) nearest = candidate;
  }
  return nearest;
}

std::vector<Vec2> sample_profile(const RigidProfile& profile, const double spacing_m) {
  std::vector<Vec2> points;
  for (const ProfilePiece& piece : profile.pieces) {
    const double length_m = piece.kind == ProfilePiece::Kind::line
                                ? norm(piece.end_m - piece.start_m)
                                : std::abs(piece.sweep_rad) * piece.radius_m;
    const int n_segments = std::max(1, static_cast<int>(std::ceil(length_m / spacing_m)));
    for (int k = points.empty() ? 0 : 1; k <= n_segments; ++k) {
      const double fraction = static_cast<double>(k) / static_cast<double>(n_segments);
      if (piece.kind == ProfilePiece::Kind::line) {
        points.push_back(piece.start_m + (piece.end_m - piece.start_m) * fraction);
      } else {
        const double angle_rad = piece.start_angle_rad + piece.sweep_rad * fraction;
        points.push_back(piece.centre_m +
                         piece.radius_m * Vec2{std::cos(angle_rad), std::sin(angle_rad)});
      }
    }
  }
  return points;
}

}  // namespace hgmf::fe
