#include "coupling/schemes.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace hgmf::coupling {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(const Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

double punch_stroke_m(const ProcessModel& model) {
  return model.punch_start_y_m - model.bed->punch_y_m();
}

void advance_concurrent(ProcessModel& model, const CoupledSpec& spec, const double target_stroke_m,
                        RunRecord& record, ForceAccumulator& forces, SchemeTimers& timers,
                        const dem::InterruptCheck& interrupted) {
  const double speed = spec.process.simulated_punch_speed_m_per_s;
  const double dt = model.bed->time_step_s();
  model.bed->set_punch_speed(speed);
  // The last step lands on the target (the punch moves speed x dt a step).
  const auto n_steps = static_cast<long>(
      std::max(1.0, std::ceil((target_stroke_m - punch_stroke_m(model)) / (speed * dt) - 1e-9)));
  int n_sub = 1;
  for (long step = 0; step < n_steps; ++step) {
    if (step % 100 == 0) {
      dem::stop_if_interrupted(interrupted, "during the stroke");
      // Sub-cycle the sheet should thinning bring its stable step below the shared one.
      n_sub = std::max(1, static_cast<int>(std::ceil(dt / model.sheet->stable_time_step_s())));
    }
    const Clock::time_point dem_start = Clock::now();
    update_sheet_wall(model, true);
    // Between records only the loads are read; the last step writes everything.
    if (step + 1 < n_steps) {
      model.bed->step_for_loads(1);
    } else {
      model.bed->step(1);
    }
    timers.dem_s += seconds_since(dem_start);
    const Clock::time_point fe_start = Clock::now();
    apply_bed_loads(model);
    for (int k = 0; k < n_sub; ++k) model.sheet->step(dt / n_sub);
    timers.fe_s += seconds_since(fe_start);
    forces.add(measure_forces(model));
    ++record.dem_steps;
    record.fe_steps += n_sub;
  }
}

StaggeredIncrement advance_staggered(ProcessModel& model, const CoupledSpec& spec,
                                     const double target_stroke_m, RunRecord& record,
                                     ForceAccumulator& forces, SchemeTimers& timers,
                                     const dem::InterruptCheck& interrupted) {
  StaggeredIncrement increment;
  const double speed = spec.process.simulated_punch_speed_m_per_s;
  const double dt = model.bed->time_step_s();
  const Clock::time_point dem_start = Clock::now();
  // 1-2: the punch to S with the sheet a rigid, frozen wall; then the bed settles.
  update_sheet_wall(model, false);
  model.bed->set_punch_speed(speed);
  increment.punch_steps = static_cast<long>(
      std::max(1.0, std::ceil((target_stroke_m - punch_stroke_m(model)) / (speed * dt) - 1e-9)));
  constexpr long chunk = 100;
  for (long done = 0; done < increment.punch_steps; done += chunk) {
    dem::stop_if_interrupted(interrupted, "during the stroke");
    model.bed->step(static_cast<std::size_t>(std::min(chunk, increment.punch_steps - done)));
  }
  model.bed->set_punch_speed(0.0);
  for (; increment.settle_steps < spec.coupling.max_settle_steps; increment.settle_steps += chunk) {
    dem::stop_if_interrupted(interrupted, "during the stroke");
    model.bed->step(chunk);
    increment.settling_ratio = model.bed->settling_ratio();
    if (increment.settling_ratio < spec.coupling.settle_ratio) {
      increment.settle_steps += chunk;
      increment.settled = true;
      break;
    }
  }
  record.dem_steps += increment.punch_steps + increment.settle_steps;
  timers.dem_s += seconds_since(dem_start);

  // 3: the settled bed's forces as ring loads; the sheet to equilibrium.  The flow law's
  // rate is physical: the increment takes dS / v_press of press time, and its strain rate
  // is taken as the last increment's largest equivalent plastic strain increment over that
  // (relaxation steps run in pseudo-time, their own rates mean nothing).
  dem::stop_if_interrupted(interrupted, "during the stroke");
  const Clock::time_point fe_start = Clock::now();
  apply_bed_loads(model);
  const double physical_s =
      spec.coupling.stroke_increment_m / spec.process.press_punch_speed_m_per_s;
  const fe::SheetState before = model.sheet->state();
  fe::RelaxationSettings relaxation;
  relaxation.residual_tolerance = spec.coupling.fe_equilibrium_tolerance;
  relaxation.max_steps = spec.coupling.max_fe_steps;
  relaxation.strain_rate_per_s = record.last_increment_strain_rate_per_s;
  increment.relaxation = model.sheet->relax_to_equilibrium(relaxation);
  record.fe_steps += increment.relaxation.steps;
  const fe::SheetState& after = model.sheet->state();
  for (std::size_t k = 0; k < after.r_m.size(); ++k) {
    increment.sheet_change_m =
        std::max(increment.sheet_change_m,
                 std::hypot(after.r_m[k] - before.r_m[k], after.z_m[k] - before.z_m[k]));
  }
  double strain_increment = 0.0;
  for (std::size_t k = 0; k < after.eq_plastic_strain.size(); ++k) {
    strain_increment =
        std::max(strain_increment, after.eq_plastic_strain[k] - before.eq_plastic_strain[k]);
  }
  record.last_increment_strain_rate_per_s = strain_increment / physical_s;
  timers.fe_s += seconds_since(fe_start);
  // 4: the new shape is the next increment's wall; the forces of this one are recorded.
  ForceBalance sample = measure_forces(model);
  forces.add(sample);
  update_sheet_wall(model, false);
  ++record.n_increments;
  return increment;
}

}  // namespace hgmf::coupling
