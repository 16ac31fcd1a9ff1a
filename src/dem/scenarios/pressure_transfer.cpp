#include "dem/scenarios/pressure_transfer.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace hgmf::dem {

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

  // Sensor windows: radial ones split the bed height under the indenter (at the load), axial
  // ones the half width.
  const double axial_step = 0.5 * width / static_cast<double>(params.n_axial_sensors);
  for (std::size_t stage_index = 0; stage_index < params.loads_Pa.size(); ++stage_index) {
    const double load = params.loads_Pa[stage_index];
    system.wall(indenter_id).servo.target_force_N_per_m = load * width;
    LoadStage stage;
    stage.load_Pa = load;
    stage.bed_weight_N_per_m = weight;
    std::size_t steps = 0;
    while (steps < params.max_steps_per_load) {
      system.step(200);
      steps += 200;
      const double pressure = system.wall(indenter_id).pushing_force_N_per_m({0.0, -1.0}) / width;
      if (std::abs(pressure / load - 1.0) < params.pressure_tolerance &&
          system.settling_ratio() < params.settled_ratio) {
        break;
      }
      report_progress(
          progress,
          (1.0 + static_cast<double>(stage_index) +
           0.9 * static_cast<double>(steps) / static_cast<double>(params.max_steps_per_load)) /
              n_stages,
          "pressure test: loading");
    }
    const double bed_height = system.wall(indenter_id).vertices_m[0].y;
    const double radial_step = bed_height / static_cast<double>(params.n_radial_sensors);
    std::vector<double> radial(params.n_radial_sensors, 0.0);
    std::vector<double> axial(params.n_axial_sensors, 0.0);
    const double samples = static_cast<double>(std::max<std::size_t>(params.n_samples, 1));
    for (std::size_t sample = 0; sample < std::max<std::size_t>(params.n_samples, 1); ++sample) {
      system.step(params.sample_interval_steps);
      steps += params.sample_interval_steps;
      for (std::size_t k = 0; k < params.n_radial_sensors; ++k) {
        const double y0 = radial_step * static_cast<double>(k);
        const double left = read_sensor(system, {box.left, y0, y0 + radial_step}).pressure_Pa;
        const double right = read_sensor(system, {box.right, y0, y0 + radial_step}).pressure_Pa;
        radial[k] += 0.5 * (left + right) / samples;
      }
      for (std::size_t k = 0; k < params.n_axial_sensors; ++k) {
        const double r0 = axial_step * static_cast<double>(k);
        const double right =
            read_sensor(system, {box.bottom, 0.5 * width + r0, 0.5 * width + r0 + axial_step})
                .pressure_Pa;
        const double left =
            read_sensor(system, {box.bottom, 0.5 * width - r0 - axial_step, 0.5 * width - r0})
                .pressure_Pa;
        axial[k] += 0.5 * (left + right) / samples;
      }
      stage.indenter_force_N_per_m +=
          system.wall(indenter_id).pushing_force_N_per_m({0.0, -1.0}) / samples;
      stage.bottom_force_N_per_m +=
          system.wall(box.bottom).pushing_force_N_per_m({0.0, 1.0}) / samples;
      stage.side_wall_support_N_per_m +=
          (system.wall(box.left).pushing_force_N_per_m({0.0, 1.0}) +
           system.wall(box.right).pushing_force_N_per_m({0.0, 1.0})) /
          samples;
    }
    stage.indenter_pressure_Pa = stage.indenter_force_N_per_m / width;
    stage.settling_ratio = system.settling_ratio();
    stage.n_steps = steps;
    if (params.keep_contacts) stage.contacts = contact_list(system);
    for (std::size_t k = 0; k < params.n_radial_sensors; ++k) {
      result.sensors.push_back({load, k + 1, SensorKind::radial,
                                radial_step * (static_cast<double>(k) + 0.5), radial[k]});
    }
    for (std::size_t k = 0; k < params.n_axial_sensors; ++k) {
      result.sensors.push_back(
          {load, k + 1, SensorKind::axial, axial_step * (static_cast<double>(k) + 0.5), axial[k]});
    }
    result.stages.push_back(std::move(stage));
    report_progress(progress, (2.0 + static_cast<double>(stage_index)) / n_stages,
                    "pressure test: load done");
  }
  return result;
}

}  // namespace hgmf::dem
