#pragma once
// A rigid tool as an analytical profile in the r-z plane: a chain of straight lines and
// circular arcs.  The tool's material lies on the LEFT of the direction of travel along
// the chain; the open side (where the sheet is) is on its right.  A tool answers one
// geometric question (MercuryDPM's getDistanceAndNormal idea, style R3): the signed
// distance of a point to its surface (> 0 in the open, < 0 inside the material), with the
// outward normal and the closest surface point.
#include <string>
#include <vector>

#include "core/vec2.hpp"

namespace hgmf::fe {

/// One piece of a profile: a line from `start_m` to `end_m`, or an arc about `centre_m`.
struct ProfilePiece {
  enum class Kind { line, arc };
  Kind kind = Kind::line;
  Vec2 start_m;                  ///< line start (both kinds: where the piece begins)
  Vec2 end_m;                    ///< line end (both kinds: where the piece ends)
  Vec2 centre_m;                 ///< arc centre
  double radius_m = 0.0;         ///< arc radius
  double start_angle_rad = 0.0;  ///< arc: angle of start_m seen from the centre
  double sweep_rad = 0.0;        ///< arc: signed sweep, > 0 anticlockwise (material inside)
  Vec2 start_direction{1, 0};    ///< arc: unit vector from the centre to start_m
  Vec2 end_direction{1, 0};      ///< arc: unit vector from the centre to end_m
};

[[nodiscard]] ProfilePiece line_piece(Vec2 start_m, Vec2 end_m);
/// Arc about `centre_m` from `start_angle_rad` through the signed `sweep_rad`.
[[nodiscard]] ProfilePiece arc_piece(Vec2 centre_m, double radius_m, double start_angle_rad,
                                     double sweep_rad);

/// Answer of the distance query.
struct SurfaceDistance {
  double gap_m = 0.0;         ///< signed distance, > 0 in the open, < 0 inside the tool
  Vec2 outward_normal{0, 1};  ///< unit normal of the surface pointing into the open
  Vec2 closest_point_m;       ///< nearest point on the surface
};

/// Signed distance of `point_m` to one piece.  Beyond a line's ends the distance is to the
/// end point; beyond an arc's ends likewise.
[[nodiscard]] SurfaceDistance distance_to_piece(const ProfilePiece& piece, Vec2 point_m) noexcept;

struct RigidProfile {
  std::string name;
  std::vector<ProfilePiece> pieces;  ///< chained end to start, tangent-continuous
};

/// Signed distance to the whole profile: that of its nearest piece.  For the
/// tangent-continuous chains used here the nearest piece gives the correct sign.
[[nodiscard]] SurfaceDistance distance_to_profile(const RigidProfile& profile,
                                                  Vec2 point_m) noexcept;

/// Points along the profile every `spacing_m` (for drawing and output).
[[nodiscard]] std::vector<Vec2> sample_profile(const RigidProfile& profile, double spacing_m);

}  // namespace hgmf::fe
