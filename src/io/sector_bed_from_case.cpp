#include "io/sector_bed_from_case.hpp"

#include <algorithm>
#include <cmath>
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

/// Wall stiffness 0: the sphere's (assumed, as for disks).
double wall_or_sphere(const double wall, const double sphere) { return wall > 0.0 ? wall : sphere; }

void require_sphere_stiffnesses(const LoadedCase& loaded) {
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
}

}  // namespace

dem::SectorBedParams make_sector_bed_params(const LoadedCase& loaded,
                                            const dem::BedGenerationParams& schedule,
                                            const double cylinder_diameter_m,
                                            const std::size_t n_particles) {
  const BedSpec& bed = loaded.spec.bed;
  require_sphere_stiffnesses(loaded);
  dem::SectorBedParams params;
  params.material = {bed.sphere_normal_stiffness_N_per_m,
                     bed.sphere_shear_stiffness_N_per_m,
                     bed.friction,
                     bed.density_kg_per_m3,
                     bed.youngs_modulus_Pa,
                     bed.poisson_ratio};
  params.wall = {
      wall_or_sphere(bed.sphere_wall_normal_stiffness_N_per_m, bed.sphere_normal_stiffness_N_per_m),
      wall_or_sphere(bed.sphere_wall_shear_stiffness_N_per_m, bed.sphere_shear_stiffness_N_per_m),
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

dem::SectorPressureTransferParams make_sector_pressure_test_params(
    const LoadedCase& loaded, const dem::PressureTransferParams& slice) {
  dem::SectorPressureTransferParams params;
  static_cast<dem::PressureLoadingParams&>(params) = slice;
  params.bed =
      make_sector_bed_params(loaded, slice.box.bed, slice.box.width_m, slice.box.bed.n_particles);
  return params;
}

coupling::SectorBedParameters make_run_sector_parameters(const LoadedCase& loaded) {
  const BedSpec& bed = loaded.spec.bed;
  require_sphere_stiffnesses(loaded);
  coupling::SectorBedParameters sector;
  // A mirrored sector runs as the quadrant (hgmf run refuses another angle by name).
  sector.axis = bed.sector_axis == "core" ? coupling::SectorBedParameters::Axis::periodic_core
                                          : coupling::SectorBedParameters::Axis::mirror_quadrant;
  try {
    (void)dem::make_sector_container(0.5 * loaded.spec.tools.chamber_diameter_m, 0.0, 1.0,
                                     bed.sector_angle_rad, sector_axis(bed),
                                     largest_bead_diameter_m(bed));
  } catch (const InputError& error) {
    fail_at(loaded, {"bed.sector_angle", "bed.sector_axis", "bed.geometry"}, error.what());
  }
  sector.sector_angle_rad = bed.sector_angle_rad;
  sector.particle_normal_stiffness_N_per_m = bed.sphere_normal_stiffness_N_per_m;
  sector.particle_shear_stiffness_N_per_m = bed.sphere_shear_stiffness_N_per_m;
  sector.wall_normal_stiffness_N_per_m =
      wall_or_sphere(bed.sphere_wall_normal_stiffness_N_per_m, bed.sphere_normal_stiffness_N_per_m);
  sector.wall_shear_stiffness_N_per_m =
      wall_or_sphere(bed.sphere_wall_shear_stiffness_N_per_m, bed.sphere_shear_stiffness_N_per_m);
  sector.target_porosity = bed.sphere_target_porosity;
  return sector;
}

}  // namespace hgmf::io
