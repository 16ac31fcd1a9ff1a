#include "dem/scenarios/sector_compression.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/scenarios/compression_curve.hpp"

namespace hgmf::dem {

namespace {

/// The sector's indenter: a plane normal to the axis facing down.
class SectorIndenter {
 public:
  SectorIndenter(SphereSystem& system, const std::size_t plane, const SectorContainer& container,
                 const double solid_volume_m3)
      : system_(system), plane_(plane), container_(container), solid_volume_m3_(solid_volume_m3) {}
  [[nodiscard]] double y_m() const { return system_.walls()[plane_].point_m.y; }
  void step(const std::size_t n) { system_.step(n); }
  [[nodiscard]] double time_step_s() const {
    return system_.time_step_s() > 0.0 ? system_.time_step_s()
                                       : system_.recommended_time_step_s(0.2);
  }
  /// F (2 pi / Theta) / (pi R^2): the sector's force is the ring's Theta / (2 pi).
  [[nodiscard]] double axial_stress_Pa() const {
    const double force_N = system_.walls()[plane_].force_N.y;  // the spheres push it up
    return force_N * (2.0 * pi / container_.sector_angle_rad) /
           (pi * container_.radius_m * container_.radius_m);
  }
  [[nodiscard]] double porosity(const double height_m) const {
    return 1.0 -
           solid_volume_m3_ / (sector_area_m2(container_) * (height_m - container_.floor_y_m));
  }

 private:
  SphereSystem& system_;
  std::size_t plane_;
  SectorContainer container_;
  double solid_volume_m3_;
};

double sphere_volume_m3(const SphereSystem& system) {
  double volume = 0.0;
  for (const double r : system.spheres().radius_m) volume += 4.0 / 3.0 * pi * r * r * r;
  return volume;
}

}  // namespace

SectorBed make_sector_bed(const SectorBedParams& params, const ProgressCallback& progress) {
  const BedGenerationParams& schedule = params.bed;
  double max_diameter = 0.0;
  double mean_volume = 0.0;
  double ratio_sum = 0.0;
  for (std::size_t c = 0; c < schedule.real_diameters_m.size(); ++c) {
    const double d = schedule.size_amplification * schedule.real_diameters_m[c];
    max_diameter = std::max(max_diameter, d);
    mean_volume += schedule.number_ratio[c] * pi / 6.0 * d * d * d;
    ratio_sum += schedule.number_ratio[c];
  }
  mean_volume /= ratio_sum;
  // The wall's height: three times the bed (solid fraction 0.6) and the loose placement zone
  // of the last layer (0.25) on top of it, as the slice's box.
  const double area = 0.5 * params.sector_angle_rad * params.radius_m * params.radius_m;
  const double solid = mean_volume * static_cast<double>(schedule.n_particles);
  const double height =
      3.0 *
      (solid / (0.6 * area) +
       solid / (0.25 * area * static_cast<double>(std::max<std::size_t>(schedule.n_layers, 1))));
  const SectorContainer container = make_sector_container(
      params.radius_m, 0.0, height, params.sector_angle_rad, params.axis, max_diameter);
  SphereSettings settings = params.settings;
  settings.periodic_sector_rad = params.axis == SectorAxis::core ? params.sector_angle_rad : 0.0;
  SectorBed bed{SphereSystem(settings), 0, container, {}};
  bed.material = bed.system.add_material(params.material);
  bed.floor_wall = bed.system.walls().size();  // add_sector_container adds the floor first
  bed.chamber_wall = add_sector_container(bed.system, container, params.wall, params.wall);
  bed.bed = generate_sphere_bed(bed.system, bed.material, schedule, container, progress);
  return bed;
}

std::vector<CurvePoint> compress_sector_bed(SectorBed bed, const SectorCompressionParams& params,
                                            double& initial_height_m,
                                            const ProgressCallback& progress) {
  SphereSystem& system = bed.system;
  double top = 0.0;
  const SphereStore& s = system.spheres();
  for (std::size_t k = 0; k < s.size(); ++k) top = std::max(top, s.position_m[k].y + s.radius_m[k]);
  initial_height_m = top;  // the floor is at y = 0
  // The generation's frictionless platen stays parked out of reach; the indenter is a
  // plane of its own with the chamber's wall material, as the slice's.
  PlaneWall indenter = make_plane_wall({0.0, top, 0.0}, {0.0, -1.0, 0.0}, params.bed.wall);
  indenter.velocity_m_per_s = {0.0, -params.indenter_speed_m_per_s, 0.0};
  const std::size_t plane = system.add_wall(indenter);
  SectorIndenter sector(system, plane, bed.container, sphere_volume_m3(system));
  return compression_curve(sector, top, params.indenter_speed_m_per_s, params.max_axial_strain,
                           params.max_axial_stress_Pa, params.n_points, progress);
}

ConfinedCompressionResult run_sector_compression(const SectorCompressionParams& params,
                                                 const ProgressCallback& progress) {
  const auto stage = [&](const double offset, const double share) {
    return ProgressCallback(
        [&progress, offset, share](const double fraction, const std::string_view what) {
          report_progress(progress, offset + share * fraction, what);
        });
  };
  SectorBed bed = make_sector_bed(params.bed, stage(0.0, 0.5));
  ConfinedCompressionResult result;
  result.bed = bed.bed;
  result.n_particles = bed.system.spheres().size();
  result.curve =
      compress_sector_bed(std::move(bed), params, result.initial_height_m, stage(0.5, 0.5));
  return result;
}

CalibrationResult calibrate_sector_stiffness(const SectorCompressionParams& compression,
                                             const StiffnessSearch& search,
                                             const std::span<const MeasuredPoint> measured,
                                             const ProgressCallback& progress) {
  SectorCompressionParams params = compression;
  params.max_axial_strain = max_measured_strain(measured);
  params.max_axial_stress_Pa = std::numeric_limits<double>::infinity();
  report_progress(progress, 0.0, "calibration: generating the bed");
  const SectorBed prepared = make_sector_bed(params.bed);
  const SphereMaterial initial = params.bed.material;
  const auto run_trial = [&](const double kn, const double ks) {
    SectorBed trial = prepared;
    SphereMaterial material = initial;
    material.normal_stiffness_N_per_m = kn;
    material.shear_stiffness_N_per_m = ks;
    trial.system.set_material(trial.material, material);
    // The stiffest contact sets the stable step: rescale it with the trial stiffness.
    trial.system.set_time_step(
        trial.system.recommended_time_step_s(params.bed.settings.time_step_safety));
    double height = 0.0;
    return compress_sector_bed(std::move(trial), params, height);
  };
  return calibrate_by_trials(run_trial, measured, initial.normal_stiffness_N_per_m,
                             initial.shear_stiffness_N_per_m, search, progress);
}

}  // namespace hgmf::dem
