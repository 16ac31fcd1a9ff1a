#include "io/bed_from_case.hpp"

#include "core/errors.hpp"

namespace hgmf::io {

dem::Material make_bed_material(const CaseSpec& spec) {
  const BedSpec& bed = spec.bed;
  dem::Material material;
  material.normal_stiffness_N_per_m2 = bed.normal_stiffness_N_per_m2;
  material.shear_stiffness_N_per_m2 = bed.shear_stiffness_N_per_m2;
  material.friction = bed.friction;
  material.density_kg_per_m3 = bed.density_kg_per_m3;
  material.youngs_modulus_Pa = bed.youngs_modulus_Pa;
  material.poisson_ratio = bed.poisson_ratio;
  return material;
}

dem::WallMaterial make_chamber_wall_material(const CaseSpec& spec) {
  const BedSpec& bed = spec.bed;
  dem::WallMaterial wall;
  wall.normal_stiffness_N_per_m2 = bed.wall_normal_stiffness_N_per_m2;
  wall.shear_stiffness_N_per_m2 = bed.wall_shear_stiffness_N_per_m2;
  wall.friction = bed.chamber_wall_friction;
  wall.youngs_modulus_Pa = bed.youngs_modulus_Pa;
  wall.poisson_ratio = bed.poisson_ratio;
  return wall;
}

dem::DampingParams make_damping(const CaseSpec& spec) {
  dem::DampingParams damping;
  damping.local_damping = spec.bed.local_damping;
  // The viscous contact damping ratio acts on the normal and the shear motion alike.
  damping.normal_damping_ratio = spec.bed.viscous_damping_ratio;
  damping.shear_damping_ratio = spec.bed.viscous_damping_ratio;
  return damping;
}

dem::ContactModel make_contact_model(const CaseSpec& spec) {
  if (spec.bed.contact_model == "hertz_mindlin") return dem::HertzMindlinModel{};
  return dem::LinearModel{};
}

dem::BoxBedParams make_box_bed_params(const CaseSpec& spec, const double width_m,
                                      const std::int64_t n_particles, const std::int64_t n_layers) {
  dem::BoxBedParams box;
  box.material = make_bed_material(spec);
  box.wall = make_chamber_wall_material(spec);
  box.damping = make_damping(spec);
  box.contact_model = make_contact_model(spec);
  box.width_m = width_m;
  box.n_particles = static_cast<std::size_t>(n_particles);
  box.n_layers = static_cast<std::size_t>(n_layers);
  box.seed = static_cast<std::uint64_t>(spec.bed.seed);
  box.size_amplification = spec.bed.size_amplification;
  box.real_diameters_m = spec.bed.real_diameters_m;
  box.number_ratio = spec.bed.number_ratio;
  box.bottom_under_compaction = spec.bed.under_compaction;
  box.gravity_m_per_s2 = {0.0, -spec.bed.gravity_m_per_s2};
  box.time_step_safety = spec.bed.time_step_safety;
  return box;
}

dem::ConfinedCompressionParams make_compression_params(const CaseSpec& spec) {
  const CompressionSpec& in = spec.compression;
  dem::ConfinedCompressionParams params;
  params.box = make_box_bed_params(spec, in.cylinder_diameter_m, in.n_particles, in.n_layers);
  params.indenter_speed_m_per_s = in.indenter_speed_m_per_s;
  params.max_axial_strain = in.max_axial_strain;
  params.max_axial_stress_Pa = in.max_axial_stress_Pa;
  params.n_points = static_cast<std::size_t>(in.n_points);
  return params;
}

dem::CalibrationParams make_calibration_params(const CaseSpec& spec) {
  const CompressionSpec& in = spec.compression;
  if (in.calibration_normal_stiffness_min_N_per_m2 >= in.calibration_normal_stiffness_max_N_per_m2)
    throw InputError({}, 0, "compression.calibration_kn_min",
                     "must be below compression.calibration_kn_max");
  if (in.calibration_shear_ratio_min >= in.calibration_shear_ratio_max)
    throw InputError({}, 0, "compression.calibration_ks_ratio_min",
                     "must be below compression.calibration_ks_ratio_max");
  dem::CalibrationParams params;
  params.compression = make_compression_params(spec);
  params.normal_stiffness_min_N_per_m2 = in.calibration_normal_stiffness_min_N_per_m2;
  params.normal_stiffness_max_N_per_m2 = in.calibration_normal_stiffness_max_N_per_m2;
  params.fit_shear_stiffness = in.calibrate_shear_stiffness;
  params.shear_ratio_min = in.calibration_shear_ratio_min;
  params.shear_ratio_max = in.calibration_shear_ratio_max;
  params.n_search_steps = static_cast<std::size_t>(in.calibration_search_steps);
  params.n_rounds = static_cast<std::size_t>(in.calibration_rounds);
  return params;
}

dem::PressureTransferParams make_pressure_test_params(const CaseSpec& spec) {
  const PressureTestSpec& in = spec.pressure_test;
  dem::PressureTransferParams params;
  params.box = make_box_bed_params(spec, in.cylinder_diameter_m, in.n_particles, in.n_layers);
  params.loads_Pa = in.loads_Pa;
  params.n_radial_sensors = static_cast<std::size_t>(in.n_radial_sensors);
  params.n_axial_sensors = static_cast<std::size_t>(in.n_axial_sensors);
  params.servo_max_speed_m_per_s = in.servo_max_speed_m_per_s;
  return params;
}

}  // namespace hgmf::io
