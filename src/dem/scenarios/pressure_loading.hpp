#pragma once
// The pressure test's loading, shared by the slice (pressure_transfer.hpp) and the round
// chamber (sector_pressure_transfer.hpp): the indenter is servo-controlled to each load in
// turn; a load is accepted once the indenter's pressure is within a tolerance of it and the
// bed has settled; the sensors and the forces are then averaged over a few samples in time.
// What differs between the two beds (the servo, the walls, the sensors' windows, the units
// of a force) is the rig's:
//   rig.set_load(load_Pa)          the servo's target
//   rig.step(n)                    n time steps (with the servo)
//   rig.indenter_pressure_Pa()     the indenter's pressure now
//   rig.settling_ratio()
//   rig.bed_height_m()             the indenter's height above the bottom
//   rig.axial_sensor_position_m(k) the axial sensor k's distance from the axis (0-based)
//   rig.read_sensors(radial_step_m, radial, axial)  one sample of each sensor's pressure
//   rig.forces()                   one sample of the indenter, bottom and wall forces
//   rig.pressure_of_force(force)   the indenter's pressure for a force
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "dem/progress.hpp"

namespace hgmf::dem {

/// The loading's parameters.  What the case sets has no default (pressure_test.*,
/// io/bed_from_case.hpp); the servo's and the sampling's numerical knobs keep theirs.
struct PressureLoadingParams {
  std::vector<double> loads_Pa;
  std::size_t n_radial_sensors{};
  std::size_t n_axial_sensors{};
  double servo_max_speed_m_per_s{};
  double servo_relaxation = 0.2;     ///< fraction of the force error removed per step
  double pressure_tolerance = 0.02;  ///< |indenter pressure / load - 1| to accept a load
  double settled_ratio = 5e-3;       ///< settling_ratio() to accept a load
  std::size_t max_steps_per_load = 400000;
  std::size_t n_samples = 10;  ///< readings averaged per load
  std::size_t sample_interval_steps = 200;
  bool keep_contacts = true;  ///< store the contact list per load (force chains)
};

enum class SensorKind { radial, axial };

struct PressureSensorReading {
  double load_Pa = 0.0;
  std::size_t sensor = 0;  ///< 1-based within its kind
  SensorKind kind = SensorKind::radial;
  double position_m = 0.0;  ///< radial: height above the bottom; axial: distance from the axis
  double pressure_Pa = 0.0;
};

/// One sample of the forces on the bed, in the rig's unit (N/m for the slice, N for the
/// round chamber's ring).
struct PressureTestForces {
  double indenter = 0.0;      ///< pushing down on the bed
  double bottom = 0.0;        ///< the bottom pushing up
  double wall_support = 0.0;  ///< upward friction of the walls on the bed
};

/// One load's time averages, in the rig's unit of force.
struct PressureStageAverages {
  double load_Pa = 0.0;
  double indenter_pressure_Pa = 0.0;
  PressureTestForces forces;
  double bed_height_m = 0.0;  ///< the indenter's height above the bottom at the load
  double settling_ratio = 0.0;
  std::size_t n_steps = 0;
};

/// Loads the bed to each of params.loads_Pa; appends each load's readings to `sensors`
/// (radial then axial) and calls stage_done(averages) at the end of each load, before the
/// next.  Progress: the bed was stage 0 of loads + 1.
template <class Rig, class StageDone>
void load_stage_by_stage(Rig& rig, const PressureLoadingParams& params,
                         const ProgressCallback& progress,
                         std::vector<PressureSensorReading>& sensors, StageDone&& stage_done) {
  const double n_stages = static_cast<double>(params.loads_Pa.size()) + 1.0;
  const std::size_t n_samples = std::max<std::size_t>(params.n_samples, 1);
  const double samples = static_cast<double>(n_samples);
  std::vector<double> radial_sample(params.n_radial_sensors, 0.0);
  std::vector<double> axial_sample(params.n_axial_sensors, 0.0);
  for (std::size_t stage_index = 0; stage_index < params.loads_Pa.size(); ++stage_index) {
    const double load = params.loads_Pa[stage_index];
    rig.set_load(load);
    PressureStageAverages stage;
    stage.load_Pa = load;
    std::size_t steps = 0;
    while (steps < params.max_steps_per_load) {
      rig.step(200);
      steps += 200;
      const double pressure = rig.indenter_pressure_Pa();
      if (std::abs(pressure / load - 1.0) < params.pressure_tolerance &&
          rig.settling_ratio() < params.settled_ratio) {
        break;
      }
      report_progress(
          progress,
          (1.0 + static_cast<double>(stage_index) +
           0.9 * static_cast<double>(steps) / static_cast<double>(params.max_steps_per_load)) /
              n_stages,
          "pressure test: loading");
    }
    // Sensor windows: the radial ones split the bed height under the indenter at the load.
    stage.bed_height_m = rig.bed_height_m();
    const double radial_step = stage.bed_height_m / static_cast<double>(params.n_radial_sensors);
    std::vector<double> radial(params.n_radial_sensors, 0.0);
    std::vector<double> axial(params.n_axial_sensors, 0.0);
    for (std::size_t sample = 0; sample < n_samples; ++sample) {
      rig.step(params.sample_interval_steps);
      steps += params.sample_interval_steps;
      rig.read_sensors(radial_step, radial_sample, axial_sample);
      for (std::size_t k = 0; k < params.n_radial_sensors; ++k) {
        radial[k] += radial_sample[k] / samples;
      }
      for (std::size_t k = 0; k < params.n_axial_sensors; ++k) {
        axial[k] += axial_sample[k] / samples;
      }
      const PressureTestForces forces = rig.forces();
      stage.forces.indenter += forces.indenter / samples;
      stage.forces.bottom += forces.bottom / samples;
      stage.forces.wall_support += forces.wall_support / samples;
    }
    stage.indenter_pressure_Pa = rig.pressure_of_force(stage.forces.indenter);
    stage.settling_ratio = rig.settling_ratio();
    stage.n_steps = steps;
    for (std::size_t k = 0; k < params.n_radial_sensors; ++k) {
      sensors.push_back({load, k + 1, SensorKind::radial,
                         radial_step * (static_cast<double>(k) + 0.5), radial[k]});
    }
    for (std::size_t k = 0; k < params.n_axial_sensors; ++k) {
      sensors.push_back({load, k + 1, SensorKind::axial, rig.axial_sensor_position_m(k), axial[k]});
    }
    stage_done(stage);
    report_progress(progress, (2.0 + static_cast<double>(stage_index)) / n_stages,
                    "pressure test: load done");
  }
}

}  // namespace hgmf::dem
