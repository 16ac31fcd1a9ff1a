#include "io/sector_bed_from_case.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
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

/// A sector that no cylinder holds (an angle outside (0, 180] deg, mirror planes at another
/// angle than 90 or 180 deg: dem::make_sector_container's rules that do not depend on the
/// radius) is bad input for every command: throws fail_at's InputError.
void require_sector_shape(const LoadedCase& loaded) {
  const BedSpec& bed = loaded.spec.bed;
  try {
    (void)dem::make_sector_container(std::numeric_limits<double>::max(), 0.0, 1.0,
                                     bed.sector_angle_rad, sector_axis(bed),
                                     largest_bead_diameter_m(bed));
  } catch (const InputError& error) {
    fail_at(loaded, {"bed.sector_angle", "bed.sector_axis", "bed.geometry"}, error.what());
  }
}

/// The refusal (fail_at's InputError, naming the sector's keys and the cylinder's,
/// `diameter_key`) of a sector that a cylinder of this radius cannot hold
/// (dem::make_sector_container's rules: with a core, two bead diameters left to the wall),
/// or none.
std::optional<InputError> sector_fit_refusal(const LoadedCase& loaded, const double radius_m,
                                             const std::string& diameter_key) {
  const BedSpec& bed = loaded.spec.bed;
  try {
    (void)dem::make_sector_container(radius_m, 0.0, 1.0, bed.sector_angle_rad, sector_axis(bed),
                                     largest_bead_diameter_m(bed));
  } catch (const InputError& error) {
    try {
      fail_at(loaded, {"bed.sector_angle", "bed.sector_axis", "bed.geometry", diameter_key},
              error.what());
    } catch (const InputError& refusal) {
      return refusal;
    }
  }
  return std::nullopt;
}

}  // namespace

dem::SectorBedParams make_sector_bed_params(const LoadedCase& loaded,
                                            const dem::BedGenerationParams& schedule,
                                            const double cylinder_diameter_m,
                                            const std::size_t n_particles) {
  const BedSpec& bed = loaded.spec.bed;
  require_sphere_stiffnesses(loaded);
  require_sector_shape(loaded);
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
  return params;
}

Refusable<dem::SectorCompressionParams> make_sector_compression_params(
    const LoadedCase& loaded, const dem::ConfinedCompressionParams& slice) {
  Refusable<dem::SectorCompressionParams> refusable;
  dem::SectorCompressionParams& params = refusable.params;
  params.bed =
      make_sector_bed_params(loaded, slice.box.bed, slice.box.width_m, slice.box.bed.n_particles);
  params.indenter_speed_m_per_s = slice.indenter_speed_m_per_s;
  params.max_axial_strain = slice.max_axial_strain;
  params.max_axial_stress_Pa = slice.max_axial_stress_Pa;
  params.n_points = slice.n_points;
  refusable.refusal =
      sector_fit_refusal(loaded, params.bed.radius_m, "compression.cylinder_diameter");
  return refusable;
}

Refusable<dem::SectorPressureTransferParams> make_sector_pressure_test_params(
    const LoadedCase& loaded, const dem::PressureTransferParams& slice) {
  Refusable<dem::SectorPressureTransferParams> refusable;
  dem::SectorPressureTransferParams& params = refusable.params;
  static_cast<dem::PressureLoadingParams&>(params) = slice;
  params.bed =
      make_sector_bed_params(loaded, slice.box.bed, slice.box.width_m, slice.box.bed.n_particles);
  refusable.refusal =
      sector_fit_refusal(loaded, params.bed.radius_m, "pressure_test.cylinder_diameter");
  return refusable;
}

coupling::SectorBedParameters make_run_sector_parameters(const LoadedCase& loaded) {
  const BedSpec& bed = loaded.spec.bed;
  require_sphere_stiffnesses(loaded);
  require_sector_shape(loaded);
  coupling::SectorBedParameters sector;
  // A mirrored sector runs as the quadrant (hgmf run refuses another angle by name).
  sector.axis = bed.sector_axis == "core" ? coupling::SectorBedParameters::Axis::periodic_core
                                          : coupling::SectorBedParameters::Axis::mirror_quadrant;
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

std::optional<InputError> run_sector_refusal(const LoadedCase& loaded) {
  const BedSpec& bed = loaded.spec.bed;
  if (bed.geometry != "sector") return std::nullopt;
  if (auto refusal = sector_fit_refusal(loaded, 0.5 * loaded.spec.tools.chamber_diameter_m,
                                        "tools.chamber_diameter"))
    return refusal;
  // The run's sphere bed has the quadrant's two mirror planes only.
  if (bed.sector_axis == "mirror" && std::abs(bed.sector_angle_rad - 0.5 * pi) > 1e-12) {
    try {
      fail_at(loaded, {"bed.sector_angle", "bed.sector_axis"},
              fmt::format("hgmf run closes the axis by mirror planes for the quadrant only "
                          "(bed.sector_angle = 90 deg), not {:.6g} deg: set 90 deg, or "
                          "bed.sector_axis = \"core\"",
                          bed.sector_angle_rad * 180.0 / pi));
    } catch (const InputError& refusal) {
      return refusal;
    }
  }
  return std::nullopt;
}

}  // namespace hgmf::io
