#include "io/tooling_from_case.hpp"

#include "io/parameter_keys.hpp"

namespace hgmf::io {

fe::ConicalToolingParameters make_tooling(const LoadedCase& loaded) {
  const CaseSpec& spec = loaded.spec;
  fe::ConicalToolingParameters tooling;
  tooling.die_opening_diameter_m = spec.tools.die_opening_diameter_m;
  tooling.die_fillet_radius_m = spec.tools.die_fillet_radius_m;
  tooling.cone_half_angle_rad = spec.tools.cone_half_angle_rad;
  tooling.cone_depth_m = spec.tools.cone_depth_m;
  tooling.holder_gap_m = spec.tools.holder_gap_ratio * spec.sheet.thickness_m;
  tooling.holder_inner_radius_m = 0.5 * spec.tools.chamber_diameter_m;
  tooling.holder_round_radius_m = spec.tools.holder_edge_radius_m;
  tooling.blank_diameter_m = spec.sheet.blank_diameter_m;
  tooling.sheet_thickness_m = spec.sheet.thickness_m;
  tooling.friction_coefficient = spec.tools.sheet_tool_friction;
  // Twice the blank's radius: beyond any flange draw-in, inside any sane drawing.
  tooling.outer_extent_m = spec.sheet.blank_diameter_m;
  with_case_keys<fe::ToolingField>(loaded, [&] { fe::validate(tooling); });
  return tooling;
}

}  // namespace hgmf::io
