#include "dem/scenarios/sector_pressure_transfer.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <utility>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dem/material.hpp"
#include "dem/servo.hpp"
#include "dem/spheres/meridian.hpp"

namespace hgmf::dem {

namespace {

/// The round chamber's rig for load_stage_by_stage.  The servo is PFC's rule (servo.hpp)
/// on the sector's own indenter force, applied after every step as the 2D engine's servo
/// wall is; the forces it reports are the ring's, the sector's times 2 pi / Theta.
class SectorRig {
 public:
  SectorRig(SectorBed& bed, const std::size_t indenter, const ServoControl& servo,
            const std::size_t n_axial_sensors)
      : bed_(bed),
        indenter_(indenter),
        servo_(servo),
        ring_scale_(2.0 * pi / bed.container.sector_angle_rad),
        area_m2_(sector_area_m2(bed.container)),
        axial_step_((bed.container.radius_m - bed.container.core_radius_m) /
                    static_cast<double>(n_axial_sensors)) {}
  void set_load(const double load_Pa) { servo_.target_force_N_per_m = load_Pa * area_m2_; }
  void step(const std::size_t n) {
    for (std::size_t s = 0; s < n; ++s) {
      bed_.system.step(1);
      const double speed = servo_speed_m_per_s(servo_, sector_indenter_force_N());
      bed_.system.edit_wall(indenter_).velocity_m_per_s = {0.0, -speed, 0.0};
    }
  }
  [[nodiscard]] double indenter_pressure_Pa() const { return sector_indenter_force_N() / area_m2_; }
  [[nodiscard]] double settling_ratio() const { return sphere_settling_ratio(bed_.system); }
  [[nodiscard]] double bed_height_m() const {
    return bed_.system.walls()[indenter_].point_m.y - bed_.container.floor_y_m;
  }
  [[nodiscard]] double axial_sensor_position_m(const std::size_t k) const {
    return bed_.container.core_radius_m + axial_step_ * (static_cast<double>(k) + 0.5);
  }
  /// Wall bands by the contact's height (a sphere on the vertical chamber wall touches it at
  /// its centre's height), floor rings by the contact's distance from the axis (the
  /// sphere's centre's); each band's or ring's force over its area in the sector.
  void read_sensors(const double radial_step, const std::span<double> radial,
                    const std::span<double> axial) const {
    std::fill(radial.begin(), radial.end(), 0.0);
    std::fill(axial.begin(), axial.end(), 0.0);
    const SphereStore& s = bed_.system.spheres();
    const SphereWallList& chamber = bed_.system.revolved_wall_contacts();
    const double floor_y = bed_.container.floor_y_m;
    for (std::size_t e = 0; e < chamber.n_entries(); ++e) {
      if (chamber.wall[e] != bed_.chamber_wall) continue;
      const Vec3 at = s.position_m[chamber.sphere[e]];
      const double band = std::floor((at.y - floor_y) / radial_step);
      if (!(band >= 0.0) || band >= static_cast<double>(radial.size())) continue;
      // The force on the wall is minus the force on the sphere; its radial part presses it.
      radial[static_cast<std::size_t>(band)] +=
          cylindrical_components(meridian_point(at), -chamber.force_N[e]).radial_N;
    }
    const SphereWallList& planes = bed_.system.wall_contacts();
    const double r0 = bed_.container.core_radius_m;
    for (std::size_t e = 0; e < planes.n_entries(); ++e) {
      if (planes.wall[e] != bed_.floor_wall) continue;
      const double rho = meridian_point(s.position_m[planes.sphere[e]]).meridian_m.x;
      const double ring = std::floor((rho - r0) / axial_step_);
      if (!(ring >= 0.0)) continue;
      // A sphere's centre may stand just beyond R by less than its overlap: the last ring.
      const std::size_t k = std::min(static_cast<std::size_t>(ring), axial.size() - 1);
      axial[k] += planes.force_N[e].y;  // the floor pushes the sphere up
    }
    const double theta = bed_.container.sector_angle_rad;
    for (double& band : radial) band /= theta * bed_.container.radius_m * radial_step;
    for (std::size_t k = 0; k < axial.size(); ++k) {
      const double inner = r0 + axial_step_ * static_cast<double>(k);
      const double outer = inner + axial_step_;
      axial[k] /= 0.5 * theta * (outer * outer - inner * inner);
    }
  }
  [[nodiscard]] PressureTestForces forces() const {
    const SphereSystem& system = bed_.system;
    double wall_support = 0.0;  // the chamber's friction (the core and mirrors: frictionless)
    for (const RevolvedWall& wall : system.revolved_walls()) wall_support -= wall.force.axial_N;
    return {ring_scale_ * sector_indenter_force_N(),
            ring_scale_ * -system.walls()[bed_.floor_wall].force_N.y, ring_scale_ * wall_support};
  }
  /// The ring's force over the bed's annulus pi (R^2 - r_core^2).
  [[nodiscard]] double pressure_of_force(const double ring_force_N) const {
    return ring_force_N / (ring_scale_ * area_m2_);
  }

 private:
  /// What the spheres push the indenter up with, in the sector [N].
  [[nodiscard]] double sector_indenter_force_N() const {
    return bed_.system.walls()[indenter_].force_N.y;
  }

  SectorBed& bed_;
  std::size_t indenter_;
  ServoControl servo_;  ///< its "per metre" force is the sector's force [N] here
  double ring_scale_;
  double area_m2_;
  double axial_step_;
};

}  // namespace

SectorPressureTransferResult run_sector_pressure_transfer(
    const SectorPressureTransferParams& params, const ProgressCallback& progress) {
  if (params.loads_Pa.empty() || params.n_radial_sensors == 0 || params.n_axial_sensors == 0) {
    throw InputError("pressure test: needs loads and sensors");
  }
  const double n_stages = static_cast<double>(params.loads_Pa.size()) + 1.0;
  SectorBed bed =
      make_sector_bed(params.bed, [&](const double fraction, const std::string_view what) {
        report_progress(progress, fraction / n_stages, what);
      });
  SphereSystem& system = bed.system;
  const SphereStore& spheres = system.spheres();
  SectorPressureTransferResult result;
  result.bed = bed.bed;
  result.n_particles = spheres.size();
  double top = bed.container.floor_y_m;
  double weight = 0.0;
  double mean_diameter = 0.0;
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    top = std::max(top, spheres.position_m[k].y + spheres.radius_m[k]);
    weight += spheres.mass_kg[k] * -system.settings().gravity_m_per_s2.y;
    mean_diameter += 2.0 * spheres.radius_m[k];
  }
  mean_diameter /= static_cast<double>(spheres.size());
  result.bed_height_m = top - bed.container.floor_y_m;
  const double ring_scale = 2.0 * pi / bed.container.sector_angle_rad;

  // The indenter: a plane normal to the axis with the chamber's wall material (the
  // generation's frictionless platen stays parked out of reach), servo-controlled with
  // PFC's gain rule for about one contact per bead's square on the sector's face.
  const std::size_t indenter =
      system.add_wall(make_plane_wall({0.0, top, 0.0}, {0.0, -1.0, 0.0}, params.bed.wall));
  const double time_step =
      system.time_step_s() > 0.0
          ? system.time_step_s()
          : system.recommended_time_step_s(params.bed.settings.time_step_safety);
  ServoControl servo;
  servo.max_speed_m_per_s = params.servo_max_speed_m_per_s;
  servo.gain_m_per_s_per_N_per_m = servo_gain_from_stiffness(
      params.servo_relaxation, sector_area_m2(bed.container) / (mean_diameter * mean_diameter),
      series_stiffness(params.bed.material.normal_stiffness_N_per_m,
                       params.bed.wall.normal_stiffness_N_per_m),
      time_step);

  SectorRig rig(bed, indenter, servo, params.n_axial_sensors);
  load_stage_by_stage(rig, params, progress, result.sensors,
                      [&](const PressureStageAverages& averages) {
                        SectorLoadStage stage;
                        stage.load_Pa = averages.load_Pa;
                        stage.indenter_pressure_Pa = averages.indenter_pressure_Pa;
                        stage.indenter_force_N = averages.forces.indenter;
                        stage.bottom_force_N = averages.forces.bottom;
                        stage.wall_support_N = averages.forces.wall_support;
                        stage.bed_weight_N = ring_scale * weight;
                        stage.bed_height_m = averages.bed_height_m;
                        stage.settling_ratio = averages.settling_ratio;
                        stage.n_steps = averages.n_steps;
                        result.stages.push_back(stage);
                      });
  return result;
}

}  // namespace hgmf::dem
