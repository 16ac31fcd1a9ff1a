#include "dem/scenarios/pressure_transfer.hpp"

#include <span>

#include "core/errors.hpp"

namespace hgmf::dem {

namespace {

/// The slice's rig for load_stage_by_stage: the box's walls, the indenter a servo wall of
/// the 2D engine; radial readings averaged over both side walls, axial ones over both
/// halves of the bottom (the slice's symmetry allows it).  Forces per metre of depth.
class SliceRig {
 public:
  SliceRig(BoxBed& box, const WallId indenter, const std::size_t n_axial_sensors)
      : box_(box),
        indenter_(indenter),
        axial_step_(0.5 * box.width_m / static_cast<double>(n_axial_sensors)) {}
  void set_load(const double load_Pa) {
    box_.system.wall(indenter_).servo.target_force_N_per_m = load_Pa * box_.width_m;
  }
  void step(const std::size_t n) { box_.system.step(n); }
  [[nodiscard]] double indenter_pressure_Pa() const {
    return box_.system.wall(indenter_).pushing_force_N_per_m({0.0, -1.0}) / box_.width_m;
  }
  [[nodiscard]] double settling_ratio() const { return box_.system.settling_ratio(); }
  [[nodiscard]] double bed_height_m() const { return box_.system.wall(indenter_).vertices_m[0].y; }
  [[nodiscard]] double axial_sensor_position_m(const std::size_t k) const {
    return axial_step_ * (static_cast<double>(k) + 0.5);
  }
  void read_sensors(const double radial_step, const std::span<double> radial,
                    const std::span<double> axial) const {
    const DemSystem& system = box_.system;
    const double width = box_.width_m;
    for (std::size_t k = 0; k < radial.size(); ++k) {
      const double y0 = radial_step * static_cast<double>(k);
      const double left = read_sensor(system, {box_.left, y0, y0 + radial_step}).pressure_Pa;
      const double right = read_sensor(system, {box_.right, y0, y0 + radial_step}).pressure_Pa;
      radial[k] = 0.5 * (left + right);
    }
    for (std::size_t k = 0; k < axial.size(); ++k) {
      const double r0 = axial_step_ * static_cast<double>(k);
      const double right =
          read_sensor(system, {box_.bottom, 0.5 * width + r0, 0.5 * width + r0 + axial_step_})
              .pressure_Pa;
      const double left =
          read_sensor(system, {box_.bottom, 0.5 * width - r0 - axial_step_, 0.5 * width - r0})
              .pressure_Pa;
      axial[k] = 0.5 * (left + right);
    }
  }
  [[nodiscard]] PressureTestForces forces() const {
    const DemSystem& system = box_.system;
    return {system.wall(indenter_).pushing_force_N_per_m({0.0, -1.0}),
            system.wall(box_.bottom).pushing_force_N_per_m({0.0, 1.0}),
            system.wall(box_.left).pushing_force_N_per_m({0.0, 1.0}) +
                system.wall(box_.right).pushing_force_N_per_m({0.0, 1.0})};
  }
  [[nodiscard]] double pressure_of_force(const double force_N_per_m) const {
    return force_N_per_m / box_.width_m;
  }

 private:
  BoxBed& box_;
  WallId indenter_;
  double axial_step_;
};

}  // namespace

PressureTransferResult run_pressure_transfer(const PressureTransferParams& params,
                                             const ProgressCallback& progress) {
  if (params.loads_Pa.empty() || params.n_radial_sensors == 0 || params.n_axial_sensors == 0) {
    throw InputError("pressure test: needs loads and sensors");
  }
  const double n_stages = static_cast<double>(params.loads_Pa.size()) + 1.0;
  BoxBed box = make_box_bed(params.box, [&](const double fraction, const std::string_view what) {
    report_progress(progress, fraction / n_stages, what);
  });
  DemSystem& system = box.system;
  const double width = box.width_m;
  PressureTransferResult result;
  result.bed = box.bed;
  result.n_particles = system.particles().size();
  const double top = highest_particle_top_m(system);
  result.bed_height_m = top;
  double weight = 0.0;
  for (const double mass : system.particles().mass_kg_per_m) {
    weight += mass * -system.settings().gravity_m_per_s2.y;
  }
  // The indenter: servo-controlled to the load, with PFC's gain rule (servo.hpp) for about
  // one contact per particle diameter across the width.
  Wall indenter =
      make_segment_wall({-0.5 * width, top}, {1.5 * width, top}, system.wall(box.bottom).material);
  indenter.drive = WallDrive::servo;
  double mean_diameter = 0.0;
  for (const double r : system.particles().radius_m) mean_diameter += 2.0 * r;
  mean_diameter /= static_cast<double>(result.n_particles);
  const double contact_stiffness = series_stiffness(params.box.material.normal_stiffness_N_per_m2,
                                                    indenter.material.normal_stiffness_N_per_m2);
  indenter.servo.direction = {0.0, -1.0};
  indenter.servo.max_speed_m_per_s = params.servo_max_speed_m_per_s;
  indenter.servo.gain_m_per_s_per_N_per_m = servo_gain_from_stiffness(
      params.servo_relaxation, width / mean_diameter, contact_stiffness, system.time_step_s());
  const WallId indenter_id = system.add_wall(indenter);

  SliceRig rig(box, indenter_id, params.n_axial_sensors);
  load_stage_by_stage(rig, params, progress, result.sensors,
                      [&](const PressureStageAverages& averages) {
                        LoadStage stage;
                        stage.load_Pa = averages.load_Pa;
                        stage.indenter_pressure_Pa = averages.indenter_pressure_Pa;
                        stage.indenter_force_N_per_m = averages.forces.indenter;
                        stage.bottom_force_N_per_m = averages.forces.bottom;
                        stage.side_wall_support_N_per_m = averages.forces.wall_support;
                        stage.bed_weight_N_per_m = weight;
                        stage.settling_ratio = averages.settling_ratio;
                        stage.n_steps = averages.n_steps;
                        if (params.keep_contacts) stage.contacts = contact_list(system);
                        result.stages.push_back(std::move(stage));
                      });
  return result;
}

}  // namespace hgmf::dem
