#include "io/coupled_from_case.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "io/sheet_from_case.hpp"

namespace hgmf::io {

coupling::CoupledSpec make_coupled_spec(const CaseSpec& spec, const int n_threads) {
  coupling::CoupledSpec coupled;
  fe::ConicalToolingParameters& tools = coupled.tooling;
  tools.die_opening_diameter_m = spec.tools.die_opening_diameter_m;
  tools.die_fillet_radius_m = spec.tools.die_fillet_radius_m;
  tools.cone_half_angle_deg = spec.tools.cone_half_angle_rad * 180.0 / pi;
  tools.cone_depth_m = spec.tools.cone_depth_m;
  tools.holder_gap_m = spec.tools.holder_gap_ratio * spec.sheet.thickness_m;
  tools.holder_inner_radius_m = 0.5 * spec.tools.chamber_diameter_m;
  tools.holder_round_radius_m = spec.tools.holder_edge_radius_m;
  tools.blank_diameter_m = spec.sheet.blank_diameter_m;
  tools.sheet_thickness_m = spec.sheet.thickness_m;
  tools.friction_coefficient = spec.tools.sheet_tool_friction;
  tools.outer_extent_m = std::max(tools.outer_extent_m, spec.sheet.blank_diameter_m);

  coupled.sheet.material = make_sheet_material(spec);
  coupled.sheet.n_elements = static_cast<int>(spec.sheet.n_elements);
  coupled.sheet.n_thickness_points = static_cast<int>(spec.sheet.n_thickness_points);

  coupling::BedParameters& bed = coupled.bed;
  const BedSpec& b = spec.bed;
  if (b.slice != "half") {
    throw InputError({}, 0, "bed.slice",
                     "the coupled run builds the half slice (axis to chamber wall) only; set "
                     "bed.slice = \"half\"");
  }
  bed.height_m = b.height_m;
  bed.diameters_m.clear();
  for (const double d : b.real_diameters_m) bed.diameters_m.push_back(d * b.size_amplification);
  bed.number_ratio = b.number_ratio;
  bed.particle.normal_stiffness_N_per_m2 = b.normal_stiffness_N_per_m2;
  bed.particle.shear_stiffness_N_per_m2 = b.shear_stiffness_N_per_m2;
  bed.particle.friction = b.friction;
  bed.particle.density_kg_per_m3 = b.density_kg_per_m3;
  bed.particle.youngs_modulus_Pa = b.youngs_modulus_Pa;
  bed.particle.poisson_ratio = b.poisson_ratio;
  if (b.contact_model == "hertz_mindlin") {
    bed.contact_model = dem::HertzMindlinModel{};
  } else {
    bed.contact_model = dem::LinearModel{};
  }
  bed.damping.local_damping = b.local_damping;
  bed.damping.normal_damping_ratio = b.viscous_damping_ratio;
  bed.damping.shear_damping_ratio = b.viscous_damping_ratio;
  bed.wall_normal_stiffness_N_per_m2 = b.wall_normal_stiffness_N_per_m2;
  bed.wall_shear_stiffness_N_per_m2 = b.wall_shear_stiffness_N_per_m2;
  bed.chamber_wall_friction = b.chamber_wall_friction;
  bed.sheet_friction = b.sheet_friction;
  bed.gravity_m_per_s2 = b.gravity_m_per_s2;
  bed.seed = static_cast<std::uint64_t>(b.seed);
  bed.time_step_safety = b.time_step_safety;

  coupling::ProcessParameters& process = coupled.process;
  process.temperature_C = spec.process.temperature_C;
  process.press_punch_speed_m_per_s = spec.process.press_punch_speed_m_per_s;
  process.simulated_punch_speed_m_per_s = spec.process.simulated_punch_speed_m_per_s;
  process.limits.target_forming_height_m = spec.process.target_forming_height_m;
  process.limits.max_stroke_m = spec.process.max_stroke_m;
  process.limits.max_punch_force_N = spec.process.max_punch_force_N;
  process.limits.stop_at_fracture = spec.process.stop_at_fracture;

  coupling::CouplingParameters& c = coupled.coupling;
  c.scheme = spec.coupling.scheme == "staggered" ? coupling::CouplingScheme::staggered
                                                 : coupling::CouplingScheme::concurrent;
  c.stroke_increment_m = spec.coupling.stroke_increment_m;
  c.settle_ratio = spec.coupling.settle_ratio;
  c.fe_equilibrium_tolerance = spec.coupling.fe_equilibrium_tolerance;
  c.record_interval_m = spec.coupling.record_interval_m;
  c.stage_interval_m = spec.coupling.stage_interval_m;
  c.checkpoint_interval_s = spec.coupling.checkpoint_interval_s;
  c.sheet_damping_fraction = spec.coupling.sheet_damping_fraction;
  coupled.n_threads = n_threads;
  coupling::validate(coupled);
  return coupled;
}

}  // namespace hgmf::io
