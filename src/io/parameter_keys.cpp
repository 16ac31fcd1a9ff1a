#include "io/parameter_keys.hpp"

namespace hgmf::io {

// Each switch names every field (no default: -Wswitch makes a new field without its keys a
// compile error); `count` is the enums' end marker, never thrown.

std::vector<std::string> case_keys(const material::SheetMaterialField field) {
  using F = material::SheetMaterialField;
  switch (field) {
    case F::youngs_modulus_20C:
      return {"sheet.youngs_modulus_20C"};
    case F::youngs_modulus_300C:
      return {"sheet.youngs_modulus_300C"};
    case F::poisson_ratio:
      return {"sheet.poisson_ratio"};
    case F::density:
      return {"sheet.density"};
    case F::r_slope:
      return {"sheet.r_slope"};
    case F::r_intercept:
      return {"sheet.r_intercept"};
    case F::strength_coefficient:
      return {"sheet.strength_coefficient"};
    case F::hardening_exponent:
      return {"sheet.hardening_exponent"};
    case F::rate_sensitivity:
      return {"sheet.rate_sensitivity"};
    case F::thermal_softening:
      return {"sheet.thermal_softening"};
    case F::strain_rate_floor:
      return {"sheet.strain_rate_floor"};
    case F::flow_table:
      return {"sheet.flow_table"};
    case F::yield_function:
      return {"sheet.yield_function"};
    case F::yield_exponent:
      return {"sheet.yield_exponent"};
    case F::biaxial_yield_ratio:
      return {"sheet.biaxial_yield_ratio"};
    case F::temperature:
      return {"process.temperature"};
    case F::strain_rate:
      return {"flc.strain_rate"};
    case F::count:
      break;
  }
  return {};
}

std::vector<std::string> case_keys(const flc::MkField field) {
  using F = flc::MkField;
  switch (field) {
    case F::imperfection:
      return {"flc.imperfection"};
    case F::strain_rate:
      return {"flc.strain_rate"};
    case F::path_ratios:
      return {"flc.path_ratio_min", "flc.path_ratio_max", "flc.path_ratios"};
    case F::groove_angle_step:
      return {"flc.groove_angle_step"};
    case F::max_groove_angle:
      return {"flc.max_groove_angle"};
    case F::groove_angle_tolerance:
      return {"flc.groove_angle_tolerance"};
    case F::strain_increment:
      return {"flc.strain_increment"};
    case F::localization_ratio:
      return {"flc.localization_ratio"};
    case F::max_eq_strain:
      return {"flc.max_strain"};
    case F::count:
      break;
  }
  return {};
}

std::vector<std::string> case_keys(const fe::ToolingField field) {
  using F = fe::ToolingField;
  switch (field) {
    case F::die_opening_diameter:
      return {"tools.die_opening_diameter"};
    case F::die_fillet_radius:
      return {"tools.die_fillet_radius"};
    case F::cone_half_angle:
      return {"tools.cone_half_angle"};
    case F::cone_depth:
      return {"tools.cone_depth"};
    case F::holder_gap:
      return {"tools.holder_gap_ratio", "sheet.thickness"};
    case F::holder_inner_radius:
      return {"tools.chamber_diameter"};
    case F::holder_round_radius:
      return {"tools.holder_edge_radius"};
    case F::blank_diameter:
      return {"sheet.blank_diameter"};
    case F::sheet_thickness:
      return {"sheet.thickness"};
    case F::friction:
      return {"tools.friction"};
    case F::outer_extent:  // the faces reach out to the blank's diameter
      return {"sheet.blank_diameter"};
    case F::count:
      break;
  }
  return {};
}

std::vector<std::string> case_keys(const fe::SheetSolverField field) {
  using F = fe::SheetSolverField;
  switch (field) {
    case F::initial_thickness:
      return {"sheet.thickness"};
    case F::temperature:
      return {"process.temperature"};
    case F::n_thickness_points:
      return {"sheet.thickness_points"};
    case F::time_scale:
      return {"process.simulated_punch_speed", "process.punch_speed"};
    case F::count:
      break;
  }
  return {};
}

std::vector<std::string> case_keys(const fe::BulgeField field) {
  using F = fe::BulgeField;
  switch (field) {
    case F::clamp_radius:
      return {"bulge.clamp_diameter"};
    case F::sheet_thickness:
      return {"sheet.thickness"};
    case F::element_size:
      return {"bulge.element_size"};
    case F::n_thickness_points:
      return {"sheet.thickness_points"};
    case F::max_pressure:
      return {"bulge.max_pressure"};
    case F::pressure_rate:
      return {"bulge.pressure_rate"};
    case F::ramp_periods:
      return {"bulge.ramp_periods"};
    case F::max_pole_height:
      return {"bulge.max_pole_height"};
    case F::min_pole_thickness_ratio:
      return {"bulge.min_pole_thickness_ratio"};
    case F::n_output_points:
      return {"bulge.output_points"};
    case F::count:
      break;
  }
  return {};
}

std::vector<std::string> case_keys(const dem::MaterialField field, const BedBody body) {
  using F = dem::MaterialField;
  const bool wall = body == BedBody::chamber_wall;
  switch (field) {
    case F::normal_stiffness:
      return {wall ? "bed.wall_normal_stiffness" : "bed.normal_stiffness"};
    case F::shear_stiffness:
      return {wall ? "bed.wall_shear_stiffness" : "bed.shear_stiffness"};
    case F::friction:
      return {wall ? "bed.chamber_wall_friction" : "bed.friction"};
    case F::density:
      return {"bed.density"};
    case F::youngs_modulus:  // walls take the beads' E and nu (Hertz-Mindlin)
      return {"bed.youngs_modulus"};
    case F::poisson_ratio:
      return {"bed.poisson_ratio"};
    case F::count:
      break;
  }
  return {};
}

std::vector<std::string> case_keys(const dem::DemSettingsField field) {
  using F = dem::DemSettingsField;
  switch (field) {
    case F::local_damping:
      return {"bed.local_damping"};
    case F::normal_damping_ratio:
    case F::shear_damping_ratio:
      return {"bed.viscous_damping_ratio"};
    case F::gravity:
      return {"bed.gravity"};
    case F::time_step_safety:
      return {"bed.time_step_safety"};
    case F::count:
      break;
  }
  return {};
}

std::vector<std::string> case_keys(const dem::BedGenerationField field,
                                   const BedScenario scenario) {
  using F = dem::BedGenerationField;
  switch (field) {
    case F::diameters:
      return {"bed.particle_diameters"};
    case F::number_ratio:
      return {"bed.number_ratio", "bed.particle_diameters"};
    case F::size_amplification:
      return {"bed.size_amplification"};
    case F::n_layers:
      switch (scenario) {
        case BedScenario::compression:
          return {"compression.layers"};
        case BedScenario::pressure_test:
          return {"pressure_test.layers"};
        case BedScenario::coupled:
          return {"bed.layers"};
      }
      break;
    case F::target_porosity:
      return {"bed.target_porosity"};
    case F::bottom_under_compaction:
      return {"bed.under_compaction", "bed.target_porosity"};
    case F::time_step_safety:
      return {"bed.time_step_safety"};
    case F::local_damping:
      return {"bed.generation_local_damping"};
    case F::count:
      break;
  }
  return {};
}

std::vector<std::string> case_keys(const dem::CalibrationField field) {
  using F = dem::CalibrationField;
  switch (field) {
    case F::normal_stiffness_min:
      return {"compression.calibration_kn_min"};
    case F::normal_stiffness_max:
      return {"compression.calibration_kn_max"};
    case F::shear_ratio_min:
      return {"compression.calibration_ks_ratio_min"};
    case F::shear_ratio_max:
      return {"compression.calibration_ks_ratio_max"};
    case F::n_search_steps:
      return {"compression.calibration_search_steps"};
    case F::n_rounds:
      return {"compression.calibration_rounds"};
    case F::count:
      break;
  }
  return {};
}

std::vector<std::string> case_keys(const coupling::CoupledField field) {
  using F = coupling::CoupledField;
  switch (field) {
    case F::bed_height:
      return {"bed.height"};
    case F::particle_sizes:
      return {"bed.size_amplification", "bed.particle_diameters"};
    case F::chamber:
      return {"tools.chamber_diameter"};
    case F::holder_gap:
      return {"tools.holder_gap_ratio"};
    case F::sheet_thickness:
      return {"sheet.thickness"};
    case F::cone_depth:
      return {"tools.cone_depth"};
    case F::slice:
      return {"bed.slice"};
    case F::max_particles:
      return {"bed.max_particles"};
    case F::n_elements:
      return {"sheet.elements"};
    case F::press_punch_speed:
      return {"process.punch_speed"};
    case F::simulated_punch_speed:
      return {"process.simulated_punch_speed"};
    case F::target_forming_height:
      return {"process.target_forming_height"};
    case F::max_stroke:
      return {"process.max_stroke"};
    case F::stroke_increment:
      return {"coupling.stroke_increment"};
    case F::record_interval:
      return {"coupling.record_interval"};
    case F::stage_interval:
      return {"coupling.stage_interval"};
    case F::max_settle_steps:
      return {"coupling.max_settle_steps"};
    case F::max_fe_steps:
      return {"coupling.max_fe_steps"};
    case F::count:
      break;
  }
  return {};
}

}  // namespace hgmf::io
