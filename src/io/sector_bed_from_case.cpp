#include "io/sector_bed_from_case.hpp"

#include <algorithm>
#include <string>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/spheres/sphere_bed_generation.hpp"
#include "io/bed_from_case.hpp"

namespace hgmf::io {

namespace {

double largest_bead_diameter_m(const BedSpec& bed) {
  double largest = 0.0;
  for (const double d : bed.real_diameters_m) largest = std::max(largest, d);
  return bed.size_amplification * largest;
}

dem::SectorAxis sector_axis(const BedSpec& bed) {
  return bed.sector_axis == "core" ? dem::SectorAxis::core : dem::SectorAxis::mirror;
}

}  // namespace

dem::SectorBedParams make_sector_bed_params(const LoadedCase& loaded,
                                            const dem::BedGenerationParams& schedule,
                                            const double cylinder_diameter_m,
                                            const std::size_t n_particles) {
  const BedSpec& bed = loaded.spec.bed;
  for (const char* key : {"bed.sphere_normal_stiffness", "bed.sphere_shear_stiffness"}) {
    const double value = std::string(key) == "bed.sphere_normal_stiffness"
                             ? bed.sphere_normal_stiffness_N_per_m
                             : bed.sphere_shear_stiffness_N_per_m;
    if (!(value > 0.0)) {
      fail_at(loaded, {key, "bed.geometry"},
              fmt::format("a sector bed (bed.geometry = \"sector\") needs {} > 0 N/m: the "
                          "sphere stiffnesses are not the slice's (N/m^2) and are not derived "
                          "from them; fit them to a confined-compression curve",
                          key),
              true);
    }
  }
  if (!(bed.sphere_target_porosity * (1.0 + bed.under_compaction) < 1.0)) {
    fail_at(loaded, {"bed.sphere_target_porosity", "bed.under_compaction"},
            fmt::format("the lowest layer's porosity {} x (1 + {}) must stay below 1",
                        bed.sphere_target_porosity, bed.under_compaction));
  }
  dem::SectorBedParams params;
  params.material = {bed.sphere_normal_stiffness_N_per_m,
                     bed.sphere_shear_stiffness_N_per_m,
                     bed.friction,
                     bed.density_kg_per_m3,
                     bed.youngs_modulus_Pa,
                     bed.poisson_ratio};
  // 0: the sphere's stiffness (assumed, as for disks).
  params.wall = {
      bed.sphere_wall_normal_stiffness_N_per_m > 0.0 ? bed.sphere_wall_normal_stiffness_N_per_m
                                                     : bed.sphere_normal_stiffness_N_per_m,
      bed.sphere_wall_shear_stiffness_N_per_m > 0.0 ? bed.sphere_wall_shear_stiffness_N_per_m
                                                    : bed.sphere_shear_stiffness_N_per_m,
      bed.chamber_wall_friction, bed.youngs_modulus_Pa, bed.poisson_ratio};
  const dem::DemSettings slice = make_dem_settings(loaded);
  params.settings.contact_model = slice.contact_model;
  params.settings.damping = slice.damping;
  params.settings.gravity_m_per_s2 = {0.0, -bed.gravity_m_per_s2, 0.0};
  params.settings.time_step_safety = bed.time_step_safety;
  params.bed = schedule;
  params.bed.n_particles = n_particles;
  params.bed.target_porosity = bed.sphere_target_porosity;
  params.radius_m = 0.5 * cylinder_diameter_m;
  params.sector_angle_rad = bed.sector_angle_rad;
  params.axis = sector_axis(bed);
  try {
    (void)dem::make_sector_container(params.radius_m, 0.0, 1.0, params.sector_angle_rad,
                                     params.axis, largest_bead_diameter_m(bed));
  } catch (const InputError& error) {
    fail_at(loaded, {"bed.sector_angle", "bed.sector_axis", "bed.geometry"}, error.what());
  }
  return params;
}

dem::SectorCompressionParams make_sector_compression_params(
    const LoadedCase& loaded, const dem::ConfinedCompressionParams& slice) {
  dem::SectorCompressionParams params;
  params.bed =
      make_sector_bed_params(loaded, slice.box.bed, slice.box.width_m, slice.box.bed.n_particles);
  params.indenter_speed_m_per_s = slice.indenter_speed_m_per_s;
  params.max_axial_strain = slice.max_axial_strain;
  params.max_axial_stress_Pa = slice.max_axial_stress_Pa;
  params.n_points = slice.n_points;
  return params;
}

SectorBedEstimate estimate_sector_bed(const LoadedCase& loaded, const double chamber_diameter_m,
                                      const double height_m) {
  const BedSpec& bed = loaded.spec.bed;
  double mean_volume = 0.0;
  double ratio_sum = 0.0;
  for (std::size_t c = 0; c < bed.real_diameters_m.size() && c < bed.number_ratio.size(); ++c) {
    const double d = bed.size_amplification * bed.real_diameters_m[c];
    mean_volume += bed.number_ratio[c] * pi / 6.0 * d * d * d;
    ratio_sum += bed.number_ratio[c];
  }
  if (!(ratio_sum > 0.0)) return {};
  mean_volume /= ratio_sum;
  const double radius = 0.5 * chamber_diameter_m;
  const double core = sector_axis(bed) == dem::SectorAxis::core
                          ? 2.0 * largest_bead_diameter_m(bed) / bed.sector_angle_rad
                          : 0.0;
  const double area = 0.5 * bed.sector_angle_rad * std::max(radius * radius - core * core, 0.0);
  SectorBedEstimate estimate;
  estimate.n_spheres = (1.0 - bed.sphere_target_porosity) * area * height_m / mean_volume;
  estimate.memory_bytes = estimate.n_spheres * dem::estimated_bytes_per_sphere();
  return estimate;
}

}  // namespace hgmf::io
