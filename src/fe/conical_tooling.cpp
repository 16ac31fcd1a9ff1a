#include "fe/conical_tooling.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace hgmf::fe {

void validate(const ConicalToolingParameters& parameters) {
  using Field = ToolingField;
  const auto require = [](const bool ok, std::vector<Field> fields, const std::string& what) {
    if (!ok) throw ParameterError<Field>(std::move(fields), what);
  };
  const auto require_positive = [&](const double value, const Field field, const char* what) {
    require(std::isfinite(value) && value > 0.0, {field},
            fmt::format("the {} must be positive, got {} m", what, value));
  };
  require_positive(parameters.die_opening_diameter_m, Field::die_opening_diameter,
                   "die opening diameter");
  require_positive(parameters.die_fillet_radius_m, Field::die_fillet_radius, "die fillet radius");
  require_positive(parameters.cone_depth_m, Field::cone_depth, "cone depth");
  require_positive(parameters.holder_gap_m, Field::holder_gap, "blank-holder gap");
  require_positive(parameters.holder_round_radius_m, Field::holder_round_radius,
                   "round of the holder's inner edge");
  require_positive(parameters.holder_inner_radius_m, Field::holder_inner_radius,
                   "holder's inner radius");
  require_positive(parameters.blank_diameter_m, Field::blank_diameter, "blank diameter");
  require_positive(parameters.sheet_thickness_m, Field::sheet_thickness, "sheet thickness");
  require(parameters.friction_coefficient >= 0.0, {Field::friction},
          fmt::format("the friction coefficient must not be negative, got {}",
                      parameters.friction_coefficient));
  require(parameters.cone_half_angle_rad >= 0.0 && parameters.cone_half_angle_rad < 0.5 * pi,
          {Field::cone_half_angle},
          fmt::format("the cone's half angle must lie in [0, 90) degrees, got {} degrees",
                      parameters.cone_half_angle_rad * 180.0 / pi));
  const DieGeometry die = die_geometry(parameters);
  require(0.5 * parameters.blank_diameter_m > die.flat_face_start_radius_m,
          {Field::blank_diameter, Field::die_opening_diameter, Field::die_fillet_radius,
           Field::cone_half_angle},
          fmt::format("a blank of {} mm does not reach the die face, which begins at a diameter "
                      "of {:.2f} mm",
                      parameters.blank_diameter_m * 1e3, 2e3 * die.flat_face_start_radius_m));
  require(parameters.holder_gap_m >= parameters.sheet_thickness_m,
          {Field::holder_gap, Field::sheet_thickness},
          fmt::format("the blank-holder gap ({:.4g} mm) is thinner than the sheet ({:.4g} mm)",
                      parameters.holder_gap_m * 1e3, parameters.sheet_thickness_m * 1e3));
  require(parameters.cone_depth_m > -die.fillet_cone_tangent_point_m.y,
          {Field::cone_depth, Field::die_fillet_radius, Field::cone_half_angle},
          fmt::format("the cone ({} mm deep) must be deeper than the entrance fillet ({:.3g} mm)",
                      parameters.cone_depth_m * 1e3, -die.fillet_cone_tangent_point_m.y * 1e3));
  require(die.cone_bottom_m.x > 0.0,
          {Field::cone_depth, Field::die_opening_diameter, Field::cone_half_angle},
          "the cone closes before its depth; make it shallower or the die wider");
  require(
      parameters.holder_inner_radius_m >= 0.5 * parameters.die_opening_diameter_m,
      {Field::holder_inner_radius, Field::die_opening_diameter},
      fmt::format("the chamber ({} mm across) is narrower than the die opening ({} mm)",
                  2e3 * parameters.holder_inner_radius_m, parameters.die_opening_diameter_m * 1e3));
  require(parameters.holder_inner_radius_m < 0.5 * parameters.blank_diameter_m,
          {Field::holder_inner_radius, Field::blank_diameter},
          fmt::format("the chamber ({} mm across) is wider than the blank ({} mm): the blank "
                      "holder would not clamp it",
                      2e3 * parameters.holder_inner_radius_m, parameters.blank_diameter_m * 1e3));
  require(parameters.holder_inner_radius_m + parameters.holder_round_radius_m <
              parameters.outer_extent_m,
          {Field::holder_round_radius, Field::holder_inner_radius, Field::outer_extent},
          fmt::format("the holder's inner edge with its round ({:.4g} mm) must lie inside the "
                      "tools' extent ({:.4g} mm)",
                      (parameters.holder_inner_radius_m + parameters.holder_round_radius_m) * 1e3,
                      parameters.outer_extent_m * 1e3));
}

DieGeometry die_geometry(const ConicalToolingParameters& parameters) noexcept {
  const double alpha_rad = parameters.cone_half_angle_rad;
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
  const double alpha_rad = parameters.cone_half_angle_rad;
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
