#include "fe/conical_tooling.hpp"
#include "fe/input_checks.hpp"

#include <cmath>
#include <string>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace hgmf::fe {

namespace {
double degrees_to_radians(const double degrees) { return degrees * pi / 180.0; }
}  // namespace

void validate(const ConicalToolingParameters& parameters) {
  require_positive(parameters.die_opening_diameter_m, "tooling.die_opening_diameter");
  require_positive(parameters.die_fillet_radius_m, "tooling.die_fillet_radius");
  require_positive(parameters.cone_depth_m, "tooling.cone_depth");
  require_positive(parameters.holder_gap_m, "tooling.holder_gap");
  require_positive(parameters.holder_round_radius_m, "tooling.holder_round_radius");
  require_positive(parameters.blank_diameter_m, "tooling.blank_diameter");
  require_positive(parameters.sheet_thickness_m, "tooling.sheet_thickness");
  if (parameters.friction_coefficient < 0.0) {
    throw InputError({}, 0, "tooling.friction", "must not be negative");
  }
  if (!(parameters.cone_half_angle_deg > 0.0 && parameters.cone_half_angle_deg < 90.0)) {
    throw InputError({}, 0, "tooling.cone_half_angle", "must lie between 0 and 90 degrees");
  }
  const DieGeometry die = die_geometry(parameters);
  if (0.5 * parameters.blank_diameter_m <= die.flat_face_start_radius_m) {
    throw InputError({}, 0, "tooling.blank_diameter",
                     "the blank (" + std::to_string(parameters.blank_diameter_m * 1e3) +
                         " mm) must be larger than the die opening with its fillet (" +
                         std::to_string(2e3 * die.flat_face_start_radius_m) +
                         " mm), or it falls into the die");
  }
  if (parameters.holder_gap_m < parameters.sheet_thickness_m) {
    throw InputError({}, 0, "tooling.holder_gap",
                     "the blank-holder gap (" + std::to_string(parameters.holder_gap_m * 1e3) +
                         " mm) is thinner than the sheet (" +
                         std::to_string(parameters.sheet_thickness_m * 1e3) + " mm)");
  }
  if (parameters.cone_depth_m <= -die.fillet_cone_tangent_point_m.y) {
    throw InputError({}, 0, "tooling.cone_depth", "must be deeper than the entrance fillet");
  }
  if (die.cone_bottom_m.x <= 0.0) {
    throw InputError({}, 0, "tooling.cone_depth", "the cone would close before its depth");
  }
  if (parameters.holder_inner_radius_m + parameters.holder_round_radius_m >=
      parameters.outer_extent_m) {
    throw InputError({}, 0, "tooling.holder_inner_radius", "must lie inside the tool extent");
  }
}

DieGeometry die_geometry(const ConicalToolingParameters& parameters) noexcept {
  const double alpha_rad = degrees_to_radians(parameters.cone_half_angle_deg);
  const double opening_radius_m = 0.5 * parameters.die_opening_diameter_m;
  const double fillet_m = parameters.die_fillet_radius_m;
  DieGeometry die;
  // The fillet is tangent to the face (centre R_D below it) and to the cone wall, whose
  // inward normal makes the angle alpha with the r axis; the tangent point on the wall is
  // at d0/2, so the centre lies R_D (cos alpha, -sin alpha) away from it.
  die.fillet_centre_m = {opening_radius_m + fillet_m * std::cos(alpha_rad), -fillet_m};
  die.flat_face_start_radius_m = die.fillet_centre_m.x;
  die.fillet_cone_tangent_point_m = {opening_radius_m, -fillet_m * (1.0 - std::sin(alpha_rad))};
  const double wall_drop_m = parameters.cone_depth_m + die.fillet_cone_tangent_point_m.y;
  die.cone_bottom_m = {opening_radius_m - wall_drop_m * std::tan(alpha_rad),
                       -parameters.cone_depth_m};
  return die;
}

RigidProfile die_profile(const ConicalToolingParameters& parameters) {
  const double alpha_rad = degrees_to_radians(parameters.cone_half_angle_deg);
  const DieGeometry die = die_geometry(parameters);
  RigidProfile profile;
  profile.name = "die";
  profile.pieces.push_back(
      line_piece({parameters.outer_extent_m, 0.0}, {die.flat_face_start_radius_m, 0.0}));
  // From straight above the centre (90 degrees) anticlockwise to the tangent point on the
  // wall (180 - alpha degrees): a sweep of 90 - alpha degrees, material inside.
  profile.pieces.push_back(arc_piece(die.fillet_centre_m, parameters.die_fillet_radius_m, 0.5 * pi,
                                     0.5 * pi - alpha_rad));
  profile.pieces.push_back(line_piece(die.fillet_cone_tangent_point_m, die.cone_bottom_m));
  return profile;
}

RigidProfile holder_profile(const ConicalToolingParameters& parameters) {
  const double gap_m = parameters.holder_gap_m;
  const double inner_m = parameters.holder_inner_radius_m;
  const double round_m = parameters.holder_round_radius_m;
  const double height_m = 0.05;  // how far the inner edge rises (the chamber wall above)
  RigidProfile profile;
  profile.name = "holder";
  profile.pieces.push_back(line_piece({inner_m, gap_m + height_m}, {inner_m, gap_m + round_m}));
  // From the left of the round's centre (180 degrees) anticlockwise to below it (270).
  profile.pieces.push_back(arc_piece({inner_m + round_m, gap_m + round_m}, round_m, pi, 0.5 * pi));
  profile.pieces.push_back(
      line_piece({inner_m + round_m, gap_m}, {parameters.outer_extent_m, gap_m}));
  return profile;
}

}  // namespace hgmf::fe
