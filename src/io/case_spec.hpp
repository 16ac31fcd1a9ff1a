#pragma once
// The case: every input of a run as a validated value struct, SI inside (temperatures in
// degC).  Each field is declared exactly once, with its key, unit, default, allowed range
// and help text, in case_schema.cpp; default_case() fills a CaseSpec from that table.
#include <cstdint>
#include <string>
#include <vector>

namespace hgmf::io {

/// The AA7075-T6 sheet (docs/material.md).
struct SheetSpec {
  double thickness_m{};
  double blank_diameter_m{};
  std::int64_t n_elements{};
  std::int64_t n_thickness_points{};
  double density_kg_per_m3{};
  double youngs_modulus_20C_Pa{};
  double youngs_modulus_300C_Pa{};
  double poisson_ratio{};
  double r_slope_per_C{};
  double r_intercept{};
  std::string
      flow_model{};  ///< "power_law" (eq. 1 of the source study (docs/material.md)) or "table"
  double strength_coefficient_Pa{};
  double hardening_exponent{};
  double rate_sensitivity{};
  double thermal_softening_per_C{};
  double strain_rate_floor_per_s{};
  std::string
      flow_table_file{};         ///< CSV: temperature_C,strain_rate_per_s,plastic_strain,stress_MPa
  std::string yield_function{};  ///< "hosford", "yld2000" or "hill48"
  double yield_exponent{};       ///< a of Hosford and Yld2000-2d
  double biaxial_yield_ratio{};  ///< sigma_b / sigma_0 of Yld2000-2d
  std::string through_thickness_stress{};  ///< "face_pressures" or "plane_stress"
};

/// Forming-limit curve: Marciniak-Kuczynski or a user table.
struct FlcSpec {
  std::string method{};   ///< or "table"
  double imperfection{};  ///< f0 = t_groove / t_homogeneous
  double strain_rate_per_s{};
  double path_ratio_min{};
  double path_ratio_max{};
  std::int64_t n_path_ratios{};
  double strain_increment{};
  double groove_angle_step_rad{};
  double max_groove_angle_rad{};
  double groove_angle_tolerance_rad{};
  double max_eq_strain{};
  double localization_ratio{};
  std::string table_file{};  ///< CSV: temperature_C,minor_strain,major_strain
};

/// Rigid tools of the conical part (docs/README.md, the default process).
struct ToolsSpec {
  double die_opening_diameter_m{};
  double die_fillet_radius_m{};
  double cone_half_angle_rad{};
  double cone_depth_m{};
  double holder_gap_ratio{};  ///< gap over initial sheet thickness
  double holder_edge_radius_m{};
  double chamber_diameter_m{};
  double sheet_tool_friction{};
  std::string flange_wrinkling{};  ///< "restraint", "indicator" or "off"
};

/// The granule bed, medium 5# NMG (docs/dem.md).
struct BedSpec {
  double height_m{};
  std::vector<double> real_diameters_m{};
  std::vector<double> number_ratio{};
  double size_amplification{};
  double density_kg_per_m3{};
  double normal_stiffness_N_per_m2{};
  double shear_stiffness_N_per_m2{};
  double friction{};
  std::string contact_model{};  ///< or "hertz_mindlin"
  double youngs_modulus_Pa{};
  double poisson_ratio{};
  double local_damping{};
  double viscous_damping_ratio{};
  double wall_normal_stiffness_N_per_m2{};
  double wall_shear_stiffness_N_per_m2{};
  double chamber_wall_friction{};
  double sheet_friction{};
  std::string generation{};  ///< "under_compaction" (Jiang et al. 2003) or "lattice"
  std::int64_t n_layers{};
  double under_compaction{};
  double target_porosity{};
  std::int64_t seed{};
  double gravity_m_per_s2{};
  std::string slice{};  ///< "half" (axis to chamber wall) or "full"
  double time_step_safety{};
  double generation_local_damping{};  ///< PFC local damping during the bed generation
  std::int64_t max_particles{};       ///< refuse a larger bed before making it
  // The round bed: a sector of spheres (docs/dem.md, "The round bed").
  std::string geometry{};           ///< "slice" (the planar 2D slice) or "sector" (spheres)
  double sector_angle_rad{};        ///< Theta
  std::string sector_axis{};        ///< "core" (periodic faces and a core) or "mirror"
  double sphere_target_porosity{};  ///< volume porosity the sphere layers aim at
  double sphere_normal_stiffness_N_per_m{};  ///< 0: not set (a sector bed needs it)
  double sphere_shear_stiffness_N_per_m{};
  double sphere_wall_normal_stiffness_N_per_m{};
  double sphere_wall_shear_stiffness_N_per_m{};
};

/// The forming process (docs/README.md and docs/coupling.md).
struct ProcessSpec {
  double temperature_C{};
  double press_punch_speed_m_per_s{};
  double simulated_punch_speed_m_per_s{};
  double target_forming_height_m{};
  double max_stroke_m{};
  double max_punch_force_N{};
  bool stop_at_fracture{};
  bool stop_at_draw_out{};
};

/// How bed and sheet are coupled (docs/coupling.md).
struct CouplingSpec {
  std::string scheme{};  ///< or "staggered"
  double stroke_increment_m{};
  double settle_ratio{};
  std::int64_t max_settle_steps{};  ///< staggered: DEM steps per increment at most
  double fe_equilibrium_tolerance{};
  std::int64_t max_fe_steps{};      ///< staggered: FE relaxation steps per increment at most
  double record_interval_m{};       ///< concurrent: a history row every this much stroke
  double stage_interval_m{};        ///< a saved stage (sheet.csv, pressure.csv ...) every ...
  double checkpoint_interval_s{};   ///< wall-clock time between checkpoints
  double sheet_damping_fraction{};  ///< sheet damping over its lowest membrane frequency
};

/// `hgmf bulge`: the sheet under a rising uniform pressure (FE only), the fluid-medium
/// baseline.
struct BulgeSpec {
  std::string setup{};  ///< "clamped" (hydraulic bulge test) or "tooling" (the conical part)
  double clamp_diameter_m{};
  double max_pressure_Pa{};
  double pressure_rate_Pa_per_s{};
  double element_size_m{};
  double ramp_periods{};
  double max_pole_height_m{};
  double min_pole_thickness_ratio{};
  std::int64_t n_output_points{};
};

/// `hgmf compress` and `hgmf calibrate`: confined uniaxial compression of the bed in a rigid
/// cylinder (its 2D slice: a box of the cylinder's diameter).
struct CompressionSpec {
  double cylinder_diameter_m{};
  std::int64_t n_particles{};
  std::int64_t n_layers{};
  double indenter_speed_m_per_s{};
  double max_axial_strain{};
  double max_axial_stress_Pa{};
  std::int64_t n_points{};
  double calibration_normal_stiffness_min_N_per_m2{};
  double calibration_normal_stiffness_max_N_per_m2{};
  bool calibrate_shear_stiffness{};
  double calibration_shear_ratio_min{};
  double calibration_shear_ratio_max{};
  std::int64_t calibration_search_steps{};
  std::int64_t calibration_rounds{};
};

/// `hgmf pressure-test`: the pressure-transfer test of docs/dem.md.
struct PressureTestSpec {
  double cylinder_diameter_m{};
  std::int64_t n_particles{};
  std::int64_t n_layers{};
  std::vector<double> loads_Pa{};
  std::int64_t n_radial_sensors{};
  std::int64_t n_axial_sensors{};
  double servo_max_speed_m_per_s{};
};

/// What `hgmf run` writes besides its tables, and how the plots read the results
/// (docs/case_files.md, section [output]).
struct OutputSpec {
  bool vtk{};                      ///< the ParaView series of the saved stages
  std::int64_t vtk_every_stage{};  ///< VTK files at every this many saved stages (and the last)
  bool contacts{};                 ///< contacts_stage<N>.csv, particles_stage<N>.csv
  double pressure_window_beads{};  ///< pressure.csv's averaging window, in mean bead diameters
  double flc_safety_margin{};      ///< the FLD's safety band under the FLC, a fraction of it
};

struct CaseSpec {
  SheetSpec sheet;
  FlcSpec flc;
  ToolsSpec tools;
  BedSpec bed;
  ProcessSpec process;
  CouplingSpec coupling;
  BulgeSpec bulge;
  CompressionSpec compression;
  PressureTestSpec pressure_test;
  OutputSpec output;
};

}  // namespace hgmf::io
